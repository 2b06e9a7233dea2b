// Joint flexibility (docs/model.md section 4): a torsional spring k/2 (alpha - rest)^2 in the
// Lagrangian and a damper -c d alpha/dt as a generalized force at the hinge of a free slew.
// Physical checks: the period of a rigid beam on its spring, the Jacobi integral conserved
// with springs, and with dampers decreasing at the rate they dissipate; both routes to the
// equations agree with springs and dampers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "dynamics/equations.hpp"
#include "dynamics/hinge_forces.hpp"
#include "dynamics/integrate.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using model::State;
using testing::kDeg;

// A rigid beam (no modes) of 12 kg and 10 m hinged at the centre of a hub of 1e9 kg and
// 1e12 kg m^2, free to slew about y_i = z0 (in the orbit plane), gravity off: the hub turns
// uniformly at the orbital rate, and the beam, pivoted on the hub's axis, feels no
// centrifugal torque about its hinge. I_hinge = m L^2 / 3 = 400 kg m^2.
constexpr double kBeamMass = 12.0, kBeamLength = 10.0;
constexpr double kHingeInertia = kBeamMass * kBeamLength * kBeamLength / 3.0;

model::SpacecraftDescription beamOnSpring(double k, double c, double rest_rad) {
  model::SpacecraftDescription d = testing::rigidBody(1e12, 1e12, 1e12);
  d.body.mass_kg = 1e9;
  d.gravity_gradient = false;
  model::Appendage a;
  a.name = "beam";
  a.mass_kg = kBeamMass;
  a.length_m = kBeamLength;
  a.nominal_orientation =
      testing::frameFromAxes(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  a.length = model::Profile::constant(kBeamLength);
  a.slew[1].mode = model::AxisMode::Free;
  a.slew[1].stiffness_nm_per_rad = k;
  a.slew[1].damping_nms_per_rad = c;
  a.slew[1].rest_rad = rest_rad;
  d.appendages.push_back(a);
  return d;
}

int slewIndex(const model::Spacecraft& sc, size_t appendage, size_t axis) {
  return sc.layout().appendages[appendage].slew_index[axis];
}

std::vector<double> samples(double theta_end, int count) {
  std::vector<double> t;
  for (int k = 0; k <= count; ++k) t.push_back(theta_end * k / count);
  return t;
}

dynamics::IntegratorOptions tightOptions() {
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-14;
  opt.atol_angle_rad = 1e-14;
  return opt;
}

/// The times [s] at which x(t) crosses zero downwards (linear interpolation between samples:
/// at a zero of a sinusoid the curvature vanishes, so the error is third order in the step).
std::vector<double> downCrossings(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> out;
  for (size_t k = 1; k < x.size(); ++k)
    if (x[k - 1] > 0 && x[k] <= 0)
      out.push_back(t[k - 1] + (t[k] - t[k - 1]) * x[k - 1] / (x[k - 1] - x[k]));
  return out;
}

TEST(DynamicsHinge, RigidBeamOnItsSpringHasThePeriodOfAPendulum) {
  // k for a 10 s period: 2 pi sqrt(I / k). Released at rest 0.1 rad from a rest angle of
  // 0.2 rad; the period measured over five periods of the simulation.
  const double expected_s = 10.0;
  const double k = kHingeInertia * std::pow(2 * M_PI / expected_s, 2);
  const double rest = 0.2;
  const model::Spacecraft sc(beamOnSpring(k, 0.0, rest));
  const int ia = slewIndex(sc, 0, 1);
  ASSERT_GE(ia, 0);
  State s0;
  s0.q = Eigen::VectorXd::Zero(sc.dof());
  s0.qd = Eigen::VectorXd::Zero(sc.dof());
  s0.q[ia] = rest + 0.1;
  const double n = sc.meanMotion();
  const double span_s = 5.2 * expected_s;
  const dynamics::IntegrationResult r =
      dynamics::integrate(sc, s0, samples(n * span_s, 4000), tightOptions());
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  std::vector<double> t, x;
  for (const State& s : r.samples) {
    t.push_back(s.theta / n);  // circular orbit: t = theta / n
    x.push_back(s.q[ia] - rest);
  }
  const std::vector<double> down = downCrossings(t, x);
  ASSERT_EQ(down.size(), 5u);
  const double period = (down.back() - down.front()) / 4.0;
  // Neglected: the hub's recoil (I/J ~ 4e-10) and the centre-of-mass term (m/M ~ 1e-8).
  EXPECT_NEAR(period, expected_s, 1e-6 * expected_s) << "measured " << period << " s";
  // The oscillation is about the rest angle with the amplitude it started with.
  double lo = x[0], hi = x[0];
  for (double v : x) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_NEAR(hi, 0.1, 1e-7);
  EXPECT_NEAR(lo, -0.1, 1e-5);  // a sample within 0.01 s of the trough: 0.1 (1 - cos 0.006)
}

// Test Config 1 (two rigid plates free about their long axes, gravity gradient on, circular
// orbit) with springs at both hinges, rest angles +-10 deg: 1e-3 N m/rad on the plates'
// 1.67 kg m^2 about their long axes, about 20 times the orbital rate.
constexpr double kPlateSpring = 1e-3;
model::SpacecraftDescription platesOnSprings(double c) {
  model::SpacecraftDescription d = testing::testConfig1();
  for (size_t i = 0; i < d.appendages.size(); ++i) {
    model::SlewAxis& ax = d.appendages[i].slew[2];
    ax.stiffness_nm_per_rad = kPlateSpring;
    ax.damping_nms_per_rad = c;
    ax.rest_rad = (i == 0 ? 10.0 : -10.0) * kDeg;
  }
  return d;
}

State platesInitial(const model::Spacecraft& sc) {
  State s0;
  s0.q = Eigen::VectorXd::Zero(sc.dof());
  s0.qd = Eigen::VectorXd::Zero(sc.dof());
  s0.q[2] = 3 * kDeg;  // pitch
  s0.q[slewIndex(sc, 0, 2)] = 40 * kDeg;
  s0.q[slewIndex(sc, 1, 2)] = 5 * kDeg;
  s0.qd[slewIndex(sc, 1, 2)] = 2.0;
  return s0;
}

TEST(DynamicsHinge, JacobiIntegralIsConservedWithSprings) {
  const model::Spacecraft sc(platesOnSprings(0.0));
  ASSERT_TRUE(dynamics::hasHingeSprings(sc));
  ASSERT_FALSE(dynamics::hasHingeDampers(sc));
  const State s0 = platesInitial(sc);
  const dynamics::IntegrationResult r =
      dynamics::integrate(sc, s0, samples(M_PI, 60), tightOptions());
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  const double H0 = dynamics::jacobiIntegral(sc, s0);
  // The springs matter: the spring energy k/2 (40 - 10 deg)^2 / n^2 is part of H.
  const double n = sc.meanMotion();
  const double spring0 = 0.5 * kPlateSpring * std::pow(30 * kDeg, 2) / (n * n);
  EXPECT_GT(spring0, 0.05 * std::abs(H0));
  double drift = 0, slew_range = 0;
  for (const State& s : r.samples) {
    drift = std::max(drift, std::abs(dynamics::jacobiIntegral(sc, s) - H0) / std::abs(H0));
    slew_range = std::max(slew_range, std::abs(s.q[slewIndex(sc, 0, 2)] - 10 * kDeg));
  }
  EXPECT_LT(drift, 1e-9);
  // ... and they swing the plates through their rest angles.
  EXPECT_GT(slew_range, 20 * kDeg);
}

TEST(DynamicsHinge, DampersDissipateTheJacobiIntegralAtTheirRate) {
  // dH/dtheta = q' . Q_normalised = -sum (c / n) alpha'^2 (normalised units, [kg m^2] per rad
  // of true anomaly): H(theta) - H0 against the Simpson integral of the dissipation.
  const double c = 1.6e-2;  // a damping ratio c / (2 sqrt(k I)) of ~0.2
  const model::Spacecraft sc(platesOnSprings(c));
  ASSERT_TRUE(dynamics::hasHingeDampers(sc));
  const State s0 = platesInitial(sc);
  // Simpson's error h^4/180 |f''''| with the dissipation oscillating at twice the plates'
  // ~21 per rad: ~1e-9 of the dissipated total at h = 2.6e-4 rad (1e-5 at ten times that).
  const int count = 6000;  // even, for Simpson
  const double span = 0.5 * M_PI;
  const dynamics::IntegrationResult r =
      dynamics::integrate(sc, s0, samples(span, count), tightOptions());
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  ASSERT_EQ(r.samples.size(), static_cast<size_t>(count + 1));
  const double n = sc.meanMotion();
  std::vector<double> rate;
  for (const State& s : r.samples) {
    double p = 0;
    for (size_t i = 0; i < 2; ++i) p += (c / n) * std::pow(s.qd[slewIndex(sc, i, 2)], 2);
    rate.push_back(p);
  }
  const double h = span / count;
  const double H0 = dynamics::jacobiIntegral(sc, s0);
  double dissipated = 0;
  for (int k = 0; k + 2 <= count; k += 2) {
    dissipated += h / 3 * (rate[k] + 4 * rate[k + 1] + rate[k + 2]);
    if ((k + 2) % 100 != 0) continue;
    const double dH = dynamics::jacobiIntegral(sc, r.samples[k + 2]) - H0;
    EXPECT_NEAR(dH, -dissipated, 1e-6 * std::abs(dissipated) + 1e-10 * std::abs(H0))
        << "theta = " << r.samples[k + 2].theta;
  }
  // A real decrease: a good part of the initial spring and slew energy is gone.
  EXPECT_GT(dissipated, 0.3 * 0.5 * kPlateSpring * std::pow(30 * kDeg, 2) / (n * n));
}

TEST(DynamicsHinge, BothRoutesAgreeWithSpringsAndDampers) {
  model::SpacecraftDescription d = testing::shuttle(30 * kDeg, 0.1);
  model::Appendage& a = d.appendages[0];
  a.hinge_body_m = {1.0, -2.0, 3.0};
  for (size_t k = 0; k < 3; ++k) {
    a.slew[k].mode = model::AxisMode::Free;
    a.slew[k].stiffness_nm_per_rad = 2.0 + static_cast<double>(k);
    a.slew[k].damping_nms_per_rad = 0.5 * static_cast<double>(k + 1);
    a.slew[k].rest_rad = (5.0 - 7.0 * static_cast<double>(k)) * kDeg;
  }
  const model::Spacecraft sc(d);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 4; ++trial) {
    State s;
    s.theta = 0.5 + u(rng);
    s.q.resize(sc.dof());
    s.qd.resize(sc.dof());
    for (int i = 0; i < sc.dof(); ++i) {
      const bool modal = sc.layout().names[i][0] == 'u';
      s.q[i] = (modal ? 0.05 : 0.5) * u(rng);
      s.qd[i] = (modal ? 2.0 : 0.5) * u(rng);
    }
    const dynamics::Equations e = dynamics::equationsOfMotion(sc, s);
    const dynamics::Equations p = dynamics::equationsOfMotionPointwise(sc, s);
    EXPECT_NEAR(e.lagrangian, p.lagrangian, 1e-12 * std::abs(p.lagrangian));
    EXPECT_NEAR(e.lagrangian, dynamics::lagrangianValue(sc, s), 1e-12 * std::abs(p.lagrangian));
    EXPECT_LE((e.f - p.f).cwiseAbs().maxCoeff(), 1e-11 * p.f.cwiseAbs().maxCoeff());
    EXPECT_LE((e.M - p.M).cwiseAbs().maxCoeff(), 1e-12 * p.M.cwiseAbs().maxCoeff());
  }
}

