// A specified translation of an appendage's hinge along a body axis (docs/model.md section
// 1.9; issue 19): angular momentum conserved with gravity off through the rate jumps, the
// assembled route equal to the point route during the motion, and the closed-form spin change
// of a spinning spacecraft whose rigid appendage is carried outward (I0 w0 = I1 w1).
#include <gtest/gtest.h>

#include <algorithm>
#include <iomanip>
#include <random>
#include <sstream>

#include "analysis/equivalent_potential.hpp"
#include "analysis/planar_slew.hpp"
#include "dsdsa_error.hpp"
#include "dynamics/equations.hpp"
#include "dynamics/integrate.hpp"
#include "dynamics/system_properties.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using model::State;
using testing::kDeg;

int indexOf(const model::Spacecraft& sc, const std::string& name) {
  const int i = sc.layout().indexOf(name);
  EXPECT_GE(i, 0) << name;
  return i;
}

/// A measured number for the test report (--gtest_output=xml), 3 significant digits.
void record(const std::string& key, double value) {
  std::ostringstream os;
  os << std::setprecision(3) << value;
  ::testing::Test::RecordProperty(key, os.str());
}

State zeroState(const model::Spacecraft& sc) {
  State s;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  return s;
}

/// Samples over (0, theta_end], none on a break point (there the sampled state's rates are
/// those before the jump while a sample is evaluated on the profile's piece at its time).
std::vector<double> samples(double theta_end, int count) {
  std::vector<double> t{0.0};
  for (int k = 1; k <= count; ++k) t.push_back(theta_end * (k - 0.37) / count);
  return t;
}

dynamics::IntegratorOptions tightOptions() {
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-14;
  opt.method = dynamics::Method::Rkf78;
  return opt;
}

/// Largest deviation of the inertial angular momentum about the system centre of mass (each
/// component, relative to |h0|) over a run with gravity off.
double momentumDrift(model::SpacecraftDescription d, const State& s0, double theta_end) {
  d.gravity_gradient = false;
  const model::Spacecraft sc(d);
  const dynamics::IntegrationResult r =
      dynamics::integrate(sc, s0, samples(theta_end, 40), tightOptions());
  EXPECT_FALSE(r.stopped) << r.stop_reason;
  EXPECT_EQ(r.samples.size(), 41u);
  const Eigen::Vector3d h0 = dynamics::angularMomentum_inertial(sc, s0);
  double drift = 0;
  for (const State& s : r.samples)
    drift = std::max(
        drift, (dynamics::angularMomentum_inertial(sc, s) - h0).cwiseAbs().maxCoeff() / h0.norm());
  return drift;
}

constexpr double kMomentumTol = 1e-9;  // as tests/dynamics/conservation_test.cpp

/// The Shuttle's flexible beam (two modes each way), tilted, hinged off the body's centre and
/// carried along y0 on the line x0 = 3 m, z0 = 0.5 m, which passes through neither the body's
/// nor the system's centre of mass.
model::SpacecraftDescription carriedBeam(const model::Profile& offset) {
  model::SpacecraftDescription d = testing::shuttle(30 * kDeg, 0.1);
  model::Appendage& a = d.appendages[0];
  a.hinge_body_m = {3.0, 1.0, 0.5};
  a.translation = model::HingeTranslation{Eigen::Vector3d::UnitY(), offset};
  return d;
}

State tumblingVibratingState(const model::Spacecraft& sc) {
  State s = zeroState(sc);
  s.q[indexOf(sc, "pitch")] = 5 * kDeg;
  s.q[indexOf(sc, "u1_x1")] = 0.3;
  s.q[indexOf(sc, "u1_y1")] = -0.1;
  s.qd[indexOf(sc, "roll")] = 0.2;
  s.qd[indexOf(sc, "yaw")] = 0.1;
  return s;
}

// Constant rate: the hinge's rate jumps at the start and the end of the travel; the momenta are
// carried over at both break points, so the angular momentum is conserved through them.
TEST(DynamicsTranslation, MomentumConservedThroughConstantRateTravel) {
  model::SpacecraftDescription d = carriedBeam(model::Profile::constantRate(-2, 4, 120, 10 * 60));
  const model::Spacecraft sc(d);
  EXPECT_EQ(sc.breakPoints(), (std::vector<double>{120, 720}));
  EXPECT_TRUE(sc.hasPrescribedMotion());
  const double n = sc.meanMotion();
  const double drift = momentumDrift(d, tumblingVibratingState(sc), n * 15 * 60);
  record("momentum_drift_constant_rate", drift);
  EXPECT_LT(drift, kMomentumTol);
}

