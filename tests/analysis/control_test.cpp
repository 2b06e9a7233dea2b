// Attitude control of the central body (docs/model.md section 3.7): the designed closed-loop
// frequency and damping of PD on a rigid body, the torque's generalized force against its
// power, computed-torque holding the SFU through Figure 6-21(a)'s maneuver, the torque's work
// against the Jacobi integral and its impulse against the angular momentum, saturation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/control_law.hpp"
#include "dynamics/equations.hpp"
#include "dynamics/integrate.hpp"
#include "dynamics/orbit_time.hpp"
#include "dynamics/system_properties.hpp"
#include "io/spacecraft_file.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

model::ControlSpec law(model::ControlLaw l, double cycles, double zeta) {
  model::ControlSpec c;
  c.law = l;
  c.natural_frequency_cycles_per_orbit = cycles;
  c.damping_ratio = zeta;
  return c;
}

dynamics::IntegrationResult run(const model::Spacecraft& sc, const model::State& s0,
                                const std::vector<double>& thetas, double rtol = 1e-11) {
  dynamics::IntegratorOptions opt;
  opt.method = dynamics::Method::Dopri5;
  opt.rtol = rtol;
  opt.atol = 1e-13;
  dynamics::IntegrationResult r = dynamics::integrate(sc, s0, thetas, opt);
  EXPECT_FALSE(r.stopped) << r.stop_reason;
  return r;
}

std::vector<double> grid(double end, int count) {
  std::vector<double> t;
  for (int k = 0; k <= count; ++k) t.push_back(end * k / count);
  return t;
}

/// A pitch offset of a rigid body about the orbit normal (a principal axis, so the motion
/// stays planar) with the gravity gradient off: J3 e_tt = -J3 (w^2 e + 2 zeta w e_t)
/// exactly; the measured damped frequency and decay are the designed ones.
TEST(Control, PdOnARigidBodyGivesTheDesignedFrequencyAndDamping) {
  model::SpacecraftDescription d = testing::rigidBody(800, 900, 1000);
  d.gravity_gradient = false;
  const double cycles = 5.0, zeta = 0.1;
  d.control = law(model::ControlLaw::Pd, cycles, zeta);
  const model::Spacecraft sc(d);
  model::State s0;
  s0.q = Eigen::Vector3d(0, 0, 10 * testing::kDeg);
  s0.qd = Eigen::Vector3d::Zero();
  const int per_orbit = 4000;
  const dynamics::IntegrationResult r = run(sc, s0, grid(2 * M_PI, per_orbit));
  // Zero crossings (linear interpolation) give the damped period, peaks of |e| the decay.
  std::vector<double> crossings;
  std::vector<std::pair<double, double>> peaks;
  for (size_t k = 1; k + 1 < r.samples.size(); ++k) {
    const double a0 = r.samples[k - 1].q[2], a1 = r.samples[k].q[2], a2 = r.samples[k + 1].q[2];
    if (a0 * a1 < 0)
      crossings.push_back(r.samples[k - 1].theta +
                          (r.samples[k].theta - r.samples[k - 1].theta) * a0 / (a0 - a1));
    if (std::abs(a1) > std::abs(a0) && std::abs(a1) >= std::abs(a2)) {
      const double x = 0.5 * (a0 - a2) / (a0 - 2 * a1 + a2);
      peaks.push_back(
          {r.samples[k].theta + x * 2 * M_PI / per_orbit, std::abs(a1 - 0.25 * (a0 - a2) * x)});
    }
  }
  ASSERT_GE(crossings.size(), 8u);
  const double half_period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double wd_cycles = 1.0 / (2 * half_period / (2 * M_PI));  // cycles per orbit
  EXPECT_NEAR(wd_cycles, cycles * std::sqrt(1 - zeta * zeta), 1e-4 * cycles);
  ASSERT_GE(peaks.size(), 6u);
  const double decay = std::log(peaks[1].second / peaks[5].second) /
                       (peaks[5].first - peaks[1].first);  // per rad of true anomaly
  EXPECT_NEAR(decay, zeta * cycles, 1e-3 * zeta * cycles);
  // The torque is -J3 (w^2 e + 2 zeta w e_t) about z0, nothing about x0, y0.
  const double n = sc.meanMotion(), w = cycles * n;
  const model::State& s = r.samples[333];
  const Eigen::Vector3d tau = dynamics::equationsOfMotion(sc, s).control_torque_nm;
  EXPECT_NEAR(tau.z(), -1000 * (w * w * s.q[2] + 2 * zeta * w * n * s.qd[2]), 1e-12 * 1000 * w * w);
  EXPECT_NEAR(tau.head<2>().norm(), 0.0, 1e-15);
}

