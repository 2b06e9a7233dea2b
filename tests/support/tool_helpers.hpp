#pragma once
// Running the built tools from tests and reading their output (shared by the tool tests).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "io/table.hpp"
#include "run/sweep.hpp"

namespace dsdsa::testing {

struct ToolResult {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The scratch directories of this test process, removed when it ends (DSDSA_KEEP_TEST_DIRS=1
/// keeps them for a look).
struct ScratchDirs {
  std::set<std::filesystem::path> dirs;
  ~ScratchDirs() {
    if (std::getenv("DSDSA_KEEP_TEST_DIRS")) return;
    std::error_code ec;
    for (const auto& d : dirs) std::filesystem::remove_all(d, ec);
  }
};

/// A scratch directory per test and process: two test runs at once (two build directories)
/// never share one.
inline std::filesystem::path scratchDir() {
  static ScratchDirs made;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::path(::testing::TempDir()) /
             (std::string("dsdsa-sim-") + info->test_suite_name() + "-" + info->name() + "-" +
              std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  made.dirs.insert(dir);
  return dir;
}

/// Runs the shell command `cmd`, which writes its stdout to `out` and its stderr to `err`.
inline ToolResult runShell(const std::string& cmd, const std::filesystem::path& out,
                           const std::filesystem::path& err) {
  const int rc = std::system(cmd.c_str());
  ToolResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// Runs dsdsa-sim with `args` (shell words) in the source directory.
inline ToolResult runSim(const std::string& args, const std::string& stdin_path = "") {
  const auto dir = scratchDir();
  const auto out = dir / "out", err = dir / "err";
  std::string cmd = "cd " DSDSA_SOURCE_DIR " && " DSDSA_BINARY_DIR "/dsdsa-sim " + args + " >" +
                    out.string() + " 2>" + err.string();
  if (!stdin_path.empty()) cmd += " <" + stdin_path;
  return runShell(cmd, out, err);
}

/// Runs the shell command line `command` (sh) in `cwd`, stdout and stderr captured; "$B" in it
/// is the build directory (the tools: "$B"/dsdsa-sim). The address space is limited to 4 GB
/// (not under the sanitizers, which reserve more): a tool that reads without bound fails
/// instead of exhausting the machine.
inline ToolResult runCommand(const std::filesystem::path& cwd, const std::string& command) {
  const auto capture = scratchDir() / "capture";
  std::filesystem::create_directories(capture);
  const auto out = capture / "out", err = capture / "err";
#ifdef DSDSA_SANITIZED
  const std::string limit;
#else
  const std::string limit = "ulimit -v 4000000 && ";
#endif
  return runShell("cd " + run::shellQuote(cwd.string()) + " && " + limit +
                      "B=" DSDSA_BINARY_DIR " && (" + command + ") >" +
                      run::shellQuote(out.string()) + " 2>" + run::shellQuote(err.string()),
                  out, err);
}

/// Exactly one line on stderr, starting with "TOOL: ".
inline void expectOneLine(const ToolResult& r, const std::string& tool) {
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind(tool + ": ", 0), 0u) << r.err;
}

/// Bad input: exit 2, nothing on stdout, one line on stderr naming the tool.
inline void expectBadInput(const ToolResult& r, const std::string& tool) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 500);
  expectOneLine(r, tool);
}

inline io::Table parseTable(const std::string& text) {
  std::istringstream in(text);
  return io::readTable(in, "dsdsa-sim output");
}

/// Largest |value| of a column.
inline double maxAbs(const io::Table& t, const std::string& column) {
  double m = 0;
  for (double v : t.values(column)) m = std::max(m, std::abs(v));
  return m;
}

}  // namespace dsdsa::testing