// Sinusoidal travel along -y0 while the beam deploys and slews: the translation with every other
// prescribed motion at once.
TEST(DynamicsTranslation, MomentumConservedWithDeploymentAndSlew) {
  model::SpacecraftDescription d = carriedBeam(model::Profile::sinusoidal(3, -5, 60, 12 * 60));
  model::Appendage& a = d.appendages[0];
  a.translation->axis_body = -Eigen::Vector3d::UnitY();
  a.length = model::Profile::constantRate(10, 33, 300, 10 * 60);
  a.slew[0].mode = model::AxisMode::Prescribed;
  a.slew[0].profile = model::Profile::sinusoidal(0, 40 * kDeg, 200, 8 * 60);
  const model::Spacecraft sc(d);
  const double n = sc.meanMotion();
  const double drift = momentumDrift(d, tumblingVibratingState(sc), n * 16 * 60);
  record("momentum_drift_with_deployment", drift);
  EXPECT_LT(drift, kMomentumTol);
}

// The equations from the appendage moments (the integrator's route) against the point-by-point
// sums, at random states during the travel (theta in [0.1, 0.9] rad: t in 86..773 s).
TEST(DynamicsTranslation, AssembledRouteEqualsPointRoute) {
  std::vector<model::SpacecraftDescription> cases;
  cases.push_back(carriedBeam(model::Profile::constantRate(-2, 4, 0, 15 * 60)));
  model::SpacecraftDescription slewing = carriedBeam(model::Profile::sinusoidal(1, -6, 0, 14 * 60));
  slewing.appendages[0].geometric_stiffening = true;
  slewing.appendages[0].slew[1].mode = model::AxisMode::Free;
  slewing.appendages[0].length = model::Profile::constantRate(5, 30, 0, 15 * 60);
  cases.push_back(slewing);
  // The SFU's flexible paddles: one carried across its width, one along its length (outward).
  model::SpacecraftDescription plates = testing::sfu('B', 10.0);
  plates.appendages[0].translation =
      model::HingeTranslation{Eigen::Vector3d::UnitZ(), model::Profile::constantRate(0, 3, 0, 900)};
  plates.appendages[1].slew[2].mode = model::AxisMode::Free;
  plates.appendages[1].translation =
      model::HingeTranslation{-Eigen::Vector3d::UnitX(), model::Profile::sinusoidal(0, 2, 60, 600)};
  plates.orbit.eccentricity = 0.2;
  cases.push_back(plates);
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (size_t c = 0; c < cases.size(); ++c) {
    const model::Spacecraft sc(cases[c]);
    for (int trial = 0; trial < 6; ++trial) {
      State s = zeroState(sc);
      s.theta = 0.1 + 0.4 * (u(rng) + 1.0);
      for (int i = 0; i < sc.dof(); ++i) {
        const bool modal = sc.layout().names[i][0] == 'u';
        s.q[i] = (modal ? 0.2 : 0.6) * u(rng);
        s.qd[i] = (modal ? 10.0 : 0.6) * u(rng);
      }
      SCOPED_TRACE("case " + std::to_string(c) + " trial " + std::to_string(trial));
      const dynamics::Equations a = dynamics::equationsOfMotion(sc, s);
      const dynamics::Equations p = dynamics::equationsOfMotionPointwise(sc, s);
      auto rel = [](const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
        return (x - y).cwiseAbs().maxCoeff() / y.cwiseAbs().maxCoeff();
      };
      EXPECT_LE(std::abs(a.lagrangian - p.lagrangian), 1e-12 * std::abs(p.lagrangian));
      EXPECT_LE(rel(a.M, p.M), 1e-12);
      EXPECT_LE(rel(a.f, p.f), 1e-12) << a.f.transpose() << "\n" << p.f.transpose();
      EXPECT_LE(rel(a.momentum, p.momentum), 1e-12);
      worst = std::max({worst, rel(a.M, p.M), rel(a.f, p.f), rel(a.momentum, p.momentum)});
    }
  }
  record("assembled_vs_point_max_rel", worst);
}

/// A spinning spacecraft with gravity off whose rigid beam lies along x0 and is carried out
/// along x0: every point stays on the x0 axis, so z0 stays a principal axis of the system and
/// the spin about it obeys I(t) w(t) = I0 w0 with (the beam from x_h to x_h + l, its centre
/// x_c = x_h + l/2, m0 the body's mass, m the beam's, M = m0 + m)
///   I(t) = J03 + m l^2 / 12 + (m0 m / M) x_c(t)^2.
struct SpinningTrack {
  double m0 = 1000, J03 = 700, m = 100, l = 2, x0 = 1, x1 = 5;
  model::SpacecraftDescription description(const model::Profile& offset) const {
    model::SpacecraftDescription d = testing::rigidBody(500, 600, J03);
    d.body.mass_kg = m0;
    d.gravity_gradient = false;
    model::Appendage a;
    a.name = "carriage";
    a.mass_kg = m;
    a.length_m = l;
    a.length = model::Profile::constant(l);
    a.nominal_orientation =
        testing::frameFromAxes(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());  // z_i = +x0
    a.hinge_body_m = {x0, 0.0, 0.0};
    a.translation = model::HingeTranslation{Eigen::Vector3d::UnitX(), offset};
    d.appendages.push_back(a);
    return d;
  }
  double inertia(double s) const {
    const double xc = x0 + s + 0.5 * l;
    return J03 + m * l * l / 12.0 + m0 * m / (m0 + m) * xc * xc;
  }
};

