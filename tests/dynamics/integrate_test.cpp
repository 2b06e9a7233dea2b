// The integrator seam: samples at exactly the requested anomalies, break points.
#include "dynamics/integrate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"

namespace dsdsa {
namespace {

dynamics::State rest(const model::Spacecraft& sc) {
  dynamics::State s;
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
  dynamics::State s0 = rest(sc);
  s0.q[2] = 0.1;
  const std::vector<double> thetas{0.0, 0.1, 0.25, 1.0, 2.0};
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, thetas, {});
  ASSERT_EQ(r.samples.size(), thetas.size());
  for (size_t k = 0; k < thetas.size(); ++k) EXPECT_EQ(r.samples[k].theta, thetas[k]);
  EXPECT_EQ(r.samples[0].q[2], 0.1);
  EXPECT_GT(r.rhs_evaluations, 0);
}

}  // namespace
}  // namespace dsdsa