TEST(DynamicsHinge, SpringAndDamperEnterTheEquationsAsTheirTorques) {
  // The same state with and without the joint: f differs by the spring's and the damper's
  // torques in normalised units, -(k (alpha - rest) / (n^2 nu) + (c / n) alpha'), on the
  // slew's row only; M and the momenta do not change.
  const double k = 3.0, c = 0.7, rest = 0.1;
  const model::Spacecraft with(beamOnSpring(k, c, rest)), without(beamOnSpring(0, 0, 0));
  model::SpacecraftDescription eccentric = beamOnSpring(k, c, rest);
  State s;
  s.theta = 0.3;
  s.q = Eigen::VectorXd::Zero(with.dof());
  s.qd = Eigen::VectorXd::Zero(with.dof());
  const int ia = slewIndex(with, 0, 1);
  s.q[ia] = 0.45;
  s.qd[ia] = 1.7;
  s.q[2] = 0.01;
  s.qd[2] = 0.02;
  const double n = with.meanMotion();
  const dynamics::Equations a = dynamics::equationsOfMotion(with, s);
  const dynamics::Equations b = dynamics::equationsOfMotion(without, s);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(with.dof());
  expected[ia] = -(k * (0.45 - rest) / (n * n) + (c / n) * 1.7);
  EXPECT_LE((a.f - b.f - expected).cwiseAbs().maxCoeff(), 1e-9 * std::abs(expected[ia]));
  EXPECT_EQ(a.M, b.M);
  EXPECT_LE((a.momentum - b.momentum).cwiseAbs().maxCoeff(), 1e-12 * a.momentum.norm());
  // In an elliptic orbit the spring term scales with 1/nu, the damper's does not.
  eccentric.orbit.eccentricity = 0.2;
  model::SpacecraftDescription eccentric0 = beamOnSpring(0, 0, 0);
  eccentric0.orbit.eccentricity = 0.2;
  const model::Spacecraft ew(eccentric), ewo(eccentric0);
  const double nu = std::pow(1 + 0.2 * std::cos(0.3), 2) / std::pow(1 - 0.04, 1.5);
  expected[ia] = -(k * (0.45 - rest) / (n * n * nu) + (c / n) * 1.7);
  const Eigen::VectorXd df =
      dynamics::equationsOfMotion(ew, s).f - dynamics::equationsOfMotion(ewo, s).f;
  EXPECT_LE((df - expected).cwiseAbs().maxCoeff(), 1e-9 * std::abs(expected[ia]));
}

}  // namespace
}  // namespace dsdsa
