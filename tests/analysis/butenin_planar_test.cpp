// The closed-form planar coefficients of the Chapter 5 class against the general
// equations of motion (dynamics::equationsOfMotion) at the same configurations.
#include <gtest/gtest.h>

#include <random>

#include "analysis/planar_slew.hpp"
#include "dsdsa_error.hpp"
#include "dynamics/equations.hpp"

namespace {

using namespace dsdsa;
using analysis::PlanarSlew;

/// Both routes evaluate the same quadrature tables in double precision; they differ in
/// the order of operations only (AD of the Lagrangian vs. the closed form), so they
/// agree to round-off relative to the largest term (~1e-15 of ~1 kg m^2).
constexpr double kRoundOff = 1e-11;

struct Sample {
  model::State s;
  Eigen::Vector3d a;
};

Sample randomSample(const model::Spacecraft& sc, const PlanarSlew& ps, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  Sample x;
  x.s.theta = ps.slew_begin + ps.slew_duration * (0.5 + 0.45 * U(rng));
  x.s.q = Eigen::VectorXd::Zero(sc.dof());
  x.s.qd = Eigen::VectorXd::Zero(sc.dof());
  x.s.q[ps.pitch_index] = 0.5 * U(rng);
  x.s.q[ps.u_index] = 0.3 * ps.l * U(rng);
  x.s.qd[ps.pitch_index] = 0.5 * U(rng);
  x.s.qd[ps.u_index] = 5 * ps.l * U(rng);
  x.a = ps.alpha(x.s.theta);
  return x;
}

class AnalysisButeninPlanar : public ::testing::TestWithParam<int> {};

TEST_P(AnalysisButeninPlanar, MassMatrixAndForcesMatchGeneralEquations) {
  const auto p = analysis::chapter5Case(GetParam());
  const model::Spacecraft sc(analysis::planarSlewDescription(p));
  const PlanarSlew ps(sc);
  std::mt19937 rng(GetParam());
  for (int k = 0; k < 5; ++k) {
    const Sample x = randomSample(sc, ps, rng);
    const dynamics::Equations eq = dynamics::equationsOfMotion(sc, x.s);
    const Eigen::Vector2d q(x.s.q[ps.pitch_index], x.s.q[ps.u_index]);
    const Eigen::Vector2d qd(x.s.qd[ps.pitch_index], x.s.qd[ps.u_index]);
    const Eigen::Matrix2d M = ps.massMatrix(x.a[0], q[1]);
    const int i[2] = {ps.pitch_index, ps.u_index};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) EXPECT_NEAR(M(r, c), eq.M(i[r], i[c]), kRoundOff) << r << c;
    // Planar motion does not couple to yaw and roll (thesis eqs. 5.2, 5.3).
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) EXPECT_NEAR(eq.M(r, i[c]), 0.0, kRoundOff);
    EXPECT_NEAR(eq.f[0], 0.0, kRoundOff);
    EXPECT_NEAR(eq.f[1], 0.0, kRoundOff);
    // f = -E(q, q', q'' = 0).
    const Eigen::Vector2d E = ps.residual(x.a, q, qd, Eigen::Vector2d::Zero());
    EXPECT_NEAR(-E[0], eq.f[ps.pitch_index], kRoundOff);
    EXPECT_NEAR(-E[1], eq.f[ps.u_index], kRoundOff);
  }
}

INSTANTIATE_TEST_SUITE_P(Chapter5, AnalysisButeninPlanar, ::testing::Range(1, 9));

TEST(AnalysisButeninPlanarIntegrals, ModalIntegralsOfTheFirstCantileverMode) {
  const model::Spacecraft sc(analysis::planarSlewDescription(analysis::chapter5Case(1)));
  const PlanarSlew ps(sc);
  // docs/model.md section 2: int phi_1 = 0.7830, int xi phi_1 = 0.5688 (4 digits quoted).
  EXPECT_NEAR(ps.a1, 0.7830, 5e-5);
  EXPECT_NEAR(ps.a2, 0.5688, 5e-5);
  EXPECT_NEAR(ps.a3, 1.0, 1e-10);
  EXPECT_NEAR(ps.c1, 0.5, 1e-12);
  EXPECT_NEAR(ps.c2, 1.0 / 3.0, 1e-12);
  // kappa = r_s^2 m1 (EI chosen from r_s): the clamped frequency is r_s.
  EXPECT_NEAR(ps.kappa / (ps.m1 * ps.a3), 60.0 * 60.0, 1e-8 * 3600);
}

TEST(AnalysisButeninPlanarParameters, RoundTripThroughTheDescription) {
  for (int k = 1; k <= 8; ++k) {
    const auto p = analysis::chapter5Case(k);
    const model::Spacecraft sc(analysis::planarSlewDescription(p));
    const auto q =
        analysis::planarSlewParameters(PlanarSlew(sc), analysis::planarSlewInitialState(sc, p));
    EXPECT_NEAR(q.eps_m, p.eps_m, 1e-15);
    EXPECT_NEAR(q.eps_l, p.eps_l, 1e-15);
    EXPECT_NEAR((q.J_ratio - p.J_ratio).norm(), 0.0, 1e-15);
    EXPECT_NEAR(q.r_s, p.r_s, 1e-9 * p.r_s);  // through the quadrature's int phi''^2
    EXPECT_NEAR(q.dalpha_rad, p.dalpha_rad, 1e-15);
    EXPECT_NEAR(q.dtheta_rad, p.dtheta_rad, 1e-14);
    EXPECT_NEAR(q.alpha0_rad, p.alpha0_rad, 1e-15);
    EXPECT_NEAR(q.psi0_rad, p.psi0_rad, 1e-15);
    EXPECT_NEAR(q.u0, p.u0, 1e-15);
  }
}

}  // namespace
