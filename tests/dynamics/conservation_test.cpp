// Conservation laws through long integrations (issue 3, tests 1 and 2).
#include <gtest/gtest.h>

#include <cstdlib>

#include "dynamics/integrate.hpp"
#include "dynamics/system_properties.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using model::State;
using testing::kDeg;

State initialState(const model::Spacecraft& sc,
                   const std::vector<std::pair<std::string, double>>& q,
                   const std::vector<std::pair<std::string, double>>& qd = {}) {
  State s;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  auto index = [&](const std::string& name) {
    const auto& names = sc.layout().names;
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return static_cast<int>(it - names.begin());
  };
  for (const auto& [name, v] : q) s.q[index(name)] = v;
  for (const auto& [name, v] : qd) s.qd[index(name)] = v;
  return s;
}

std::vector<double> samples(double theta_end, int count) {
  std::vector<double> t;
  for (int k = 0; k <= count; ++k) t.push_back(theta_end * k / count);
  return t;
}

/// Largest |H - H0| / |H0| over the samples of a run at rtol 1e-12.
double jacobiDrift(const model::SpacecraftDescription& d, const State& s0, double orbits,
                   dynamics::Method method) {
  const model::Spacecraft sc(d);
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-14;
  opt.method = method;
  const dynamics::IntegrationResult r =
      dynamics::integrate(sc, s0, samples(2 * M_PI * orbits, 60), opt);
  EXPECT_FALSE(r.stopped) << r.stop_reason;
  EXPECT_EQ(r.samples.size(), 61u);
  const double H0 = dynamics::jacobiIntegral(sc, s0);
  double drift = 0;
  for (const State& s : r.samples)
    drift = std::max(drift, std::abs(dynamics::jacobiIntegral(sc, s) - H0) / std::abs(H0));
  return drift;
}

// Test 1: Jacobi integral, circular orbit, nothing prescribed, 3 orbits at rtol 1e-12.
constexpr double kJacobiTol = 1e-9;

TEST(DynamicsJacobi, RigidBody) {
  const model::Spacecraft sc(testing::rigidBody(300, 500, 700));
  const State s0 = initialState(sc, {{"yaw", 10 * kDeg}, {"roll", -8 * kDeg}, {"pitch", 20 * kDeg}},
                                {{"roll", 0.05}});
  EXPECT_LT(jacobiDrift(testing::rigidBody(300, 500, 700), s0, 3, dynamics::Method::Dopri5),
            kJacobiTol);
}

TEST(DynamicsJacobi, TestConfig1FreePlates) {
  const model::Spacecraft sc(testing::testConfig1());
  const State s0 = initialState(sc,
                                {{"yaw", 5 * kDeg},
                                 {"roll", 3 * kDeg},
                                 {"pitch", 10 * kDeg},
                                 {"alpha1_z", 20 * kDeg},
                                 {"alpha2_z", -10 * kDeg}},
                                {{"alpha1_z", 0.3}});
  EXPECT_LT(jacobiDrift(testing::testConfig1(), s0, 3, dynamics::Method::Dopri5), kJacobiTol);
}

double sfuJacobiDrift(double orbits) {
  model::SpacecraftDescription d = testing::sfu('B');
  const model::Spacecraft sc(d);
  const State s0 = initialState(sc, {{"yaw", 2 * kDeg},
                                     {"roll", 3 * kDeg},
                                     {"pitch", 5 * kDeg},
                                     {"u1_x1", 0.05},
                                     {"u2_x1", -0.02}});
  return jacobiDrift(d, s0, orbits, dynamics::Method::Rkf78);
}

// The paddles vibrate at ~1000 rad per rad of true anomaly: 3 orbits at rtol 1e-12 take
// ~2.2e6 right-hand sides (12 min on this machine), too long for CI, which runs a quarter
// orbit (~750 vibration periods); the full 3 orbits run with DSDSA_LONG_TESTS=1.
TEST(DynamicsJacobi, SfuFlexiblePaddles) { EXPECT_LT(sfuJacobiDrift(0.25), kJacobiTol); }

