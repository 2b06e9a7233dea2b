#pragma once
// Running the built tools from tests and reading their output (shared by the tool tests).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "io/table.hpp"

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

/// Runs dsdsa-sim with `args` (shell words) in the source directory.
inline ToolResult runSim(const std::string& args, const std::string& stdin_path = "") {
  const auto dir = scratchDir();
  const auto out = dir / "out", err = dir / "err";
  std::string cmd = "cd " DSDSA_SOURCE_DIR " && " DSDSA_BINARY_DIR "/dsdsa-sim " + args + " >" +
                    out.string() + " 2>" + err.string();
  if (!stdin_path.empty()) cmd += " <" + stdin_path;
  const int rc = std::system(cmd.c_str());
  ToolResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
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
