#pragma once
// Running the built tools from tests and reading their output (shared by the tool tests).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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

/// A scratch directory per test.
inline std::filesystem::path scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::path(::testing::TempDir()) /
             (std::string("dsdsa-sim-") + info->test_suite_name() + "-" + info->name());
  std::filesystem::create_directories(dir);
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
