// Periodic solutions in an elliptic orbit and their Floquet stability (issue 17).
#include "analysis/equivalent_potential.hpp"
#include "analysis/periodic.hpp"

#include <gtest/gtest.h>

#include <complex>

#include "dynamics/equations.hpp"
#include "dynamics/integrate.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

// Moments about x0, y0, z0 [kg m^2]: with x0 along the local vertical and z0 along the
// orbit normal (the identity orientation), the Lagrange configuration; K = (J2 - J1) / J3
// = 0.69, 3 K - 1 = 1.07 (the planar forced response 2 e sin(theta) / (3 K - 1) is small).
constexpr double kJ1 = 100, kJ2 = 500, kJ3 = 580;

analysis::Equilibrium lagrange(const model::SpacecraftDescription& d) {
  const std::optional<analysis::Equilibrium> eq =
      analysis::refineEquilibrium(analysis::circularDescription(d), Eigen::VectorXd::Zero(3));
  EXPECT_TRUE(eq.has_value());
  return *eq;
}

TEST(AnalysisPeriodic, RigidPitchSolutionSatisfiesBeletskyAndCloses) {
  const double e = 0.1, K = (kJ2 - kJ1) / kJ3;
  const model::SpacecraftDescription d = testing::rigidBody(kJ1, kJ2, kJ3, e);
  const analysis::PeriodicSolution p = analysis::continuePeriodicSolution(d, lagrange(d));
  ASSERT_TRUE(p.converged) << "reached e = " << p.eccentricity;
  EXPECT_EQ(p.eccentricity, e);
  EXPECT_LT(p.closure, 1e-11);
  // Planar: yaw and roll and their rates stay zero (the in-plane problem decouples).
  EXPECT_LT(p.q0.head(2).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(p.qd0.head(2).cwiseAbs().maxCoeff(), 1e-12);
  // At perigee the solution passes pitch = 0 (the solution is odd in theta) with rate near
  // the linear forced response 2 e / (3 K - 1) (to O(e^2) relative).
  EXPECT_LT(std::abs(p.q0[2]), 1e-10);
  const double linear = 2 * e / (3 * K - 1);
  EXPECT_NEAR(p.qd0[2], linear, 0.2 * std::abs(linear)) << p.qd0.transpose();

  // The project's integrator from the found initial state returns to it after one orbit.
  const model::Spacecraft sc(d);
  model::State s0;
  s0.theta = 0;
  s0.q = p.q0;
  s0.qd = p.qd0;
  std::vector<double> th;
  for (int k = 0; k <= 64; ++k) th.push_back(2 * M_PI * k / 64);
  dynamics::IntegratorOptions o;
  o.rtol = 1e-13;
  o.atol = 1e-14;
  o.method = dynamics::Method::Rkf78;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, th, o);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  const model::State& end = r.samples.back();
  EXPECT_LT((end.q - s0.q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((end.qd - s0.qd).cwiseAbs().maxCoeff(), 1e-9);

  // Beletsky's planar pitch equation along the solution, psi = dsdsa's pitch (q[2], about
  // the orbit normal Z, positive in the sense of the orbital motion): the other sign,
  // psi = -pitch, leaves the forcing term 4 e sin(theta) unbalanced, which is checked too.
  double worst = 0, worst_flipped = 0;
  for (const model::State& s : r.samples) {
    const double psi = s.q[2], dpsi = s.qd[2];
    const double ddpsi = dynamics::accelerations(sc, s)[2];
    auto residual = [&](double sgn) {
      return (1 + e * std::cos(s.theta)) * sgn * ddpsi -
             2 * e * std::sin(s.theta) * (1 + sgn * dpsi) +
             3 * K * std::sin(sgn * psi) * std::cos(sgn * psi);
    };
    worst = std::max(worst, std::abs(residual(+1)));
    worst_flipped = std::max(worst_flipped, std::abs(residual(-1)));
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(worst_flipped, 0.1);
}

// For each multiplier, its reciprocal is among them (to tol), and the product is 1.
void expectSymplectic(const analysis::FloquetReport& f, double tol) {
  for (int i = 0; i < f.multipliers.size(); ++i) {
    double nearest = INFINITY;
    for (int j = 0; j < f.multipliers.size(); ++j)
      nearest = std::min(nearest, std::abs(f.multipliers[j] * f.multipliers[i] - 1.0));
    EXPECT_LT(nearest, tol) << "multiplier " << f.multipliers[i] << " has no reciprocal";
  }
  EXPECT_NEAR(f.multiplier_product, 1.0, tol);
}

TEST(AnalysisPeriodic, MultipliersComeInReciprocalPairs) {
  const model::SpacecraftDescription d = testing::rigidBody(kJ1, kJ2, kJ3, 0.1);
  const analysis::PeriodicSolution p = analysis::continuePeriodicSolution(d, lagrange(d));
  ASSERT_TRUE(p.converged);
  expectSymplectic(p.floquet, 1e-8);
  EXPECT_GE(p.floquet.max_abs_multiplier, 1.0 - 1e-8);  // a product of 1: none all inside
  // An unstable one: the pitch-unstable orientation (major axis along the vertical:
  // body y0 along X), real multipliers mu, 1/mu.
  const Eigen::Matrix3d A = analysis::orientationFromName("x0=+Y y0=-X z0=+Z");
  analysis::Equilibrium eq;
  {
    const std::optional<analysis::Equilibrium> e0 = analysis::refineEquilibrium(
        analysis::withChart(analysis::circularDescription(d), A), Eigen::VectorXd::Zero(3));
    ASSERT_TRUE(e0.has_value());
    eq = *e0;
  }
  const analysis::PeriodicSolution u = analysis::continuePeriodicSolution(d, eq);
  ASSERT_TRUE(u.converged) << u.eccentricity;
  expectSymplectic(u.floquet, 1e-8);
  EXPECT_EQ(u.floquet.verdict, analysis::FloquetVerdict::Unstable);
  EXPECT_GT(u.floquet.max_abs_multiplier, 2.0);
}

TEST(AnalysisPeriodic, SmallEccentricityRecoversTheGyroscopicFrequencies) {
  for (double e : {0.0, 1e-5}) {
    const model::SpacecraftDescription d = testing::rigidBody(kJ1, kJ2, kJ3, e);
    const analysis::Equilibrium eq = lagrange(d);
    const analysis::PeriodicSolution p = analysis::continuePeriodicSolution(d, eq);
    ASSERT_TRUE(p.converged);
    const std::vector<double>& w = eq.stability.frequencies_cpo;
    ASSERT_EQ(w.size(), 3u);  // pitch and the two roll-yaw modes
    EXPECT_EQ(p.floquet.verdict, analysis::FloquetVerdict::Stable);
    EXPECT_LT(std::abs(p.floquet.max_abs_multiplier - 1.0), 1e-6);
    // Each frequency omega [cycles per orbit] gives the pair exp(+-2 pi i omega).
    const double tol = e == 0 ? 1e-8 : 1e-3;
    for (double om : w)
      for (int sgn : {+1, -1}) {
        const std::complex<double> target = std::polar(1.0, sgn * 2 * M_PI * om);
        double nearest = INFINITY;
        for (int j = 0; j < p.floquet.multipliers.size(); ++j)
          nearest = std::min(nearest, std::abs(p.floquet.multipliers[j] - target));
        EXPECT_LT(nearest, tol) << "e = " << e << ", omega = " << om << " cpo";
      }
  }
}

}  // namespace
}  // namespace dsdsa
