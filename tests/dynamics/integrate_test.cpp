// The integrator seam: samples at exactly the requested anomalies, break points.
#include "dynamics/integrate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

model::State rest(const model::Spacecraft& sc) {
  model::State s;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  return s;
}

// Samples within rounding of a break point (a maneuver ending on a sample, where the
// sample and the break point differ by an ulp) are produced, at their requested anomalies.
TEST(DynamicsIntegrate, SamplesAnUlpFromABreakPoint) {
  auto d = testing::shuttle(0.0, 0.0);
  d.appendages[0].length = model::Profile::constantRate(10, 33, 0, 12 * 60);
  const model::Spacecraft sc(d);
  const std::vector<double> breaks = dynamics::breakPointAnomalies(sc);
  ASSERT_EQ(breaks.size(), 1u);
  const double b = breaks[0];
  for (double sample : {std::nextafter(b, 0.0), b, std::nextafter(b, 10.0)}) {
    const std::vector<double> thetas{0.0, 0.5 * b, sample, 1.5 * b};
    const dynamics::IntegrationResult r = dynamics::integrate(sc, rest(sc), thetas, {});
    ASSERT_FALSE(r.stopped) << r.stop_reason;
    ASSERT_EQ(r.samples.size(), thetas.size());
    for (size_t k = 0; k < thetas.size(); ++k) EXPECT_NEAR(r.samples[k].theta, thetas[k], 1e-10);
  }
}

// Samples come out at exactly the requested anomalies (dense output), including the
// first one at the initial state.
TEST(DynamicsIntegrate, SamplesAtRequestedAnomalies) {
  const model::Spacecraft sc(testing::rigidBody(300, 500, 700, 0.1));
  model::State s0 = rest(sc);
  s0.q[2] = 0.1;
  const std::vector<double> thetas{0.0, 0.1, 0.25, 1.0, 2.0};
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, thetas, {});
  ASSERT_EQ(r.samples.size(), thetas.size());
  for (size_t k = 0; k < thetas.size(); ++k) EXPECT_EQ(r.samples[k].theta, thetas[k]);
  EXPECT_EQ(r.samples[0].q[2], 0.1);
  EXPECT_GT(r.rhs_evaluations, 0);
}

std::vector<double> span(double end, int n) {
  std::vector<double> th;
  for (int k = 0; k <= n; ++k) th.push_back(end * k / n);
  return th;
}

double maxAngleDifference(const dynamics::IntegrationResult& a,
                          const dynamics::IntegrationResult& b) {
  double d = 0.0;
  for (size_t k = 0; k < a.samples.size(); ++k)
    d = std::max(d, (a.samples[k].q.head(3) - b.samples[k].q.head(3)).cwiseAbs().maxCoeff());
  return d;
}

// The stiff method on a run that is not stiff (the Shuttle's beam deploying from 30 m to
// 33 m, a break point at the end of the deployment, e = 0.1) follows the same motion,
// vibration included, as Dormand-Prince.
TEST(DynamicsIntegrate, Rosenbrock4AgreesWithDopri5OnANonStiffRun) {
  auto d = testing::shuttle(20 * testing::kDeg, 0.1);
  d.appendages[0].length = model::Profile::constantRate(30, 33, 0, 2 * 60);
  const model::Spacecraft sc(d);
  model::State s0 = rest(sc);
  s0.q[2] = 0.1;
  s0.q[3] = 0.05;  // u1_x1 [m]
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-9;
  opt.atol = 1e-12;
  const std::vector<double> th = span(0.4, 8);
  const dynamics::IntegrationResult explicit_run = dynamics::integrate(sc, s0, th, opt);
  opt.method = dynamics::Method::Rosenbrock4;
  const dynamics::IntegrationResult stiff_run = dynamics::integrate(sc, s0, th, opt);
  ASSERT_FALSE(stiff_run.stopped) << stiff_run.stop_reason;
  ASSERT_EQ(stiff_run.samples.size(), th.size());
  EXPECT_LT(maxAngleDifference(explicit_run, stiff_run), 1e-7);
  double du = 0.0;
  for (size_t k = 0; k < th.size(); ++k)
    du = std::max(
        du,
        (explicit_run.samples[k].q.tail(4) - stiff_run.samples[k].q.tail(4)).cwiseAbs().maxCoeff());
  EXPECT_LT(du, 1e-6 * s0.q[3]) << "modal coordinates [m]";
}

// The SFU with 1 m paddles: their first mode is ~1e5 times the orbital rate, so the
// explicit method follows every cycle. From a roll disturbance, with the paddles at rest,
// the stiff method gives the same librations with a small fraction of the evaluations.
TEST(DynamicsIntegrate, Rosenbrock4FollowsTheLibrationsOfAStiffSpacecraft) {
  auto d = testing::sfu('B', 1.0);
  for (model::Appendage& a : d.appendages) {
    a.mass_kg = 6.0;
    a.length_m = 1.0;
  }
  const model::Spacecraft sc(d);
  model::State s0 = rest(sc);
  s0.q[1] = 1.0 * testing::kDeg;
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-11;
  const std::vector<double> th = span(2 * testing::kDeg, 4);
  const dynamics::IntegrationResult explicit_run = dynamics::integrate(sc, s0, th, opt);
  opt.method = dynamics::Method::Rosenbrock4;
  const dynamics::IntegrationResult stiff_run = dynamics::integrate(sc, s0, th, opt);
  ASSERT_FALSE(stiff_run.stopped) << stiff_run.stop_reason;
  EXPECT_LT(maxAngleDifference(explicit_run, stiff_run), 1e-6 * s0.q[1]);
  EXPECT_LT(20 * stiff_run.rhs_evaluations, explicit_run.rhs_evaluations)
      << "stiff " << stiff_run.rhs_evaluations << ", explicit " << explicit_run.rhs_evaluations;
}

}  // namespace
}  // namespace dsdsa
