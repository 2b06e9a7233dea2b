// Relative equilibria of a single triaxial rigid body in a circular orbit (issue 5).
#include <gtest/gtest.h>

#include "analysis/equilibria.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

TEST(AnalysisRigid, AllTwentyFourEquilibriaAndTheLagrangeOnesStable) {
  const double J[3] = {300, 500, 700};
  analysis::SearchOptions opt;
  opt.starts = 150;
  const std::vector<analysis::Equilibrium> eq =
      analysis::findEquilibria(testing::rigidBody(J[0], J[1], J[2]), opt);
  ASSERT_EQ(eq.size(), 24u);
  int stable = 0, singular_chart = 0;
  for (const analysis::Equilibrium& e : eq) {
    const Eigen::Matrix3d& A = e.orientation;
    // Principal axes along the orbital axes, with signs: A is a signed permutation.
    EXPECT_LT((A.cwiseAbs() - A.cwiseAbs().array().round().matrix()).norm(), 1e-9) << A;
    // Moments about the orbital axes: J_X = sum_i J_i A(i,0)^2 etc.
    Eigen::Vector3d Jo = Eigen::Vector3d::Zero();
    for (int o = 0; o < 3; ++o)
      for (int i = 0; i < 3; ++i) Jo[o] += J[i] * A(i, o) * A(i, o);
    const bool lagrange = Jo[0] == J[0] && Jo[2] == J[2];  // minor along LV, major along ON
    // V_e / n^2 = V_g / n^2 - T0 / n^2 = 1/2 (3 J_XX - tr J) - 1/2 J_ZZ (MacCullagh; the
    // orbital rate about Z).
    EXPECT_NEAR(e.potential, 0.5 * (3 * Jo[0] - (J[0] + J[1] + J[2])) - 0.5 * Jo[2], 1e-12 * 1500);
    const bool k_stable = e.stability.k_verdict == analysis::KVerdict::Definite;
    EXPECT_EQ(k_stable, lagrange) << analysis::orientationName(A);
    stable += k_stable;
    // Linearized verdict against the classical closed forms: pitch 3 (J_Y - J_X) > 0 and
    // roll/yaw s^4 + b s^2 + c = 0 with kr = (J_Z - J_X)/J_Y, ky = (J_Z - J_Y)/J_X.
    const double kr = (Jo[2] - Jo[0]) / Jo[1], ky = (Jo[2] - Jo[1]) / Jo[0];
    const double b = 1 + 3 * kr + kr * ky, c = 4 * kr * ky;
    const bool linear = Jo[1] > Jo[0] && b > 0 && c > 0 && b * b > 4 * c;
    EXPECT_EQ(e.stability.linear_verdict == analysis::LinearVerdict::Stable, linear)
        << analysis::orientationName(A);
    // A regular chart: the reported angles are far from roll = 90 deg.
    EXPECT_GT(std::abs(std::cos(e.q[1])), 0.5);
    // z0 along +-X: roll = +-90 deg in the plain chart; reported in a re-centred chart.
    if (std::abs(A(2, 0)) > 0.5) {
      ++singular_chart;
      EXPECT_FALSE(e.chart.isIdentity(1e-12));
      EXPECT_LT(e.q.head(3).norm(), 1e-9);
    }
    EXPECT_LT(e.gradient_norm, 1e-12 * 1500);
  }
  EXPECT_EQ(stable, 4);
  EXPECT_EQ(singular_chart, 8);
}

}  // namespace
}  // namespace dsdsa
