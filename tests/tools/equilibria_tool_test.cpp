// dsdsa-equilibria end to end: the built binary on small spacecraft files (issue 5).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/tool_helpers.hpp"

namespace {

namespace fs = std::filesystem;

using Result = dsdsa::testing::ToolResult;
using dsdsa::testing::slurp;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  if (!line.empty() && line.back() == sep) cells.push_back("");
  return cells;
}

/// Header and rows of a tool table ('#' lines dropped), rows as column -> text.
struct Rows {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  int meta = 0;
};

Rows parse(const std::string& text) {
  Rows r;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      ++r.meta;
      continue;
    }
    const std::vector<std::string> cells = split(line, '\t');
    if (r.header.empty()) {
      r.header = cells;
      continue;
    }
    EXPECT_EQ(cells.size(), r.header.size()) << line;
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < cells.size() && i < r.header.size(); ++i) row[r.header[i]] = cells[i];
    r.rows.push_back(row);
  }
  return r;
}

class EquilibriaTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("dsdsa-equilibria-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));  // two test runs at once never share it
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("rigid.toml",
          "title = \"triaxial rigid body\"\n[orbit]\neccentricity = 0.0\nperiod_min = 90.0\n"
          "[central_body]\nmass_kg = 1000.0\nj1_kgm2 = 300.0\nj2_kgm2 = 500.0\nj3_kgm2 = 700.0\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }

  Result run(const std::string& args, const std::string& stdin_name = "") const {
    std::string cmd = std::string(DSDSA_BINARY_DIR "/dsdsa-equilibria ") + args + " >" +
                      path("out") + " 2>" + path("err");
    if (!stdin_name.empty()) cmd += " <" + path(stdin_name);
    const int rc = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    r.out = slurp(path("out"));
    r.err = slurp(path("err"));
    return r;
  }

  fs::path dir_;
};

const std::string kData = DSDSA_SOURCE_DIR "/data/";

TEST_F(EquilibriaTool, HelpHasAnExample) {
  const Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("Examples:"), std::string::npos);
  EXPECT_NE(r.out.find("--chart"), std::string::npos);
}

TEST_F(EquilibriaTool, RigidBodyTwentyFourEquilibriaFromStdin) {
  const Result r = run("- --starts 150 --seed 3", "rigid.toml");
  ASSERT_EQ(r.status, 0) << r.err;
  const Rows t = parse(r.out);
  EXPECT_GE(t.meta, 5);
  EXPECT_NE(r.out.find("# dsdsa-equilibria "), std::string::npos);
  EXPECT_NE(r.out.find("--seed 3"), std::string::npos);
  ASSERT_EQ(t.rows.size(), 24u);
  int stable = 0;
  for (const auto& row : t.rows) {
    if (row.at("k_verdict") == "stable") {
      ++stable;
      // Lagrange: minor axis (x0) along the local vertical, major (z0) along the orbit normal.
      const std::string& o = row.at("orientation");
      EXPECT_TRUE(o.find("x0=+X") != std::string::npos || o.find("x0=-X") != std::string::npos)
          << o;
      EXPECT_TRUE(o.find("z0=+Z") != std::string::npos || o.find("z0=-Z") != std::string::npos)
          << o;
      EXPECT_EQ(row.at("linear_verdict"), "stable");
      EXPECT_EQ(row.at("k_negative_coordinates"), "-");
      // pitch frequency sqrt(3 (J2 - J1) / J3) cycles per orbit among the frequencies
      const double wp = std::sqrt(3.0 * 200 / 700);
      bool has = false;
      for (const char* c : {"freq1_cpo", "freq2_cpo", "freq3_cpo"})
        has |= !row.at(c).empty() && std::abs(std::stod(row.at(c)) - wp) < 1e-8;
      EXPECT_TRUE(has);
    }
    EXPECT_LT(std::abs(std::stod(row.at("roll_deg"))), 60.0);  // a regular chart
  }
  EXPECT_EQ(stable, 4);
  const Result s = run(path("rigid.toml") + " --starts 150 --seed 3 --stable-only");
  ASSERT_EQ(s.status, 0);
  EXPECT_EQ(parse(s.out).rows.size(), 4u);
}