TEST(DynamicsJacobi, SfuFlexiblePaddlesThreeOrbits) {
  if (std::getenv("DSDSA_LONG_TESTS") == nullptr)
    GTEST_SKIP() << "long test: set DSDSA_LONG_TESTS=1";
  EXPECT_LT(sfuJacobiDrift(3.0), kJacobiTol);
}

TEST(DynamicsJacobi, ShuttleBeamTiltedTwoModesEachWay) {
  model::SpacecraftDescription d = testing::shuttle(30 * kDeg, 0.0);
  const model::Spacecraft sc(d);
  const State s0 = initialState(sc, {{"roll", 2 * kDeg},
                                     {"pitch", 3 * kDeg},
                                     {"u1_x1", 0.2},
                                     {"u1_y1", 0.1},
                                     {"u1_x2", 0.02},
                                     {"u1_y2", -0.01}});
  EXPECT_LT(jacobiDrift(d, s0, 3, dynamics::Method::Rkf78), kJacobiTol);
}

/// Largest deviation of the inertial angular momentum (each component, relative to
/// |h0|) over a run with gravity off.
double momentumDrift(model::SpacecraftDescription d, const State& s0, double theta_end) {
  d.gravity_gradient = false;
  const model::Spacecraft sc(d);
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-14;
  opt.method = dynamics::Method::Rkf78;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, samples(theta_end, 40), opt);
  EXPECT_FALSE(r.stopped) << r.stop_reason;
  const Eigen::Vector3d h0 = dynamics::angularMomentum_inertial(sc, s0);
  double drift = 0;
  for (const State& s : r.samples)
    drift = std::max(
        drift, (dynamics::angularMomentum_inertial(sc, s) - h0).cwiseAbs().maxCoeff() / h0.norm());
  return drift;
}

constexpr double kMomentumTol = 1e-9;

// Test 2: gravity off, combined deployment and slew: the inertial angular momentum about
// the system centre of mass is conserved, through the rate jumps at the start and end of
// the constant-rate deployment (momenta carried over) and the stowed mass.
TEST(DynamicsMomentum, SfuDeployingAndSlewingPaddles) {
  model::SpacecraftDescription d = testing::sfu('B');
  const double n = 2 * M_PI / d.orbit.period_s;
  for (model::Appendage& a : d.appendages) {
    a.length = model::Profile::constantRate(6, 10, 60, 4 * 60);
    a.slew[1].mode = model::AxisMode::Prescribed;
    a.slew[1].profile = model::Profile::sinusoidal(0, 30 * kDeg, 120, 4 * 60);
  }
  const model::Spacecraft sc(d);
  const State s0 = initialState(sc, {{"roll", 2 * kDeg}, {"u1_x1", 0.01}}, {{"yaw", 0.3}});
  EXPECT_LT(momentumDrift(d, s0, n * 7 * 60), kMomentumTol);
}

TEST(DynamicsMomentum, ShuttleBeamDeployingAndSlewing) {
  model::SpacecraftDescription d = testing::shuttle(30 * kDeg, 0.1);
  const double n = 2 * M_PI / d.orbit.period_s;
  model::Appendage& a = d.appendages[0];
  a.length = model::Profile::constantRate(10, 33, 120, 20 * 60);
  a.slew[0].mode = model::AxisMode::Prescribed;
  a.slew[0].profile = model::Profile::sinusoidal(0, 60 * kDeg, 300, 15 * 60);
  a.slew[1].mode = model::AxisMode::Free;
  const model::Spacecraft sc(d);
  const State s0 = initialState(sc, {{"pitch", 5 * kDeg}, {"u1_x1", 0.3}}, {{"roll", 0.2}});
  EXPECT_LT(momentumDrift(d, s0, n * 25 * 60), kMomentumTol);
}

}  // namespace
}  // namespace dsdsa
