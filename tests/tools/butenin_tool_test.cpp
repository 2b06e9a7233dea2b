// dsdsa-butenin end to end: the built binary on the Chapter 5 data files, against
// dsdsa-sim on the same files, and its refusals.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/table.hpp"
#include "support/tool_helpers.hpp"

namespace {

namespace fs = std::filesystem;

using Result = dsdsa::testing::ToolResult;
using dsdsa::testing::slurp;

std::string data(const std::string& name) { return std::string(DSDSA_SOURCE_DIR "/data/") + name; }

class ButeninTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("dsdsa-butenin-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));  // two test runs at once never share it
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  Result run(const std::string& tool, const std::string& args,
             const std::string& out = "out") const {
    const std::string cmd = std::string(DSDSA_BINARY_DIR "/") + tool + " " + args + " >" +
                            path(out) + " 2>" + path(out + ".err");
    const int rc = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    r.out = slurp(path(out));
    r.err = slurp(path(out + ".err"));
    return r;
  }
  fs::path dir_;
};

/// Max |butenin - sim| of a column over the common samples (same theta grid).
double maxDiff(const dsdsa::io::Table& a, const dsdsa::io::Table& b, const std::string& col) {
  const auto x = a.values(col), y = b.values(col), ta = a.values("theta_deg"),
             tb = b.values("theta_deg");
  EXPECT_EQ(x.size(), y.size());
  double m = 0;
  for (size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    EXPECT_NEAR(ta[i], tb[i], 1e-9);
    m = std::max(m, std::abs(x[i] - y[i]));
  }
  return m;
}

/// Max |column| of a table.
double maxAbs(const dsdsa::io::Table& t, const std::string& col) {
  double m = 0;
  for (const double v : t.values(col)) m = std::max(m, std::abs(v));
  return m;
}

TEST_F(ButeninTool, AgreesWithTheSimulatorOnTheDataFiles) {
  // Cases 1 and 8 over 0..30 deg. --literal: the tolerances the tool test was written with
  // (pitch 0.26 and 0.32 deg, u/l 5.3e-4 and 1.22e-2, l = 3 m). The default: the orders of
  // the neglected terms of tests/analysis/butenin_solution_test.cpp, Dalpha max |pitch| and
  // Dalpha / (2 pi) max |u| of the numerical run (Dalpha = 30 deg in both).
  const struct {
    int k;
    double pitch_deg, u_m;
  } cases[] = {{1, 0.26, 5.3e-4 * 3}, {8, 0.32, 1.22e-2 * 3}};
  const double dalpha = 30.0 * M_PI / 180.0;
  for (const auto& c : cases) {
    const std::string f = data("ch5/case" + std::to_string(c.k) + ".toml");
    const Result s = run("dsdsa-sim", f + " --theta-end 30 --step 0.25 -q", "s");
    ASSERT_EQ(s.status, 0) << s.err;
    const auto ts = dsdsa::io::readTableFile(path("s"));
    for (const bool literal : {true, false}) {
      const Result b = run("dsdsa-butenin",
                           f + " --theta-end 30 --step 0.25" + (literal ? " --literal" : ""), "b");
      ASSERT_EQ(b.status, 0) << b.err;
      const auto tb = dsdsa::io::readTableFile(path("b"));
      for (const char* col : {"theta_deg", "orbit", "t_min", "pitch_deg", "u1_x1_m"}) {
        EXPECT_GE(tb.column(col), 0) << col;
        EXPECT_EQ(tb.column(col), ts.column(col)) << col;  // same first columns
      }
      const double pitch_tol = literal ? c.pitch_deg : dalpha * maxAbs(ts, "pitch_deg");
      const double u_tol = literal ? c.u_m : dalpha / (2 * M_PI) * maxAbs(ts, "u1_x1_m");
      EXPECT_LT(maxDiff(tb, ts, "pitch_deg"), pitch_tol) << "Case " << c.k << " " << literal;
      EXPECT_LT(maxDiff(tb, ts, "u1_x1_m"), u_tol) << "Case " << c.k << " " << literal;
      EXPECT_LT(maxDiff(tb, ts, "t_min"), 1e-9);
      // dsdsa-compare reads both directly: u1_x1_m [m] is in both, U only in dsdsa-butenin's.
      const Result cmp = run("dsdsa-compare", path("s") + " " + path("b"), "c");
      EXPECT_EQ(cmp.status, 0) << cmp.err;
      EXPECT_NE(cmp.out.find("\npitch_deg\t"), std::string::npos) << cmp.out;
      EXPECT_NE(cmp.out.find("\nu1_x1_m\t"), std::string::npos) << cmp.out;
      EXPECT_EQ(cmp.out.find("\nU\t"), std::string::npos) << cmp.out;
    }
  }
}

TEST_F(ButeninTool, MetadataAndCoefficients) {
  const std::string f = data("ch5/case2.toml");
  const Result b = run("dsdsa-butenin", f + " --theta-end 2 --step 1", "b");
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.out.find("# dsdsa-butenin "), std::string::npos);
  EXPECT_NE(b.out.find("# input: " + f + " fnv1a64:"), std::string::npos);
  EXPECT_NE(b.out.find("# options: --theta-end 2 --step 1 --alpha-order 1\n"), std::string::npos);
  EXPECT_NE(b.out.find("hand-off modal, rates exact"), std::string::npos);
  EXPECT_NE(b.out.find("# U = 2 u1_x1 / l: the thesis' printed U"), std::string::npos);
  // The U column is the thesis' U = 2 u1_x1 / l (issue 15): Case 2 starts at U(0) = 0.1.
  const auto tb = dsdsa::io::readTableFile(path("b"));
  const auto u = tb.values("u1_x1_m"), U = tb.values("U");
  ASSERT_EQ(u.size(), U.size());
  for (size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(U[i], 2 * u[i] / 3.0, 1e-12);
  EXPECT_NEAR(U.front(), 0.1, 1e-12);
  // --refined is the default; --literal reads Sections 5.2-5.3 literally.
  const Result r = run("dsdsa-butenin", f + " --theta-end 2 --step 1 --refined", "r");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, b.out);
  const Result l = run("dsdsa-butenin", f + " --theta-end 2 --step 1 --literal", "l");
  ASSERT_EQ(l.status, 0) << l.err;
  EXPECT_NE(l.out.find("--literal --alpha-order 0\n"), std::string::npos);
  EXPECT_NE(l.out.find("hand-off physical state, rates A w cos(tau)"), std::string::npos);
  EXPECT_NE(l.out, b.out);
  const Result c = run("dsdsa-butenin", f + " --coefficients");
  ASSERT_EQ(c.status, 0) << c.err;
  for (const char* s : {"During slew", "After slew", "psi = ", "U   = ", "psi0 (5.8)",
                        "forcing components", "U = 2 u1_x1 / l"})
    EXPECT_NE(c.out.find(s), std::string::npos) << s;
}

TEST_F(ButeninTool, RefusesWhatIsNotAPlanarSingleBeamSlew) {
  const struct {
    std::string args, words;
  } bad[] = {
      {data("ch3/config2.toml"), "appendages"},
      {data("ch3/config1.toml"), "appendages"},
      {data("ch5/case1.toml") + " --set orbit.eccentricity=0.05", "circular"},
      {data("ch5/case1.toml") + " --set 'appendage[1].modes_y=1'", "in-plane mode"},
      {data("ch5/case1.toml") + " --set 'appendage[1].y_axis=\"+y0\"'",
       "beam frame"},  // out of plane
      {data("ch5/case1.toml") + " --step 0", "step"},
      {data("ch5/no-such-file.toml"), ""},
  };
  for (const auto& c : bad) {
    const Result r = run("dsdsa-butenin", c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
    EXPECT_NE(r.err.find("dsdsa-butenin: "), std::string::npos) << c.args;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << c.args << "\n" << r.err;
  }
}

}  // namespace
