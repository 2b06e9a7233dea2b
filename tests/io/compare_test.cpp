#include "io/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "dsdsa_error.hpp"

namespace dsdsa::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Linear interpolation of a linear column is exact up to a few ulps of values ~25.
constexpr double kInterpTol = 1e-12;

Table makeTable(const std::string& source, std::vector<std::string> columns,
                std::vector<std::vector<double>> rows) {
  Table t;
  t.source = source;
  t.header_line = 1;
  t.columns = std::move(columns);
  t.rows = std::move(rows);
  return t;
}

// A at theta = 0, 1, ..., 10: x = 2 theta + 1, y = -3 theta.
Table tableA(double nan_x_at_theta = -1.0) {
  std::vector<std::vector<double>> rows;
  for (int i = 0; i <= 10; ++i) {
    const double th = i;
    rows.push_back({th, th == nan_x_at_theta ? kNaN : 2 * th + 1, -3 * th, 0.0, 0.0, 7.0});
  }
  return makeTable("a.tsv", {"theta_deg", "x", "y", "orbit", "t_min", "only_a"}, rows);
}

// B at irregular theta in [0.5, 8.3] (none an integer except the kink 4.0):
// x = 2.1 theta + 1 (diff 0.1 theta), y = -3 theta + 0.2 (4 - |theta - 4|) (diff peaks at 4).
const std::vector<double> kThetaB = {0.5, 1.3, 2.1, 2.9, 3.7, 4.0, 4.5, 5.3, 6.1, 6.9, 7.7, 8.3};
double bump(double th) { return 0.2 * (4.0 - std::abs(th - 4.0)); }

Table tableB(double nan_y_at_theta = -1.0) {
  std::vector<std::vector<double>> rows;
  for (double th : kThetaB)
    rows.push_back({th, 2.1 * th + 1, th == nan_y_at_theta ? kNaN : -3 * th + bump(th), 1.0});
  return makeTable("b.tsv", {"theta_deg", "x", "y", "orbit"}, rows);
}