TEST_F(EquilibriaTool, BadInputExitsTwoWithNothingOnStdout) {
  for (const std::string& args :
       {path("rigid.toml") + " --set orbit.eccentricity=0.1",
        path("rigid.toml") + " --set central_body.j9_kgm2=1.0", path("missing.toml"),
        path("rigid.toml") + " --starts 0", path("rigid.toml") + " --at-minute -1",
        path("rigid.toml") + " --chart central_body.j1_kgm2=1:2 central_body.j2_kgm2=1:2:2",
        path("rigid.toml") + " --bogus",
        path("rigid.toml") + " --jobs 100000"}) {  // issue 31: a thread each
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_FALSE(r.err.empty()) << args;
  }
}

// Orientation (a) of Test Config 1 (J01 = 500, m = 20, l = 3, 2d = 1, L = 1): with the free
// plates, K is positive definite exactly when J03 > J02 (tests/analysis/chapter4_test.cpp,
// the Schur complement J3* - J2* - 2 Ip = J03 - J02; J2*, J3* > J1* hold on this grid).
TEST_F(EquilibriaTool, ChartOfOrientationA) {
  const Result r = run(kData +
                       "ch4/orientation-a-stable.toml --chart central_body.j2_kgm2=560:640:3 "
                       "central_body.j3_kgm2=580:660:3");
  ASSERT_EQ(r.status, 0) << r.err;
  const Rows t = parse(r.out);
  ASSERT_EQ(t.rows.size(), 9u);
  EXPECT_EQ(t.header[0], "central_body.j2_kgm2");
  int stable = 0;
  for (const auto& row : t.rows) {
    const double j2 = std::stod(row.at("central_body.j2_kgm2")),
                 j3 = std::stod(row.at("central_body.j3_kgm2"));
    EXPECT_EQ(row.at("valid"), "1");
    EXPECT_EQ(row.at("found"), "1");
    EXPECT_EQ(row.at("k_stable"), j3 > j2 ? "1" : "0") << j2 << " " << j3;
    EXPECT_LT(std::stod(row.at("orientation_drift")), 1e-9);  // (a) stays the equilibrium
    stable += j3 > j2;
  }
  EXPECT_EQ(stable, 6);
}

// Issue 31: the same key twice made a chart whose rows were labelled with the wrong values.
TEST_F(EquilibriaTool, AChartOverOneKeyTwiceIsRefused) {
  for (const char* flags : {"", " --periodic"}) {
    const Result r = run(path("rigid.toml") + flags +
                         " --chart central_body.j1_kgm2=300:350:2 central_body.j1_kgm2=310:320:2");
    EXPECT_EQ(r.status, 2) << flags << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("central_body.j1_kgm2"), std::string::npos) << r.err;
  }
}

// Issue 32: a sphere (J1 = J2 = J3) printed a warning per equilibrium found (~4000 lines):
// every orientation is an equilibrium, which one line says.
TEST_F(EquilibriaTool, ASphereGetsOneLineSayingEveryOrientationIsAnEquilibrium) {
  const Result r = run(path("rigid.toml") + " --starts 20 --set central_body.j1_kgm2=500" +
                       " --set central_body.j3_kgm2=500");
  ASSERT_EQ(r.status, 0) << r.err.substr(0, 1000);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err.substr(0, 1000);
  EXPECT_NE(r.err.find("every orientation is an equilibrium"), std::string::npos) << r.err;
  // A continuum that is not a sphere (plates free to turn about the axis of a spherical
  // body: body and plates turn together) is summarized in one line too.
  const Result c = run(kData +
                       "ch4/orientation-a-stable.toml --starts 10 --set central_body.j2_kgm2=500 "
                       "--set central_body.j3_kgm2=500");
  ASSERT_EQ(c.status, 0) << c.err.substr(0, 1000);
  EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << c.err.substr(0, 1000);
  EXPECT_NE(c.err.find("not isolated"), std::string::npos) << c.err;
}

}  // namespace