TEST(DynamicsTranslation, SpinChangesAsAngularMomentumPredicts) {
  const SpinningTrack track;
  for (const bool sinusoidal : {false, true}) {
    SCOPED_TRACE(sinusoidal ? "sinusoidal" : "constant rate");
    const double t0 = 60, T = 600, s1 = track.x1 - track.x0;
    const model::Profile offset = sinusoidal ? model::Profile::sinusoidal(0, s1, t0, T)
                                             : model::Profile::constantRate(0, s1, t0, T);
    const model::Spacecraft sc(track.description(offset));
    ASSERT_EQ(sc.dof(), 3);
    const double n = sc.meanMotion();
    State s0 = zeroState(sc);
    s0.qd[2] = 10.0;  // pitch rate: the spin about z0 = Z is 11 times the orbital rate
    const double w0 = n * (1.0 + s0.qd[2]);
    // The inertia the library computes is the closed form's (a check of the closed form).
    EXPECT_NEAR(dynamics::systemInertia_body(sc, s0)(2, 2), track.inertia(0), 1e-9);
    const dynamics::IntegrationResult r =
        dynamics::integrate(sc, s0, samples(n * 15 * 60, 30), tightOptions());
    ASSERT_FALSE(r.stopped) << r.stop_reason;
    double worst = 0;
    for (const State& s : r.samples) {
      const double t = s.theta / n;  // circular orbit from theta = 0
      const double w = n * (1.0 + s.qd[2]);
      const double predicted = w0 * track.inertia(0) / track.inertia(offset.value(t));
      worst = std::max(worst, std::abs(w - predicted) / predicted);
      EXPECT_NEAR(s.q[0], 0.0, 1e-9);  // no yaw or roll: the spin stays about z0
      EXPECT_NEAR(s.q[1], 0.0, 1e-9);
    }
    const State& last = r.samples.back();
    const double ratio = (1.0 + last.qd[2]) / (1.0 + s0.qd[2]);
    record(sinusoidal ? "spin_ratio_sinusoidal" : "spin_ratio_constant_rate", ratio);
    record(sinusoidal ? "spin_error_sinusoidal" : "spin_error_constant_rate", worst);
    EXPECT_NEAR(ratio, track.inertia(0) / track.inertia(s1), 1e-9);
    EXPECT_LT(worst, 1e-9) << "largest relative error of the spin during the travel";
    EXPECT_LT(ratio, 0.3);  // the travel is not a small effect: I1 / I0 = 3.65
  }
}

// The Chapter 5 reduction assumes a fixed hinge: dsdsa-butenin refuses a translated one.
TEST(DynamicsTranslation, PlanarReductionRefusesATranslatedHinge) {
  model::SpacecraftDescription d = testing::shuttle(0, 0.0);
  model::Appendage& a = d.appendages[0];
  a.hinge_body_m = {1.0, 0.0, 0.0};
  a.translation = model::HingeTranslation{Eigen::Vector3d::UnitX(), model::Profile::constant(0.5)};
  const model::Spacecraft sc(d);
  try {
    (void)analysis::PlanarSlew(sc);
    FAIL() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("translated"), std::string::npos) << e.what();
  }
}

// dsdsa-equilibria, -linearize and the periodic tools freeze the prescribed motion at
// --at-minute: the hinge then stays where the translation has it at that time.
TEST(DynamicsTranslation, FrozenWhereTheTravelHasTheHinge) {
  model::SpacecraftDescription d = carriedBeam(model::Profile::constantRate(-2, 4, 120, 10 * 60));
  d.orbit.eccentricity = 0.0;
  EXPECT_THROW(analysis::requireEquilibriumProblem(model::Spacecraft(d)), InputError);
  const model::SpacecraftDescription frozen = analysis::frozenDescription(d, 420.0);
  const model::Profile& s = frozen.appendages[0].translation->offset;
  EXPECT_TRUE(s.isConstant());
  EXPECT_DOUBLE_EQ(s.value0, 1.0);  // half way from -2 m to 4 m
  EXPECT_NO_THROW(analysis::requireEquilibriumProblem(model::Spacecraft(frozen)));
}

}  // namespace
}  // namespace dsdsa