/// The generalized force of the torque against its power: Q . q' = tau . omega_rel, with
/// omega_rel from the derivative of the attitude matrix (A_dot = -[omega_rel x] A).
TEST(Control, TorqueGeneralizedForceHasTheTorquesPower) {
  model::SpacecraftDescription d = testing::shuttle(0.4, 0.1);
  d.control = law(model::ControlLaw::Pd, 3.0, 0.5);
  d.control->reference_rad = {0.1, -0.2, 0.3};
  const model::Spacecraft sc(d);
  model::SpacecraftDescription free_d = d;
  free_d.control.reset();
  const model::Spacecraft free(free_d);
  model::State s;
  s.theta = 0.7;
  s.q = Eigen::VectorXd::LinSpaced(7, -0.4, 0.5);
  s.qd = Eigen::VectorXd::LinSpaced(7, 0.3, -0.2);
  const dynamics::Equations with = dynamics::equationsOfMotion(sc, s);
  const dynamics::Equations without = dynamics::equationsOfMotion(free, s);
  const double n = sc.meanMotion(), nu = dynamics::orbitalRateRatio(0.1, s.theta);
  const Eigen::VectorXd Q = (with.f - without.f) * n * n * nu;
  EXPECT_EQ(Q.tail(4).norm(), 0.0);
  const double h = 1e-6;
  const Eigen::Matrix3d A = dynamics::orbitalToBody(sc, s.q);
  const Eigen::Matrix3d dA =
      (dynamics::orbitalToBody(sc, s.q + h * s.qd) - dynamics::orbitalToBody(sc, s.q - h * s.qd)) /
      (2 * h);
  const Eigen::Matrix3d wx = -dA * A.transpose();
  const Eigen::Vector3d omega_rel(wx(2, 1), wx(0, 2), wx(1, 0));  // per rad of true anomaly
  const Eigen::Vector3d& tau = with.control_torque_nm;
  ASSERT_GT(tau.norm(), 0.0);
  EXPECT_NEAR(Q.dot(s.qd), tau.dot(omega_rel), 1e-8 * tau.norm() * omega_rel.norm());
}

/// The SFU through Figure 6-21(a)'s deployment (1 -> 10 m) and -30 -> +30 deg slew: 12.8 deg
/// of libration uncontrolled; computed-torque holds it within 0.01 deg. At Chapter 6's
/// tolerances with the method auto (the short paddles are stiff), as scripts/reproduce.py runs it.
TEST(Control, ComputedTorqueHoldsTheSfuThroughFigure621a) {
  const std::string path = std::string(DSDSA_SOURCE_DIR) + "/data/ch6/sfu/fig6-21a.toml";
  const io::SpacecraftFile f = io::loadSpacecraftFile(path);
  const model::Spacecraft open(f.description);
  model::SpacecraftDescription d = f.description;
  d.control = law(model::ControlLaw::ComputedTorque, 20.0, 0.7);
  const model::Spacecraft sc(d);
  const model::State s0 = io::initialState(sc, f);
  const std::vector<double> thetas = grid(2 * M_PI, 360);
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-7;
  opt.atol = 1e-10;
  auto largest = [&](const model::Spacecraft& s) {
    const dynamics::IntegrationResult r = dynamics::integrate(s, s0, thetas, opt);
    EXPECT_EQ(r.samples.size(), thetas.size()) << r.stop_reason;
    double m = 0;
    for (const model::State& x : r.samples) m = std::max(m, x.q.head<3>().cwiseAbs().maxCoeff());
    return m / testing::kDeg;
  };
  EXPECT_NEAR(largest(open), 12.8, 0.3);
  EXPECT_LT(largest(sc), 0.01);
}

/// The torque is what the appendages' motion demands: with the gravity gradient off, the
/// inertial angular momentum changes by the torque's impulse alone. Figure 6-21(a)'s
/// deployment and slew with rigid paddles (smooth torque), inside the maneuver.
TEST(Control, ComputedTorqueImpulseIsTheChangeOfAngularMomentum) {
  const std::string path = std::string(DSDSA_SOURCE_DIR) + "/data/ch6/sfu/fig6-21a.toml";
  const io::SpacecraftFile f = io::loadSpacecraftFile(path);
  model::SpacecraftDescription d = f.description;
  for (model::Appendage& a : d.appendages) a.plate_modes.clear();
  d.gravity_gradient = false;
  d.control = law(model::ControlLaw::ComputedTorque, 20.0, 0.7);
  const model::Spacecraft sc(d);
  model::State s0 = io::initialState(sc, f);
  s0.q[2] = 0.01;  // an error to correct, too
  const dynamics::IntegrationResult g = run(sc, s0, grid(56 * testing::kDeg, 224), 1e-11);
  ASSERT_EQ(g.samples.size(), 225u);
  // Inertial components of the torque, integrated in time by Simpson's rule.
  auto inertialTorque = [&](const model::State& s) {
    const Eigen::Matrix3d A = dynamics::orbitalToBody(sc, s.q);
    return Eigen::Vector3d(Eigen::AngleAxisd(s.theta, Eigen::Vector3d::UnitZ()) * A.transpose() *
                           dynamics::equationsOfMotion(sc, s).control_torque_nm);
  };
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  const double dt = 0.25 * testing::kDeg / sc.meanMotion();  // circular orbit
  for (size_t k = 0; k + 2 < g.samples.size(); k += 2)
    impulse += dt / 3 *
               (inertialTorque(g.samples[k]) + 4 * inertialTorque(g.samples[k + 1]) +
                inertialTorque(g.samples[k + 2]));
  const Eigen::Vector3d dh = dynamics::angularMomentum_inertial(sc, g.samples.back()) -
                             dynamics::angularMomentum_inertial(sc, g.samples.front());
  ASSERT_GT(impulse.norm(), 0.0);
  EXPECT_LT((dh - impulse).norm(), 1e-5 * impulse.norm())
      << dh.transpose() << " vs " << impulse.transpose();
}

