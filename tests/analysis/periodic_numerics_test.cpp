// The fast numerics of the periodic solutions (issue 17): chord Newton and the variational
// equations on an interpolated Jacobian give what full Newton with the Jacobian differenced
// at every stage gives (analysis/periodic.hpp, PeriodicOptions).
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>

#include "analysis/equivalent_potential.hpp"
#include "analysis/periodic.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

analysis::PeriodicOptions direct() {
  analysis::PeriodicOptions o;
  o.reuse_jacobian = false;
  o.interpolate_jacobian = false;
  return o;
}

// Each multiplier of a has one of b within tol.
void expectSameMultipliers(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) {
    double nearest = INFINITY;
    for (int j = 0; j < b.size(); ++j) nearest = std::min(nearest, std::abs(a[i] - b[j]));
    EXPECT_LT(nearest, tol) << "multiplier " << a[i];
  }
}

// Test Config 1 with both plates free (5 DOF; plate modes several times the orbit rate).
TEST(AnalysisPeriodicNumerics, FastRoutesGiveFullNewtonsSolutionAndMultipliers) {
  model::SpacecraftDescription d = testing::testConfig1();
  d.orbit.eccentricity = 0.01;
  const std::optional<analysis::Equilibrium> eq =
      analysis::refineEquilibrium(analysis::circularDescription(d), Eigen::VectorXd::Zero(5));
  ASSERT_TRUE(eq.has_value());
  const analysis::PeriodicSolution fast = analysis::continuePeriodicSolution(d, *eq);
  const analysis::PeriodicSolution full = analysis::continuePeriodicSolution(d, *eq, direct());
  ASSERT_TRUE(fast.converged && full.converged);
  EXPECT_EQ(fast.continuation_steps, full.continuation_steps);
  EXPECT_LT((fast.q0 - full.q0).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((fast.qd0 - full.qd0).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_NEAR(fast.floquet.max_abs_multiplier, full.floquet.max_abs_multiplier, 1e-8);
  EXPECT_EQ(fast.floquet.verdict, full.floquet.verdict);
  expectSameMultipliers(fast.floquet.multipliers, full.floquet.multipliers, 1e-8);
  // The point of it: far fewer evaluations of q'' (full Newton differences J at every stage).
  EXPECT_LT(5 * fast.work.rhs, full.work.rhs) << fast.work.rhs << " vs " << full.work.rhs;
  EXPECT_GT(fast.work.state_arcs, 0);
  EXPECT_EQ(full.work.state_arcs, 0);
}

// The one-orbit map's Jacobian both ways, at a state off any periodic solution.
TEST(AnalysisPeriodicNumerics, InterpolatedJacobianGivesTheDirectMonodromy) {
  model::SpacecraftDescription d = testing::testConfig1();
  d.orbit.eccentricity = 0.05;
  const model::Spacecraft sc(d);
  Eigen::VectorXd x0(10);
  x0 << 0.01, -0.02, 0.03, 0.05, -0.04, 0.0, 0.01, 0.02, -0.01, 0.03;
  analysis::PeriodicOptions o;
  o.max_steps = 200000;
  const analysis::OneOrbitMap a = analysis::oneOrbitMap(sc, x0, 0.0, o);
  const analysis::OneOrbitMap b = analysis::oneOrbitMap(sc, x0, 0.0, [&] {
    analysis::PeriodicOptions p = direct();
    p.max_steps = o.max_steps;
    return p;
  }());
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_LT((a.x_end - b.x_end).cwiseAbs().maxCoeff(), 1e-10);
  const double scale = b.monodromy.cwiseAbs().maxCoeff();
  EXPECT_LT((a.monodromy - b.monodromy).cwiseAbs().maxCoeff(), 1e-8 * scale);
  // A wrong Jacobian would show: the map is far from the identity here.
  EXPECT_GT((b.monodromy - Eigen::MatrixXd::Identity(10, 10)).cwiseAbs().maxCoeff(), 0.1);
}

}  // namespace
}  // namespace dsdsa
