// A hinge spring moves the relative equilibrium of a free slew (docs/model.md section 4,
// joint flexibility) and enters the linearization: the equilibrium angle against the
// closed-form balance of the gravity-gradient and spring torques, and the spring and damper
// in K and G.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/equilibria.hpp"
#include "analysis/linearize.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using testing::kDeg;

// A rigid beam (12 kg, 10 m: I = m L^2 / 3 = 400 kg m^2 about its hinge) hinged at the
// centre of a hub of 1e8 kg and ~1e9 kg m^2 (so the system's centre of mass is near the hinge
// and the hub stays aligned with the orbital frame), free to slew in the orbit plane about
// y_i = z0 from the local vertical z_i = x0, with a spring of rest angle 40 deg.
constexpr double kInertia = 400.0, kSpring = 1e-3, kRest = 40 * kDeg, kHubMass = 1e8;

model::SpacecraftDescription beamOnSpringInOrbit(double k, double c, bool huge_hub = true) {
  model::SpacecraftDescription d =
      huge_hub ? testing::rigidBody(1.0e9, 3.0e9, 3.9e9) : testing::rigidBody(500, 600, 700);
  if (huge_hub) d.body.mass_kg = kHubMass;
  model::Appendage a;
  a.name = "beam";
  a.mass_kg = 12.0;
  a.length_m = 10.0;
  a.nominal_orientation =
      testing::frameFromAxes(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  a.length = model::Profile::constant(10.0);
  a.slew[1].mode = model::AxisMode::Free;
  a.slew[1].stiffness_nm_per_rad = k;
  a.slew[1].damping_nms_per_rad = c;
  a.slew[1].rest_rad = kRest;
  d.appendages.push_back(a);
  return d;
}

TEST(AnalysisHinge, SpringMovesTheEquilibriumToTheTorqueBalance) {
  // In the orbital frame a rod at angle alpha from the local vertical has the equivalent
  // potential (3/2) n^2 I sin^2 alpha (gravity gradient less the orbital rotation's kinetic
  // energy); with the spring, V_e' = 0 is
  //   (3/2) n^2 I sin(2 alpha) = k (rest - alpha),
  // solved here by Newton's method: alpha ~ 15.8 deg, between the vertical and the rest angle.
  const model::SpacecraftDescription d = beamOnSpringInOrbit(kSpring, 0.0);
  const model::Spacecraft sc(d);
  const double n = sc.meanMotion();
  // The rod's inertia about the system's centre of mass, m L/2 / (M + m) from the hinge.
  const double inertia = kInertia - std::pow(12.0 * 5.0, 2) / (kHubMass + 12.0);
  const double g = 1.5 * n * n * inertia;
  double alpha = 0.3;
  for (int it = 0; it < 50; ++it)
    alpha -= (g * std::sin(2 * alpha) - kSpring * (kRest - alpha)) /
             (2 * g * std::cos(2 * alpha) + kSpring);
  ASSERT_GT(alpha, 5 * kDeg);
  ASSERT_LT(alpha, 35 * kDeg);

  const int ia = sc.layout().appendages[0].slew_index[1];
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(sc.dof());
  q0[ia] = 0.2;
  const std::optional<analysis::Equilibrium> eq = analysis::refineEquilibrium(d, q0);
  ASSERT_TRUE(eq.has_value());
  // The hub's recoil (pitch ~ k (rest - alpha) / (3 n^2 (J2 - J1)) ~ 5e-8 rad) is what the
  // closed form leaves out.
  EXPECT_NEAR(eq->q[ia], alpha, 1e-7)
      << "equilibrium " << eq->q[ia] / kDeg << " deg, closed form " << alpha / kDeg << " deg";
  EXPECT_LT(std::abs(eq->q[2]), 1e-7);  // pitch
  EXPECT_GT(std::abs(eq->q[2]), 1e-9);  // ... not zero: the spring's torque turns the hub
  // A minimum of V_e along the slew: K_aa = (3 n^2 I cos(2 alpha) + k) / n^2 > 0.
  const double K_aa = eq->stability.lin.K(ia, ia);
  EXPECT_NEAR(K_aa, (2 * g * std::cos(2 * alpha) + kSpring) / (n * n), 1e-6 * K_aa);
  // Without the spring the vertical is the equilibrium from the same start.
  const std::optional<analysis::Equilibrium> rigid =
      analysis::refineEquilibrium(beamOnSpringInOrbit(0.0, 0.0), q0);
  ASSERT_TRUE(rigid.has_value());
  EXPECT_LT(std::abs(std::remainder(rigid->q[ia], M_PI)), 1e-7);
}

TEST(AnalysisHinge, LinearizationHasTheSpringInKAndTheDamperInG) {
  // In normalised units (docs/model.md section 6.2): K gains k / n^2 and G gains c / n on the
  // slew's diagonal; nothing else changes. A hub of ordinary size: the central differences'
  // round-off scales with f.
  const double c = 0.02;
  const model::Spacecraft with(beamOnSpringInOrbit(kSpring, c, false)),
      without(beamOnSpringInOrbit(0, 0, false));
  model::State s;
  s.q = Eigen::VectorXd::Zero(with.dof());
  s.qd = Eigen::VectorXd::Zero(with.dof());
  const int ia = with.layout().appendages[0].slew_index[1];
  s.q[ia] = 0.3;
  const analysis::Linearization a = analysis::linearize(with, s),
                                b = analysis::linearize(without, s);
  const double n = with.meanMotion();
  Eigen::MatrixXd dK = Eigen::MatrixXd::Zero(with.dof(), with.dof()), dG = dK;
  dK(ia, ia) = kSpring / (n * n);
  dG(ia, ia) = c / n;
  EXPECT_LE((a.K - b.K - dK).cwiseAbs().maxCoeff(), 1e-5 * dK(ia, ia));
  EXPECT_LE((a.G - b.G - dG).cwiseAbs().maxCoeff(), 1e-5 * dG(ia, ia));
  EXPECT_LE((a.M - b.M).cwiseAbs().maxCoeff(), 1e-12 * a.M.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace dsdsa
