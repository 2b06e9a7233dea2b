// Post-slew pitch equilibrium of a Chapter 5 case (issue 5): the equilibrium of the frozen
// description against the static solution of the full equations of motion.
#include <gtest/gtest.h>

#include <string>

#include "analysis/equilibria.hpp"
#include "analysis/equivalent_potential.hpp"
#include "analysis/linearize.hpp"
#include "dynamics/system_properties.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using testing::kDeg;

// docs/model.md section 5, Ch. 5: (J01, J02, J03)/(m0 L^2) = 0.1, 0.5, 0.6 with m0 = 1 kg, L = 1 m;
// beam of eps_l L = 3 m hinged at (L, 0, 0), along x0, eps_m = 0.02, slew about z0 by 30 deg
// over 10 deg of true anomaly, r_s = 60, one in-plane mode (or rigid).
model::SpacecraftDescription chapter5(bool flexible) {
  model::SpacecraftDescription d;
  d.body.mass_kg = 1;
  d.body.J_body_kgm2 = {0.1, 0.5, 0.6};
  d.orbit.period_s = 5400;
  model::Appendage b;
  b.name = "beam";
  b.mass_kg = 0.02;
  b.length_m = 3;
  b.hinge_body_m = {1, 0, 0};
  // z_i along x0, y_i along z0 (the slew axis), so x_i = y0: in-plane deflection.
  b.nominal_orientation =
      testing::frameFromAxes(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  const double Omega = 2 * M_PI / d.orbit.period_s, k1 = 1.87510407;
  b.ei_x_nm2 = b.ei_y_nm2 = 60.0 * 60.0 * Omega * Omega * b.mass_kg * 27.0 / std::pow(k1, 4);
  b.modes_x = flexible ? 1 : 0;
  b.length = model::Profile::constant(3);
  b.slew[1].mode = model::AxisMode::Prescribed;
  b.slew[1].profile = model::Profile::sinusoidal(0, 30 * kDeg, 0, d.orbit.period_s * 10.0 / 360.0);
  d.appendages.push_back(b);
  return d;
}

/// Newton on f(q, q' = 0, theta) = 0 of the full (unfrozen) equations, Jacobian -K by
/// central differences (analysis::linearize): the static solution, a second route.
Eigen::VectorXd staticSolution(const model::Spacecraft& sc, double theta) {
  model::State s;
  s.theta = theta;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  for (int it = 0; it < 30; ++it) {
    const Eigen::VectorXd f = dynamics::equationsOfMotion(sc, s).f;
    const analysis::Linearization lin = analysis::linearize(sc, s, 1e-6);
    s.q += lin.K.fullPivLu().solve(f);  // f(q + dq) ~ f - K dq = 0
  }
  return s.q;
}

void checkCase(bool flexible) {
  const model::SpacecraftDescription d = chapter5(flexible);
  const model::Spacecraft full(d);
  const double t_after = d.orbit.period_s / 4, theta_after = M_PI / 2;  // circular: theta = n t
  const model::SpacecraftDescription frozen = analysis::frozenDescription(d, t_after);
  const std::optional<analysis::Equilibrium> e =
      analysis::refineEquilibrium(frozen, Eigen::VectorXd::Zero(full.dof()));
  ASSERT_TRUE(e.has_value());
  ASSERT_TRUE(e->chart.isIdentity(0.0));  // regular: reported in the plain chart
  const Eigen::VectorXd qs = staticSolution(full, theta_after);
  SCOPED_TRACE(std::string(flexible ? "flexible" : "rigid") + ": pitch " +
               std::to_string(e->q[2] / kDeg) + " deg (static " + std::to_string(qs[2] / kDeg) +
               ")" + (flexible ? ", u " + std::to_string(e->q[3]) + " m" : ""));
  // Planar: yaw and roll stay zero; the slewed beam tilts the principal axes in pitch.
  EXPECT_LT(std::abs(e->q[0]) + std::abs(e->q[1]), 1e-10);
  EXPECT_GT(std::abs(e->q[2]), 1 * kDeg);
  // Both routes converge to round-off (Newton on an O(1) kg m^2 problem).
  EXPECT_LT((e->q - qs).cwiseAbs().maxCoeff(), 1e-9);
  // The accelerations of the full equations vanish there after the slew.
  model::State s;
  s.theta = theta_after;
  s.q = e->q;
  s.qd = Eigen::VectorXd::Zero(full.dof());
  EXPECT_LT(dynamics::accelerations(full, s).cwiseAbs().maxCoeff(), 1e-9);
  // Physical check: the system's inertia product J_XY about the orbital axes vanishes.
  const Eigen::Matrix3d A = dynamics::orbitalToBody(full, e->q);
  const Eigen::Matrix3d Jo = A.transpose() * dynamics::systemInertia_body(full, s) * A;
  EXPECT_LT(std::abs(Jo(0, 1)), 1e-12 * Jo.trace());
  // A pitch minimum: stable by K.
  EXPECT_EQ(e->stability.k_verdict, analysis::KVerdict::Definite);
}

TEST(AnalysisChapter5, PostSlewPitchEquilibriumRigid) { checkCase(false); }
TEST(AnalysisChapter5, PostSlewPitchEquilibriumOneInPlaneMode) { checkCase(true); }

}  // namespace
}  // namespace dsdsa
