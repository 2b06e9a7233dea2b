// dsdsa-compare end to end: the built binary on small files in a temp directory.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/tool_helpers.hpp"

namespace {

namespace fs = std::filesystem;

using Result = dsdsa::testing::ToolResult;
using dsdsa::testing::slurp;

class CompareTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("dsdsa-compare-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));  // two test runs at once never share it
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A at theta 0, 2, ..., 20; B at the odd theta 1..19 (so A's 0 and 20 lie outside B).
    // pitch_deg: A = theta, B = 1.01 theta (diff 0.01 theta); u1_x1_m: B = A + 0.002.
    std::ostringstream a, b;
    a << "# test A\ntheta_deg\tpitch_deg\tu1_x1_m\troll_deg\n";
    for (int th = 0; th <= 20; th += 2) a << th << '\t' << th << "\t0.5\t0\n";
    b << "# test B\ntheta_deg\tpitch_deg\tu1_x1_m\n";
    for (int th = 1; th <= 19; th += 2) b << th << '\t' << 1.01 * th << "\t0.502\n";
    write("a.tsv", a.str());
    write("b.tsv", b.str());
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }

  Result run(const std::string& args, const std::string& stdin_name = "") const {
    std::string cmd = std::string(DSDSA_BINARY_DIR "/dsdsa-compare ") + args + " >" + path("out") +
                      " 2>" + path("err");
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

/// The numbers of the summary row of `column` in the tool's output.
std::vector<double> rowOf(const std::string& out, const std::string& column) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(column + "\t", 0) == 0) {
      std::istringstream cells(line.substr(column.size() + 1));
      std::vector<double> v;
      for (double x; cells >> x;) v.push_back(x);
      return v;
    }
  return {};
}

// Largest compared A theta is 18 (B covers [1, 19]): pitch diff 0.01 * 18 there.
constexpr double kPitchMaxDiff = 0.01 * 18;
constexpr double kU1Diff = 0.002;

TEST_F(CompareTool, DefaultColumnsAndSummary) {
  const Result r = run(path("a.tsv") + " " + path("b.tsv"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("# A: " + path("a.tsv")), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("9 compared, 2 of A outside"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("roll_deg"), std::string::npos) << "roll_deg is only in A";
  const auto pitch = rowOf(r.out, "pitch_deg");
  ASSERT_EQ(pitch.size(), 5u) << r.out;
  EXPECT_NEAR(pitch[0], kPitchMaxDiff, 1e-10);
  EXPECT_EQ(pitch[2], 18.0);
  EXPECT_EQ(pitch[3], 18.0);  // max |A|
  const auto u1 = rowOf(r.out, "u1_x1_m");
  ASSERT_EQ(u1.size(), 5u) << r.out;
  EXPECT_NEAR(u1[0], kU1Diff, 1e-12);
  EXPECT_NEAR(u1[1], kU1Diff, 1e-12);  // rms of a constant difference
}

TEST_F(CompareTool, ToleranceExitCodes) {
  const std::string ab = path("a.tsv") + " " + path("b.tsv");
  EXPECT_EQ(run(ab + " --tol 0.2").status, 0);
  const Result r = run(ab + " --tol 0.1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("pitch_deg"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("u1_x1_m"), std::string::npos) << r.err;
  const Result quiet = run(ab + " --tol 0.001 --quiet");
  EXPECT_EQ(quiet.status, 1);
  EXPECT_TRUE(quiet.out.empty());
  EXPECT_NE(quiet.err.find("u1_x1_m"), std::string::npos) << quiet.err;
}

TEST_F(CompareTool, MissingColumnIsExit2) {
  const Result r = run(path("a.tsv") + " " + path("b.tsv") + " --columns pitch_deg,roll_deg");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(path("b.tsv") + ":2: no column 'roll_deg'"), std::string::npos) << r.err;
}

TEST_F(CompareTool, NonNumericCellIsExit2WithLine) {
  write("bad.tsv", "# m\n# n\ntheta_deg\tpitch_deg\n1\t1\n2\t2\n3\tx3\n");
  const Result r = run(path("a.tsv") + " " + path("bad.tsv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(path("bad.tsv") + ":6:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pitch_deg"), std::string::npos) << r.err;
}

TEST_F(CompareTool, OtherBadInputIsExit2) {
  const Result missing = run(path("a.tsv") + " " + path("nope.tsv"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("nope.tsv"), std::string::npos) << missing.err;
  write("notheta.tsv", "t_min\tpitch_deg\n0\t1\n");
  const Result notheta = run(path("a.tsv") + " " + path("notheta.tsv"));
  EXPECT_EQ(notheta.status, 2);
  EXPECT_NE(notheta.err.find("notheta.tsv:1: no column 'theta_deg'"), std::string::npos);
  EXPECT_EQ(run("- -", "a.tsv").status, 2);
  EXPECT_EQ(run(path("a.tsv")).status, 2);  // B missing
  EXPECT_EQ(run(path("a.tsv") + " " + path("b.tsv") + " --tol -1").status, 2);
}

// Issue 31: --tol nan passed every column; --tol -1 printed a 309-digit bound.
TEST_F(CompareTool, ANonNumericOrNegativeToleranceIsExit2WithOneLine) {
  for (const char* tol : {"nan", "-nan", "-1", "-inf", "inf", "x"}) {
    SCOPED_TRACE(tol);
    const Result r = run(path("a.tsv") + " " + path("b.tsv") + " --tol " + tol);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("--tol"), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 160u) << r.err;
  }
}

// Issue 31: a nan (or an empty cell) in theta_deg dropped its row silently.
TEST_F(CompareTool, AMissingThetaIsExit2NamingTheLine) {
  for (const char* theta : {"nan", "", "inf"}) {
    SCOPED_TRACE(theta);
    write("gap.tsv", std::string("# m\ntheta_deg\tpitch_deg\tu1_x1_m\n1\t1\t0.5\n") + theta +
                         "\t2\t0.5\n5\t5\t0.5\n");
    for (const std::string& args :
         {path("a.tsv") + " " + path("gap.tsv"), path("gap.tsv") + " " + path("b.tsv")}) {
      const Result r = run(args);
      EXPECT_EQ(r.status, 2) << args;
      EXPECT_TRUE(r.out.empty()) << r.out;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_NE(r.err.find(path("gap.tsv") + ":4: theta_deg"), std::string::npos) << r.err;
    }
  }
}

TEST_F(CompareTool, ReadsStdin) {
  const Result r = run("- " + path("b.tsv") + " --columns u1_x1_m", "a.tsv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("# A: <stdin>"), std::string::npos) << r.out;
  const auto u1 = rowOf(r.out, "u1_x1_m");
  ASSERT_EQ(u1.size(), 5u) << r.out;
  EXPECT_NEAR(u1[0], kU1Diff, 1e-12);
  EXPECT_TRUE(rowOf(r.out, "pitch_deg").empty());
}

TEST_F(CompareTool, PlotWritesPng) {
  const std::string png = path("cmp.png");
  const Result r = run(path("a.tsv") + " " + path("b.tsv") + " --plot " + png);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_FALSE(fs::exists(png + ".tmp"));
  EXPECT_EQ(run(path("a.tsv") + " " + path("b.tsv") + " --plot " + path("no/dir/x.png")).status, 2);
}

TEST_F(CompareTool, HelpHasExample) {
  const Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("Example"), std::string::npos);
  EXPECT_NE(r.out.find("--tol"), std::string::npos);
}

}  // namespace
