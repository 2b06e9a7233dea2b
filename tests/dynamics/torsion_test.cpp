// Torsion of beams (docs/model.md section 2.5): the clamped-free shaft frequencies, the
// assembled route against the point route with twist coordinates, conservation of the Jacobi
// integral, and the symmetry that keeps a planar motion from twisting the beam.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "dynamics/equations.hpp"
#include "dynamics/integrate.hpp"
#include "dynamics/system_properties.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using model::State;
using testing::kDeg;

/// A number in scientific notation, for RecordProperty (the measured errors in the XML).
std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

constexpr double kLength = 10.0, kGJ = 500.0, kIp = 0.05;  // m, N m^2, kg m

/// A beam with torsion only along the orbit normal z0 of a hub of huge inertia, gravity off.
model::SpacecraftDescription torsionShaft(int torsion_modes) {
  model::SpacecraftDescription d = testing::rigidBody(1e12, 1e12, 1.5e12);
  d.gravity_gradient = false;
  model::Appendage a;
  a.name = "shaft";
  a.mass_kg = 12;
  a.length_m = kLength;
  a.torsion_modes = torsion_modes;
  a.gj_nm2 = kGJ;
  a.polar_inertia_kgm = kIp;
  a.hinge_body_m = {0.5, 0, 0};
  a.nominal_orientation =
      testing::frameFromAxes(Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX());
  a.length = model::Profile::constant(kLength);
  d.appendages.push_back(a);
  return d;
}

State rest(const model::Spacecraft& sc) {
  State s;
  s.theta = 0.0;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  return s;
}

TEST(DynamicsTorsion, LayoutNamesTheTwistsAfterTheBendingModes) {
  model::SpacecraftDescription d = testing::shuttle();
  d.appendages[0].torsion_modes = 2;
  d.appendages[0].gj_nm2 = kGJ;
  d.appendages[0].polar_inertia_kgm = kIp;
  d.appendages.push_back(d.appendages[0]);
  const model::Spacecraft sc(d);
  const model::CoordinateLayout& L = sc.layout();
  ASSERT_EQ(sc.dof(), 3 + 2 * (4 + 2));
  EXPECT_EQ(L.columnName(7), "u1_t1_rad");
  EXPECT_EQ(L.columnName(8), "u1_t2_rad");
  EXPECT_EQ(L.columnName(9), "u2_x1_m");
  EXPECT_EQ(L.columnName(14), "u2_t2_rad");
  EXPECT_EQ(L.rateName(14), "u2_t2_rate_rad_per_rad");
  EXPECT_EQ(L.appendages[1].torsion_offset, 13);
  EXPECT_DOUBLE_EQ(L.toColumnUnit(7, 0.25), 0.25);  // radians at the I/O edge
}

/// The frequencies [rad/s] of the linearized twist motion about rest: the eigenvalues of
/// -d q''/d t over the twist block, times the orbital rate (circular orbit, nu = 1).
Eigen::VectorXd twistFrequencies(const model::Spacecraft& sc) {
  const model::AppendageCoordinates& c = sc.layout().appendages[0];
  const int n = c.torsion_count;
  Eigen::MatrixXd A(n, n);
  const double h = 1e-6;
  for (int k = 0; k < n; ++k) {
    State plus = rest(sc), minus = rest(sc);
    plus.q[c.torsion_offset + k] += h;
    minus.q[c.torsion_offset + k] -= h;
    const Eigen::VectorXd d =
        (dynamics::accelerations(sc, plus) - dynamics::accelerations(sc, minus)) / (2 * h);
    A.col(k) = -d.segment(c.torsion_offset, n);
  }
  Eigen::VectorXd w2 = A.eigenvalues().real();
  std::sort(w2.data(), w2.data() + n);
  return w2.cwiseSqrt() * sc.meanMotion();
}