/// Nothing prescribed, circular orbit: the Jacobi integral changes at the torque's power,
/// dH/dtheta = tau . omega_rel / n^2 (docs/model.md section 6.3): the work of the torque is the
/// change of the energy. Computed-torque on the vibrating Shuttle beam.
TEST(Control, WorkOfTheTorqueIsTheChangeOfTheJacobiIntegral) {
  model::SpacecraftDescription d = testing::shuttle(0.3, 0.0);
  d.control = law(model::ControlLaw::ComputedTorque, 4.0, 0.5);
  const model::Spacecraft sc(d);
  model::State s0;
  s0.q = Eigen::VectorXd::Zero(7);
  s0.qd = Eigen::VectorXd::Zero(7);
  s0.q << 0.05, -0.03, 0.08, 0.3, 0.0, -0.2, 0.0;
  const double h = 2e-4;  // five-point stencil, as in tests/dynamics/damping_test.cpp
  std::vector<double> thetas = {0.0};
  for (int k = 1; k <= 5; ++k)
    for (int o = -2; o <= 2; ++o) thetas.push_back(0.3 * k + o * h);
  const dynamics::IntegrationResult r = run(sc, s0, thetas, 1e-13);
  const double n = sc.meanMotion();
  for (size_t k = 1; k + 4 < r.samples.size(); k += 5) {
    auto H = [&](size_t i) { return dynamics::jacobiIntegral(sc, r.samples[k + i]); };
    const double dH = (8 * (H(3) - H(1)) - (H(4) - H(0))) / (12 * h);
    const model::State& mid = r.samples[k + 2];
    const Eigen::Vector3d tau = dynamics::equationsOfMotion(sc, mid).control_torque_nm;
    const Eigen::Vector3d omega_rel = analysis::bryantRateMatrix_body(sc, mid.q) * mid.qd.head<3>();
    const double power = tau.dot(omega_rel) / (n * n);
    EXPECT_NEAR(dH, power, 5e-5 * std::abs(power) + 1e-9) << "theta " << mid.theta;
  }
}

/// A saturated PD: the torque never exceeds max_torque_nm per axis, sits at the bound at the
/// start, and the attitude still comes back, more slowly.
TEST(Control, SaturationBoundsTheTorque) {
  model::SpacecraftDescription d = testing::rigidBody(800, 900, 1000);
  d.control = law(model::ControlLaw::Pd, 5.0, 0.7);
  const model::Spacecraft fast(d);
  d.control->max_torque_nm = 2e-3;
  const model::Spacecraft sc(d);
  model::State s0;
  s0.q = Eigen::Vector3d(5, -8, 20) * testing::kDeg;
  s0.qd = Eigen::Vector3d::Zero();
  const std::vector<double> thetas = grid(2 * M_PI, 720);
  const dynamics::IntegrationResult r = run(sc, s0, thetas, 1e-10);
  const dynamics::IntegrationResult u = run(fast, s0, thetas, 1e-10);
  double largest = 0;
  for (const model::State& s : r.samples)
    largest = std::max(largest,
                       dynamics::equationsOfMotion(sc, s).control_torque_nm.cwiseAbs().maxCoeff());
  EXPECT_LE(largest, 2e-3);
  EXPECT_EQ(dynamics::equationsOfMotion(sc, s0).control_torque_nm.cwiseAbs().maxCoeff(), 2e-3);
  EXPECT_GT(dynamics::equationsOfMotion(fast, s0).control_torque_nm.cwiseAbs().maxCoeff(), 2e-3);
  // Degrades gracefully: back within 1 deg by the end of the orbit, later than unsaturated.
  auto settle = [](const dynamics::IntegrationResult& res) {
    size_t last = 0;
    for (size_t k = 0; k < res.samples.size(); ++k)
      if (res.samples[k].q.head<3>().cwiseAbs().maxCoeff() > 1 * testing::kDeg) last = k;
    return last;
  };
  EXPECT_LT(settle(r), r.samples.size() - 1);
  EXPECT_GT(settle(r), settle(u));
}

}  // namespace
}  // namespace dsdsa
