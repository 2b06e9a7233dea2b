// dsdsa-sim's control columns (docs/model.md section 10.1): the torque and its angular impulse,
// only with a [control] table, before jacobi_rel.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/spacecraft_file.hpp"
#include "run/sim_run.hpp"

namespace dsdsa {
namespace {

const std::string kBody = R"(
[orbit]
eccentricity = 0.0
period_min = 90.0
[central_body]
mass_kg = 1000.0
j1_kgm2 = 800.0
j2_kgm2 = 900.0
j3_kgm2 = 1000.0
[initial]
pitch_deg = 5.0
roll_deg = -2.0
[run]
theta_end_deg = 90.0
step_deg = 0.5
)";

size_t col(const run::SimResult& r, const std::string& name) {
  return static_cast<size_t>(std::ranges::find(r.columns, name) - r.columns.begin());
}

TEST(ControlColumns, OnlyWithAControlTable) {
  const io::SpacecraftFile f = io::parseSpacecraftFile(kBody, "free.toml");
  const run::SimResult r = run::simulate(f, f.run);
  EXPECT_EQ(col(r, "torque_x_nm"), r.columns.size());
  EXPECT_EQ(r.columns.back(), "jacobi_rel");
  EXPECT_TRUE(r.jacobi_conserved);
}

TEST(ControlColumns, TorqueAndItsImpulse) {
  const io::SpacecraftFile f = io::parseSpacecraftFile(
      kBody +
          "[control]\nlaw = \"pd\"\nnatural_frequency_cycles_per_orbit = 4\ndamping_ratio = 0.7\n",
      "pd.toml");
  const run::SimResult r = run::simulate(f, f.run);
  ASSERT_FALSE(r.stopped);
  EXPECT_FALSE(r.jacobi_conserved);
  EXPECT_EQ(r.columns.back(), "jacobi_rel");
  const std::vector<std::string> names = {"torque_x_nm",   "torque_y_nm",   "torque_z_nm",
                                          "impulse_x_nms", "impulse_y_nms", "impulse_z_nms"};
  const size_t first = col(r, "torque_x_nm");
  for (size_t k = 0; k < names.size(); ++k) ASSERT_EQ(r.columns.at(first + k), names[k]);
  const size_t t = col(r, "t_min");
  // The impulse is the time integral of the torque (trapezoidal rule over the rows) and
  // starts at zero; the pitch torque pushes the 5 deg error back.
  for (int a = 0; a < 3; ++a) EXPECT_EQ(r.rows.front()[first + 3 + a], 0.0);
  EXPECT_LT(r.rows.front()[first + 2], 0.0);
  for (int a = 0; a < 3; ++a) {
    double sum = 0;
    for (size_t k = 1; k < r.rows.size(); ++k)
      sum += 0.5 * (r.rows[k][first + a] + r.rows[k - 1][first + a]) *
             (r.rows[k][t] - r.rows[k - 1][t]) * 60.0;
    EXPECT_NEAR(r.rows.back()[first + 3 + a], sum, 1e-9 * std::abs(sum) + 1e-15);
  }
}

}  // namespace
}  // namespace dsdsa