TEST(DynamicsTorsion, ClampedFreeShaftFrequencies) {
  const model::Spacecraft sc(torsionShaft(3));
  const Eigen::VectorXd w = twistFrequencies(sc);
  const double w1 = M_PI / (2 * kLength) * std::sqrt(kGJ / kIp);
  for (int j = 0; j < 3; ++j) {
    SCOPED_TRACE("mode " + std::to_string(j + 1));
    EXPECT_NEAR(w[j] / ((2 * j + 1) * w1), 1.0, 1e-4) << "w = " << w[j] << " rad/s";
    RecordProperty("mode" + std::to_string(j + 1) + "_relative_error",
                   sci(w[j] / ((2 * j + 1) * w1) - 1.0));
  }
}

/// The period of the first mode from an integration: a small initial twist, the times of the
/// zero crossings of the tip twist.
TEST(DynamicsTorsion, ShaftPeriodFromIntegration) {
  const model::Spacecraft sc(torsionShaft(1));
  State s = rest(sc);
  const int t1 = sc.layout().appendages[0].torsion_offset;
  s.q[t1] = 1e-3;
  const double w1 = M_PI / (2 * kLength) * std::sqrt(kGJ / kIp);
  const double period_theta = 2 * M_PI / w1 * sc.meanMotion();  // per rad of true anomaly
  std::vector<double> thetas;
  const int per_period = 200, periods = 5;
  for (int k = 0; k <= per_period * periods; ++k) thetas.push_back(k * period_theta / per_period);
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-11;
  opt.atol = 1e-14;
  opt.method = dynamics::Method::Rkf78;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s, thetas, opt);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  // Upward zero crossings by linear interpolation between samples.
  std::vector<double> up;
  for (size_t k = 1; k < r.samples.size(); ++k) {
    const double a = r.samples[k - 1].q[t1], b = r.samples[k].q[t1];
    if (a < 0 && b >= 0) {
      // A Newton step from the sample after the crossing (200 samples a period: its error
      // is third order in the step, 1e-6 of a period).
      up.push_back(r.samples[k].theta - b / r.samples[k].qd[t1]);
    }
  }
  ASSERT_GE(up.size(), 4u);
  const double measured = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  EXPECT_NEAR(measured / period_theta, 1.0, 1e-4);
  RecordProperty("period_relative_error", sci(measured / period_theta - 1.0));
}

double maxAbs(const Eigen::MatrixXd& x) { return x.cwiseAbs().maxCoeff(); }

/// The assembled route against the point route at random states (assembled_test.cpp).
void expectSameEquations(const model::SpacecraftDescription& d, double u_scale) {
  const model::Spacecraft sc(d);
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 6; ++trial) {
    State s;
    s.theta = 0.1 + 0.4 * (u(rng) + 1.0);
    s.q.resize(sc.dof());
    s.qd.resize(sc.dof());
    for (int i = 0; i < sc.dof(); ++i) {
      const bool modal = sc.layout().names[i][0] == 'u';
      s.q[i] = (modal ? u_scale : 0.6) * u(rng);
      s.qd[i] = (modal ? 50 * u_scale : 0.6) * u(rng);
    }
    const dynamics::Equations a = dynamics::equationsOfMotion(sc, s);
    const dynamics::Equations p = dynamics::equationsOfMotionPointwise(sc, s);
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_NEAR(a.lagrangian, p.lagrangian, 1e-12 * std::abs(p.lagrangian));
    EXPECT_NEAR(a.lagrangian, dynamics::lagrangianValue(sc, s), 1e-12 * std::abs(p.lagrangian));
    EXPECT_LE(maxAbs(a.M - p.M), 1e-12 * maxAbs(p.M)) << "assembled\n"
                                                      << a.M << "\npointwise\n"
                                                      << p.M;
    EXPECT_LE(maxAbs(a.f - p.f), 1e-11 * maxAbs(p.f))
        << "assembled " << a.f.transpose() << "\npointwise " << p.f.transpose();
    EXPECT_LE(maxAbs(a.momentum - p.momentum), 1e-12 * maxAbs(p.momentum));
  }
}

