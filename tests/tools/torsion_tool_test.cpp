// dsdsa-sim on a beam with torsion modes (docs/model.md section 2.5): the twist columns
// u<i>_t<j>_rad, and the period of each shaft mode measured from the table against the
// clamped-free shaft frequency (2j - 1) pi / (2 L) sqrt(GJ / I_p).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "support/tool_helpers.hpp"

namespace dsdsa::testing {
namespace {

/// A 10 m shaft (GJ 500 N m^2, I_p 0.05 kg m) on a hub of huge inertia, gravity off, with an
/// initial twist in one mode.
std::string shaftFile(const std::string& initial) {
  const auto path = scratchDir() / "shaft.toml";
  std::ofstream(path) << "gravity_gradient = false\n"
                         "[orbit]\neccentricity = 0.0\nperiod_min = 90.0\n"
                         "[central_body]\nmass_kg = 1000.0\nj1_kgm2 = 1e12\nj2_kgm2 = 1e12\n"
                         "j3_kgm2 = 1.5e12\n"
                         "[[appendage]]\nname = \"shaft\"\ntype = \"beam\"\nmass_kg = 12.0\n"
                         "length_m = 10.0\nhinge_m = [0.5, 0.0, 0.0]\nz_axis = \"+x0\"\n"
                         "y_axis = \"+y0\"\ntorsion_modes = 2\ngj_nm2 = 500.0\n"
                         "polar_inertia_kgm = 0.05\n"
                         "[initial]\n"
                      << initial << "\n";
  return path.string();
}

/// The mean period [min] between upward zero crossings of a column (linear interpolation).
double periodOf(const io::Table& t, const std::string& column) {
  const std::vector<double> time = t.values("t_min"), x = t.values(column);
  std::vector<double> up;
  for (size_t k = 1; k < x.size(); ++k)
    if (x[k - 1] < 0 && x[k] >= 0)
      up.push_back(time[k - 1] - x[k - 1] * (time[k] - time[k - 1]) / (x[k] - x[k - 1]));
  if (up.size() < 3) return 0.0;
  return (up.back() - up.front()) / static_cast<double>(up.size() - 1);
}

TEST(TorsionTool, ShaftPeriodsFromTheTable) {
  const double w1 = M_PI / 20.0 * std::sqrt(500.0 / 0.05);  // rad/s
  for (int j : {1, 2}) {
    SCOPED_TRACE("mode " + std::to_string(j));
    const std::string name = "u1_t" + std::to_string(j);
    const double period_min = 2 * M_PI / ((2 * j - 1) * w1) / 60.0;
    const std::string span = " --minutes " + std::to_string(8 * period_min) + " --step-min " +
                             std::to_string(period_min / 80) + " --rtol 1e-11 --method rkf78 -q";
    const ToolResult r = runSim(shaftFile(name + "_rad = 0.001") + span);
    ASSERT_EQ(r.status, 0) << r.err;
    const io::Table t = parseTable(r.out);
    ASSERT_NE(std::find(t.columns.begin(), t.columns.end(), "u1_t1_rad"), t.columns.end());
    ASSERT_NE(std::find(t.columns.begin(), t.columns.end(), "u1_t2_rad"), t.columns.end());
    EXPECT_NEAR(periodOf(t, name + "_rad") / period_min, 1.0, 1e-4);
    // The other mode is not excited (the modes are orthogonal in mass and stiffness).
    EXPECT_LT(maxAbs(t, "u1_t" + std::to_string(3 - j) + "_rad"), 1e-9);
  }
}

}  // namespace
}  // namespace dsdsa::testing