std::string errorOf(const Table& a, const Table& b, const std::vector<std::string>& cols) {
  try {
    compareTables(a, b, cols);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Compare, DefaultColumnsAreCommonOnesExceptThetaOrbitTime) {
  EXPECT_EQ(defaultColumns(tableA(), tableB()), (std::vector<std::string>{"x", "y"}));
}

TEST(Compare, InterpolatesBOntoAsThetaSamples) {
  const Comparison c = compareTables(tableA(), tableB(), {"x", "y"});
  // A's theta 1..8 lie in [0.5, 8.3]; 0, 9 and 10 do not.
  EXPECT_EQ(c.samples, 8u);
  EXPECT_EQ(c.outside_range, 3u);
  EXPECT_EQ(c.theta_min_deg, 0.5);
  EXPECT_EQ(c.theta_max_deg, 8.3);
  double sum_x = 0.0, sum_y = 0.0;
  for (int th = 1; th <= 8; ++th) {
    sum_x += std::pow(0.1 * th, 2);
    sum_y += std::pow(bump(th), 2);
  }
  const ColumnDiff& x = c.columns[0];
  EXPECT_EQ(x.column, "x");
  EXPECT_EQ(x.samples, 8u);
  EXPECT_NEAR(x.max_abs_diff, 0.8, kInterpTol);
  EXPECT_EQ(x.theta_at_max_deg, 8.0);
  EXPECT_NEAR(x.rms_diff, std::sqrt(sum_x / 8), kInterpTol);
  EXPECT_EQ(x.max_abs_a, 17.0);
  EXPECT_NEAR(x.rel_err, 0.8 / 17.0, kInterpTol);

  const ColumnDiff& y = c.columns[1];
  EXPECT_NEAR(y.max_abs_diff, bump(4.0), kInterpTol);
  EXPECT_EQ(y.theta_at_max_deg, 4.0);
  EXPECT_NEAR(y.rms_diff, std::sqrt(sum_y / 8), kInterpTol);
  EXPECT_EQ(y.max_abs_a, 24.0);
  EXPECT_NEAR(y.rel_err, bump(4.0) / 24.0, kInterpTol);
}

TEST(Compare, SkipsNaNOnEitherSide) {
  // x is NaN in A at theta 2; y is NaN in B at 4.5, which brackets A's theta 5 only.
  const Comparison c = compareTables(tableA(2.0), tableB(4.5), {"x", "y"});
  EXPECT_EQ(c.samples, 8u);
  EXPECT_EQ(c.columns[0].samples, 7u);
  EXPECT_EQ(c.columns[1].samples, 7u);
  double sum_y = 0.0;
  for (int th : {1, 2, 3, 4, 6, 7, 8}) sum_y += std::pow(bump(th), 2);
  EXPECT_NEAR(c.columns[1].rms_diff, std::sqrt(sum_y / 7), kInterpTol);
  EXPECT_EQ(c.columns[1].theta_at_max_deg, 4.0);
}

TEST(Compare, NothingComparedAndZeroReference) {
  const Table a = makeTable("a", {"theta_deg", "zero", "gap"}, {{0, 0, kNaN}, {1, 0, kNaN}});
  const Table b = makeTable("b", {"theta_deg", "zero", "gap"}, {{0, 0.1, 1}, {1, -0.1, 1}});
  const Comparison c = compareTables(a, b, {"zero", "gap"});
  EXPECT_NEAR(c.columns[0].max_abs_diff, 0.1, 1e-15);
  EXPECT_EQ(c.columns[0].max_abs_a, 0.0);
  EXPECT_TRUE(std::isnan(c.columns[0].rel_err));
  EXPECT_EQ(c.columns[1].samples, 0u);
  EXPECT_TRUE(std::isnan(c.columns[1].max_abs_diff));
  // "gap" compared nothing, so it fails any tolerance; "zero" (0.1) fails only below 0.1.
  EXPECT_EQ(failingColumns(c, 0.2), (std::vector<std::string>{"gap"}));
  EXPECT_EQ(failingColumns(c, 0.05), (std::vector<std::string>{"zero", "gap"}));
}

TEST(Compare, InterpolateEdges) {
  const std::vector<double> th = {1.0, 2.0, 2.0, 4.0};
  const std::vector<double> v = {10.0, 20.0, 30.0, 50.0};
  EXPECT_TRUE(std::isnan(interpolate(th, v, 0.5)));
  EXPECT_TRUE(std::isnan(interpolate(th, v, 4.5)));
  EXPECT_EQ(interpolate(th, v, 1.0), 10.0);
  EXPECT_EQ(interpolate(th, v, 4.0), 50.0);
  EXPECT_DOUBLE_EQ(interpolate(th, v, 1.5), 15.0);
  EXPECT_DOUBLE_EQ(interpolate(th, v, 3.0), 40.0);  // after the repeated theta 2
}

TEST(Compare, RefusesBadInput) {
  EXPECT_NE(errorOf(tableA(), tableB(), {"x", "only_a"}).find("b.tsv:1: no column 'only_a'"),
            std::string::npos);
  EXPECT_NE(errorOf(tableA(), tableB(), {"nope"}).find("a.tsv:1: no column 'nope'"),
            std::string::npos);
  Table no_theta = tableB();
  no_theta.columns[0] = "time_s";
  EXPECT_NE(errorOf(tableA(), no_theta, {"x"}).find("b.tsv:1: no column 'theta_deg'"),
            std::string::npos);
  Table far = tableB();
  for (auto& r : far.rows) r[0] += 100.0;
  EXPECT_NE(errorOf(tableA(), far, {"x"}).find("do not overlap"), std::string::npos);
  Table backwards = tableB();
  std::swap(backwards.rows[2], backwards.rows[3]);
  EXPECT_NE(errorOf(tableA(), backwards, {"x"}).find("b.tsv: theta_deg decreases at data row 4"),
            std::string::npos);
  EXPECT_NE(errorOf(tableA(), tableB(), {}).find("no columns"), std::string::npos);
}

TEST(Compare, WritesSummaryTable) {
  const Table a = tableA(), b = tableB();
  const Comparison c = compareTables(a, b, {"x", "y"});
  std::ostringstream out;
  writeComparison(out, c, a, b, 0.5);
  std::istringstream in(out.str());
  std::vector<std::string> meta, rows;
  for (std::string line; std::getline(in, line);) (line[0] == '#' ? meta : rows).push_back(line);
  const auto has = [&](const std::string& s) {
    for (const auto& m : meta)
      if (m.find(s) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has("A: a.tsv"));
  EXPECT_TRUE(has("B: b.tsv"));
  EXPECT_TRUE(has("8 compared, 3 of A outside"));
  EXPECT_TRUE(has("tolerance: 0.5"));
  EXPECT_TRUE(has("exceeds tolerance: x, y"));  // both maxima are 0.8 > 0.5
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], "column\tmax_abs_diff\trms_diff\ttheta_at_max_deg\tmax_abs_A\trel_err");
  std::istringstream row(rows[1]);
  std::string name;
  double max_abs = 0, rms = 0, theta = 0, max_a = 0, rel = 0;
  row >> name >> max_abs >> rms >> theta >> max_a >> rel;
  EXPECT_EQ(name, "x");
  EXPECT_NEAR(max_abs, 0.8, 1e-11);
  EXPECT_EQ(theta, 8.0);
  EXPECT_EQ(max_a, 17.0);
  EXPECT_NEAR(rel, 0.8 / 17.0, 1e-11);
}

TEST(Compare, GnuplotScriptHasOnePanelPerColumn) {
  const Table a = tableA(), b = tableB();
  const std::string s =
      gnuplotScript(compareTables(a, b, {"x", "y"}), a, b, "pngcairo", "it's.png");
  EXPECT_NE(s.find("set terminal pngcairo"), std::string::npos);
  EXPECT_NE(s.find("set output 'it''s.png'"), std::string::npos);
  EXPECT_NE(s.find("set multiplot layout 2,1"), std::string::npos);
  EXPECT_NE(s.find("plot $A using 1:2 with lines"), std::string::npos);
  EXPECT_NE(s.find("$B using 1:3 with points"), std::string::npos);
}

// Issue 12: a newline in a name would end gnuplot's string and start code. A source name is
// escaped into the title; an output path with a control character is refused.
TEST(Compare, GnuplotScriptNeverCarriesAControlCharacter) {
  Table a = tableA(), b = tableB();
  a.source = "x\nsystem(\"touch PWNED\")\n#";
  const std::string s = gnuplotScript(compareTables(a, b, {"x", "y"}), a, b, "pngcairo", "out.png");
  EXPECT_EQ(s.find("\nsystem("), std::string::npos) << s;
  EXPECT_NE(s.find("x\\nsystem(\"touch PWNED\")\\n#"), std::string::npos) << s;
  EXPECT_THROW(gnuplotScript(compareTables(a, b, {"x", "y"}), a, b, "pngcairo", "a\nb.png"),
               std::invalid_argument);
}

}  // namespace
}  // namespace dsdsa::io
