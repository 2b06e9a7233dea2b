// Keplerian time and true anomaly (docs/model.md section 1, Orbit): the time since perigee
// against the closed form of the mean anomaly, the orbital rate against differences of the
// time, the inverse, and the unwrapping over revolutions.
#include "dynamics/orbit_time.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/dual.hpp"

namespace dsdsa {
namespace {

constexpr double kPeriod_s = 5400.0;  // 90 min
constexpr double kMeanMotion = 2 * M_PI / kPeriod_s;
constexpr double kEccentricities[] = {0.0, 0.1, 0.4, 0.8};

/// Mean anomaly at true anomaly theta in (-pi, pi), written without the eccentric anomaly:
/// M = 2 atan(sqrt((1 - e)/(1 + e)) tan(theta/2)) - e sqrt(1 - e^2) sin(theta)/(1 + e cos(theta))
/// (the second term is e sin E, with sin E = sqrt(1 - e^2) sin(theta) / (1 + e cos(theta))).
double meanAnomalyClosedForm(double e, double theta) {
  const double half = std::atan(std::sqrt((1 - e) / (1 + e)) * std::tan(theta / 2));
  return 2 * half - e * std::sqrt(1 - e * e) * std::sin(theta) / (1 + e * std::cos(theta));
}

TEST(DynamicsOrbitTime, TimeSincePerigeeIsKeplersEquation) {
  for (double e : kEccentricities)
    for (double theta = -3.1; theta < 3.1; theta += 0.05) {
      const double t = dynamics::timeSincePerigee(e, kMeanMotion, theta);
      EXPECT_NEAR(t * kMeanMotion, meanAnomalyClosedForm(e, theta), 1e-12)
          << "e = " << e << ", theta = " << theta;
    }
}

TEST(DynamicsOrbitTime, ApsidesAreHalfAPeriodApart) {
  // By symmetry of the ellipse about its major axis, apogee comes half a period after
  // perigee and theta = +-pi/2 are symmetric about perigee.
  for (double e : kEccentricities) {
    EXPECT_DOUBLE_EQ(dynamics::timeSincePerigee(e, kMeanMotion, 0.0), 0.0);
    EXPECT_NEAR(dynamics::timeSincePerigee(e, kMeanMotion, M_PI - 1e-12), kPeriod_s / 2, 1e-6);
    EXPECT_NEAR(dynamics::timeSincePerigee(e, kMeanMotion, -M_PI / 2),
                -dynamics::timeSincePerigee(e, kMeanMotion, M_PI / 2), 1e-9);
  }
}

TEST(DynamicsOrbitTime, CircularOrbitRunsAtTheMeanMotion) {
  for (double theta : {-7.0, -1.0, 0.3, 2.9, 3.3, 10.0, 40.0}) {
    EXPECT_NEAR(dynamics::timeSincePerigee(0.0, kMeanMotion, theta), theta / kMeanMotion, 1e-9);
    EXPECT_DOUBLE_EQ(dynamics::orbitalRateRatio(0.0, theta), 1.0);
  }
}

TEST(DynamicsOrbitTime, OrbitalRateRatioIsTheInverseOfDtDtheta) {
  // theta_dot / n by central differences of t(theta) (h = 1e-5: error h^2 t'''/6 ~ 1e-10
  // relative) and through a dual number, against angular momentum h = r^2 theta_dot with
  // r = p / (1 + e cos theta): theta_dot / n = (1 + e cos theta)^2 / (1 - e^2)^(3/2).
  using D = dynamics::Dual<double>;
  const double h = 1e-5;
  for (double e : kEccentricities)
    for (double theta : {-2.0, -0.5, 0.0, 0.7, 2.5, 9.0}) {
      const double nu = dynamics::orbitalRateRatio(e, theta);
      const double expected = std::pow(1 + e * std::cos(theta), 2) / std::pow(1 - e * e, 1.5);
      EXPECT_NEAR(nu, expected, 1e-14 * expected);
      const double dt_dtheta = (dynamics::timeSincePerigee(e, kMeanMotion, theta + h) -
                                dynamics::timeSincePerigee(e, kMeanMotion, theta - h)) /
                               (2 * h);
      EXPECT_NEAR(1.0 / (kMeanMotion * dt_dtheta), nu, 1e-8 * nu) << "e " << e << " th " << theta;
      const D t = dynamics::timeSincePerigee(e, kMeanMotion, D(theta, 1.0));
      EXPECT_NEAR(1.0 / (kMeanMotion * t.b), nu, 1e-12 * nu) << "e " << e << " th " << theta;
    }
}

TEST(DynamicsOrbitTime, TimeIncreasesAcrossRevolutions) {
  // Unwrapped: one period more per revolution, continuous where the revolution count
  // changes (theta = odd multiples of pi), strictly increasing over several orbits.
  for (double e : kEccentricities) {
    double previous = -INFINITY;
    for (double theta = -4 * M_PI; theta <= 6 * M_PI; theta += 0.01) {
      const double t = dynamics::timeSincePerigee(e, kMeanMotion, theta);
      EXPECT_GT(t, previous) << "e " << e << ", theta " << theta;
      previous = t;
      EXPECT_NEAR(dynamics::timeSincePerigee(e, kMeanMotion, theta + 2 * M_PI), t + kPeriod_s,
                  1e-8);
    }
    for (int k : {-1, 1, 3}) {
      const double before = dynamics::timeSincePerigee(e, kMeanMotion, k * M_PI - 1e-9);
      const double after = dynamics::timeSincePerigee(e, kMeanMotion, k * M_PI + 1e-9);
      EXPECT_NEAR(after, before, 1e-5) << "e " << e << ", k " << k;
      EXPECT_NEAR(0.5 * (before + after), k * kPeriod_s / 2, 1e-5);
    }
  }
}

TEST(DynamicsOrbitTime, TrueAnomalyAtInvertsTheTime) {
  for (double e : kEccentricities)
    for (double theta = -9.0; theta < 15.0; theta += 0.37) {
      const double t = dynamics::timeSincePerigee(e, kMeanMotion, theta);
      EXPECT_NEAR(dynamics::trueAnomalyAt(e, kMeanMotion, t), theta, 1e-10)
          << "e " << e << ", theta " << theta;
    }
  // A quarter period after perigee of a circular orbit: a quarter turn.
  EXPECT_NEAR(dynamics::trueAnomalyAt(0.0, kMeanMotion, kPeriod_s / 4), M_PI / 2, 1e-14);
  // Faster than average near perigee (Kepler's second law): ahead of the mean anomaly.
  EXPECT_GT(dynamics::trueAnomalyAt(0.1, kMeanMotion, kPeriod_s / 8), M_PI / 4);
  EXPECT_LT(dynamics::trueAnomalyAt(0.1, kMeanMotion, kPeriod_s / 8 + kPeriod_s / 2),
            M_PI / 4 + M_PI);
}

// Up to the largest eccentricity the files may give (model::kMaxEccentricity): the inverse
// holds to 1e-10 rad, and time and anomaly increase together. Newton's method from
// E = M + e sin M diverged near e = 1 (6.4 rad off at e = 0.999; a run in minutes at
// e = 1 - 1e-16 went backwards).
TEST(DynamicsOrbitTime, TrueAnomalyAtInvertsTheTimeNearAParabola) {
  for (double e : {0.9, 0.95, 0.99}) {
    double last_t = -1e300;
    for (double theta = -3.99 * M_PI; theta < 4 * M_PI; theta += 1e-3) {
      const double t = dynamics::timeSincePerigee(e, kMeanMotion, theta);
      EXPECT_GT(t, last_t) << "e " << e << ", theta " << theta;
      last_t = t;
      ASSERT_NEAR(dynamics::trueAnomalyAt(e, kMeanMotion, t), theta, 1e-10)
          << "e " << e << ", theta " << theta;
    }
  }
}

}  // namespace
}  // namespace dsdsa