/// The Shuttle's beam with two torsion modes, deploying, slewing about every axis, its
/// section inertia exaggerated so that its terms are not lost in the round-off of the rest.
model::SpacecraftDescription twistingShuttle(bool stiffening) {
  model::SpacecraftDescription d = testing::shuttle(30 * kDeg, 0.1);
  model::Appendage& a = d.appendages[0];
  a.torsion_modes = 2;
  a.gj_nm2 = 2000;
  a.polar_inertia_kgm = 3.0;
  a.geometric_stiffening = stiffening;
  a.hinge_body_m = {1.0, -2.0, 3.0};
  a.length = model::Profile::constantRate(3, 33, 0, 45 * 60);
  a.slew[0].mode = model::AxisMode::Prescribed;
  a.slew[0].profile = model::Profile::sinusoidal(0, 90 * kDeg, 60, 30 * 60);
  a.slew[1].mode = model::AxisMode::Free;
  a.slew[2].mode = model::AxisMode::Prescribed;
  a.slew[2].profile = model::Profile::sinusoidal(0, 40 * kDeg, 0, 20 * 60);
  return d;
}

TEST(DynamicsTorsion, AssembledEqualsPointwise) {
  expectSameEquations(twistingShuttle(false), 0.3);
  SCOPED_TRACE("geometric stiffening on");
  expectSameEquations(twistingShuttle(true), 0.3);
}

TEST(DynamicsTorsion, AssembledEqualsPointwiseTorsionOnlyAndSectionInertiaAlone) {
  model::SpacecraftDescription d = torsionShaft(3);
  d.body.J_body_kgm2 = {300, 400, 500};
  d.gravity_gradient = true;
  d.appendages[0].slew[0].mode = model::AxisMode::Free;
  expectSameEquations(d, 0.3);
  model::SpacecraftDescription rotary = testing::shuttle(20 * kDeg, 0.1);
  rotary.appendages[0].polar_inertia_kgm = 5.0;  // rotary inertia without torsion modes
  SCOPED_TRACE("section inertia, no torsion modes");
  expectSameEquations(rotary, 0.3);
}

/// The section inertia is in the system's inertia: I_p l about the beam axis, I_p l / 2 across
/// (the beam along x0 through the centre of mass of a body of the same mass distribution).
TEST(DynamicsTorsion, SectionInertiaInTheSystemInertia) {
  model::SpacecraftDescription d = torsionShaft(1);
  d.body.J_body_kgm2 = {300, 400, 500};  // a small hub: the difference below is not lost
  const model::Spacecraft with(d);
  d.appendages[0].polar_inertia_kgm = 0.0;
  d.appendages[0].torsion_modes = 0;
  const model::Spacecraft without(d);
  const Eigen::Matrix3d dJ = dynamics::systemInertia_body(with, rest(with)) -
                             dynamics::systemInertia_body(without, rest(without));
  const double ipl = kIp * kLength;
  EXPECT_NEAR(dJ(0, 0), ipl, 1e-9 * ipl);  // the beam lies along x0
  EXPECT_NEAR(dJ(1, 1), ipl / 2, 1e-9 * ipl);
  EXPECT_NEAR(dJ(2, 2), ipl / 2, 1e-9 * ipl);
  EXPECT_NEAR(dJ(0, 1), 0.0, 1e-9 * ipl);
}

/// A free slew (a hinge with a spring) and a tumbling hub, with bending and torsion modes,
/// gravity gradient on, circular orbit: the Jacobi integral is constant.
TEST(DynamicsTorsion, JacobiIntegralConserved) {
  model::SpacecraftDescription d = testing::shuttle(25 * kDeg, 0.0);
  d.body.J_body_kgm2 = {2000, 2600, 3000};
  model::Appendage& a = d.appendages[0];
  a.length_m = 10;
  a.mass_kg = 12;
  a.length = model::Profile::constant(10);
  a.ei_x_nm2 = a.ei_y_nm2 = 4000;
  a.torsion_modes = 2;
  a.gj_nm2 = 30;
  a.polar_inertia_kgm = 0.4;
  a.hinge_body_m = {0.5, 0.2, 0.1};
  a.slew[0].mode = model::AxisMode::Free;
  a.slew[0].stiffness_nm_per_rad = 20;
  const model::Spacecraft sc(d);
  State s = rest(sc);
  s.q[0] = 0.1;
  s.q[1] = -0.2;
  s.qd[0] = 3.0;
  s.qd[1] = -2.0;
  s.qd[2] = 4.0;
  s.q[3] = 0.05;
  const int t1 = sc.layout().appendages[0].torsion_offset;
  s.q[t1] = 0.02;
  s.qd[t1 + 1] = 5.0;
  std::vector<double> thetas;
  for (int k = 0; k <= 10; ++k) thetas.push_back(0.002 * k);  // 17 s: 200 twist periods
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-11;
  opt.atol = 1e-13;
  opt.method = dynamics::Method::Dopri5;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s, thetas, opt);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  const double H0 = dynamics::jacobiIntegral(sc, r.samples.front());
  double twist_max = 0.0;
  for (const State& x : r.samples) {
    EXPECT_NEAR(dynamics::jacobiIntegral(sc, x), H0, 1e-8 * std::abs(H0));
    twist_max = std::max(twist_max, std::abs(x.q[t1]));
  }
  EXPECT_GT(twist_max, 0.0);
}

