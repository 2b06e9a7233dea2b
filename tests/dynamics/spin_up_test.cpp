// A prescribed spin-up (docs/model.md section 4, Kane, Ryan and Banerjee's profile) through the
// integrator: with gravity off the system's angular momentum about the orbit normal is
// conserved, so the hub turns back by I / (J + I) of the beam's prescribed angle, sample by
// sample through the ramp and after it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dynamics/integrate.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using model::State;

TEST(DynamicsSpinUp, HubRecoilConservesAngularMomentum) {
  // A rigid beam (12 kg, 10 m: I = 400 kg m^2 about its hinge at the hub's centre) spun up
  // about z0 to 6 rad/s in 15 s from t = 3 s; hub of 1e9 kg, J3 = 1e12 kg m^2 (its centre of
  // mass the hinge to 1e-8 of I).
  model::SpacecraftDescription d = testing::rigidBody(1e12, 1e12, 1e12);
  d.body.mass_kg = 1e9;
  d.gravity_gradient = false;
  model::Appendage a;
  a.name = "beam";
  a.mass_kg = 12.0;
  a.length_m = 10.0;
  a.nominal_orientation =
      testing::frameFromAxes(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  a.length = model::Profile::constant(10.0);
  a.slew[1].mode = model::AxisMode::Prescribed;
  a.slew[1].profile = model::Profile::spinUp(0.0, 6.0, 3.0, 15.0);
  d.appendages.push_back(a);
  const model::Spacecraft sc(d);
  State s0;
  s0.q = Eigen::VectorXd::Zero(sc.dof());
  s0.qd = Eigen::VectorXd::Zero(sc.dof());
  const double n = sc.meanMotion();
  std::vector<double> thetas;
  for (int k = 0; k <= 60; ++k) thetas.push_back(n * 0.5 * k);  // every 0.5 s for 30 s
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-16;
  opt.atol_angle_rad = 1e-16;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, thetas, opt);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  ASSERT_EQ(r.samples.size(), thetas.size());
  const double I = 400.0, J = 1e12;
  for (const State& s : r.samples) {
    const double t = s.theta / n;
    const double alpha = a.slew[1].profile.value(t);
    const double expected = -I * alpha / (J + I);  // (J + I) pitch' + I alpha' = 0
    EXPECT_NEAR(s.q[2], expected, 1e-6 * std::abs(-I * 90.0 / J)) << "t = " << t << " s";
  }
  // After the ramp the beam turns at 6 rad/s: 45 rad at 18 s, and the hub recoils by 1.8e-8.
  EXPECT_NEAR(a.slew[1].profile.value(18.0), 45.0, 1e-12);
}

}  // namespace
}  // namespace dsdsa