/// A beam in the orbit plane (along x0) under a planar motion (pitch, about the orbit normal,
/// and bending in the orbit plane): the sections turn about an axis normal to the beam only, so
/// nothing drives the twist: it stays zero. A slew of the beam about its own axis drives it.
TEST(DynamicsTorsion, PlanarMotionDoesNotTwistASpinAboutTheAxisDoes) {
  model::SpacecraftDescription d = torsionShaft(2);
  d.body.J_body_kgm2 = {300, 400, 500};
  d.gravity_gradient = true;
  model::Appendage& a = d.appendages[0];
  a.ei_y_nm2 = 800;  // frameFromAxes(y0, x0): y_i = y0, in the orbit plane (x_i = -z0)
  a.modes_y = 2;
  {
    const model::Spacecraft sc(d);
    State s = rest(sc);
    s.q[2] = 0.2;  // pitch
    s.qd[2] = 0.5;
    s.q[sc.layout().appendages[0].modal_offset] = 0.05;  // in-plane bending
    std::vector<double> thetas = {0.0, 0.01, 0.02, 0.05};
    dynamics::IntegratorOptions opt;
    opt.method = dynamics::Method::Dopri5;
    const dynamics::IntegrationResult r = dynamics::integrate(sc, s, thetas, opt);
    ASSERT_FALSE(r.stopped) << r.stop_reason;
    const model::AppendageCoordinates& c = sc.layout().appendages[0];
    double pitch_excursion = 0.0;
    for (const State& x : r.samples) {
      pitch_excursion = std::max(pitch_excursion, std::abs(x.q[2] - 0.2));
      for (int k = 0; k < c.torsion_count; ++k) {
        EXPECT_NEAR(x.q[c.torsion_offset + k], 0.0, 1e-14);
        EXPECT_NEAR(x.qd[c.torsion_offset + k], 0.0, 1e-12);
      }
      EXPECT_NEAR(x.q[0], 0.0, 1e-14);  // yaw and roll stay zero too
      EXPECT_NEAR(x.q[1], 0.0, 1e-14);
    }
    EXPECT_GT(pitch_excursion, 0.02);  // the planar motion did happen
  }
  // The same beam slewed about its own axis z_i (a spin-up of the section about t): twists.
  a.slew[2].mode = model::AxisMode::Prescribed;
  a.slew[2].profile = model::Profile::sinusoidal(0, 30 * kDeg, 0, 10);
  const model::Spacecraft sc(d);
  const State s = rest(sc);
  std::vector<double> thetas;
  for (int k = 0; k <= 10; ++k) thetas.push_back(k * sc.meanMotion());  // 10 s
  dynamics::IntegratorOptions opt;
  opt.method = dynamics::Method::Dopri5;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s, thetas, opt);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  const int t1 = sc.layout().appendages[0].torsion_offset;
  double twist_max = 0.0;
  for (const State& x : r.samples) twist_max = std::max(twist_max, std::abs(x.q[t1]));
  EXPECT_GT(twist_max, 1e-5);
}

}  // namespace
}  // namespace dsdsa
