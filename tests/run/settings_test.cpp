// run::checkRunSettings and the sampled anomalies: one check for every tool.
#include "run/settings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "dsdsa_error.hpp"
#include "dynamics/orbit_time.hpp"
#include "model/spacecraft.hpp"

namespace {

using namespace dsdsa;

std::string message(const io::RunSettings& r) {
  try {
    run::checkRunSettings(r);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(RunSettings, TheDefaultsPass) { EXPECT_EQ(message(io::RunSettings{}), ""); }

TEST(RunSettings, EachBadValueIsNamedWithAReadableNumber) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto expect = [](const std::function<void(io::RunSettings&)>& set, const std::string& words) {
    io::RunSettings r;
    set(r);
    const std::string m = message(r);
    EXPECT_NE(m.find(words), std::string::npos) << m;
    EXPECT_LT(m.size(), 200u) << m;
  };
  expect([](auto& r) { r.theta_end_deg = 0; }, "--theta-end/--orbits: 0 is not allowed");
  expect([](auto& r) { r.theta_end_deg = 1e308; }, "1e+308");
  expect([&](auto& r) { r.theta_end_deg = nan; }, "nan");
  expect([](auto& r) { r.step_deg = 0; }, "--step: 0 is not allowed (must be > 0)");
  expect([](auto& r) { r.step_deg = 1e-10; }, "step 1e-10 deg");
  expect([](auto& r) { r.step_deg = 1e-300; }, "more than 10^7 rows");
  expect([](auto& r) { r.rtol = 1; }, "--rtol: 1 is not allowed");
  expect([](auto& r) { r.atol = -1; }, "--atol: -1 is not allowed");
  expect([](auto& r) { r.method = "euler"; }, "method \"euler\" is not one of");
  expect([](auto& r) { r.angle_limit_deg = -1; }, "--angle-limit: -1");
}

TEST(RunSettings, OffsetsIncludeTheEnd) {
  io::RunSettings r;
  r.theta_end_deg = 1.2;
  r.step_deg = 0.5;
  const std::vector<double> th = run::sampleOffsetsRad(r).toVector();
  ASSERT_EQ(th.size(), 4u);
  EXPECT_DOUBLE_EQ(th.back(), 1.2 * M_PI / 180);
  r.theta_end_deg = 1.0;
  EXPECT_EQ(run::sampleOffsetsRad(r).size(), 3u);  // 0, 0.5, 1: the end is a step
}

// Issue 31: --theta-end 1e-300 reached CVODE, which refused it (exit 3): a span too short to
// integrate is bad input, below a stated minimum.
TEST(RunSettings, ASpanBelowTheMinimumIsRefused) {
  io::RunSettings r;
  for (double end : {1e-300, 1e-10, 0.99e-9}) {
    r.theta_end_deg = end;
    EXPECT_NE(message(r).find("at least 1e-09 deg"), std::string::npos) << end << message(r);
  }
  r.theta_end_deg = 1e-9;
  EXPECT_EQ(message(r), "");
}

// A span shorter than the step is two rows, its start and its end (the end was dropped when
// it was within 1e-9 steps of the start, leaving a run of one row and nothing to integrate).
TEST(RunSettings, ASpanShorterThanTheStepIsItsStartAndEnd) {
  io::RunSettings r;
  r.theta_end_deg = 1e-9;
  r.step_deg = 1;
  const std::vector<double> th = run::sampleOffsetsRad(r).toVector();
  ASSERT_EQ(th.size(), 2u);
  EXPECT_EQ(th[0], 0.0);
  EXPECT_DOUBLE_EQ(th[1], 1e-9 * M_PI / 180);
}

TEST(RunSettings, MethodNamesRoundTrip) {
  for (const std::string& n : run::methodNames())
    EXPECT_EQ(run::methodName(run::parseMethod(n)), n);
  EXPECT_THROW(run::parseMethod("euler"), InputError);
}

}  // namespace

namespace time_span {

using namespace dsdsa;

model::Spacecraft rigidInOrbit(double e, double period_s, double theta0) {
  model::SpacecraftDescription d;
  d.body.mass_kg = 1000;
  d.body.J_body_kgm2 = {500, 600, 700};
  d.orbit.eccentricity = e;
  d.orbit.period_s = period_s;
  d.orbit.initial_true_anomaly_rad = theta0;
  return model::Spacecraft(d);
}

io::RunSettings inTime(double minutes, double step_min) {
  io::RunSettings r;
  r.minutes = minutes;
  r.step_min = step_min;
  return r;
}

TEST(RunSettingsTimeSpan, BothOrNeitherAndPositive) {
  EXPECT_TRUE(run::spanInTime(inTime(2, 0.1)));
  EXPECT_FALSE(run::spanInTime(io::RunSettings{}));
  EXPECT_EQ(message(inTime(2, 0.1)), "");
  EXPECT_NE(message(inTime(2, 0)).find("--minutes: a span in time is sampled in time"),
            std::string::npos);
  EXPECT_NE(message(inTime(0, 0.1)).find("--step-min: a span in time"), std::string::npos);
  EXPECT_NE(message(inTime(-1, 0.1)).find("--minutes: -1 is not allowed"), std::string::npos);
  EXPECT_NE(message(inTime(1, 1e-300)).find("more than 10^7 rows"), std::string::npos);
  // Issue 31: as for a span in true anomaly, a minimum.
  EXPECT_NE(message(inTime(1e-300, 1e-300)).find("--minutes: 1e-300 is not allowed"),
            std::string::npos)
      << message(inTime(1e-300, 1e-300));
  EXPECT_NE(message(inTime(1e-300, 1)).find("at least 1e-09 min"), std::string::npos);
  EXPECT_EQ(message(inTime(1e-9, 1)), "");
}

TEST(RunSettingsTimeSpan, SamplesAreAtEqualTimesByKeplersEquation) {
  // An elliptic orbit (e = 0.3, 90 min) from theta0 = 100 deg: 25 min every 0.1 min, past
  // the end of a step (25 min is no multiple of 0.3 min: the end is a row of its own).
  const double e = 0.3, period_s = 5400, theta0 = 100 * M_PI / 180;
  const model::Spacecraft sc = rigidInOrbit(e, period_s, theta0);
  const io::RunSettings r = inTime(25, 0.3);
  const std::vector<double> th = run::sampleThetas(sc, r, theta0).toVector();
  ASSERT_EQ(th.size(), 85u);  // 0, 0.3, ..., 24.9 and 25
  EXPECT_EQ(th.front(), theta0);
  const double n = sc.meanMotion();
  const double t0 = dynamics::timeSincePerigee(e, n, theta0);
  for (size_t k = 0; k < th.size(); ++k) {
    const double t_min = k + 1 < th.size() ? 0.3 * static_cast<double>(k) : 25.0;
    EXPECT_NEAR((dynamics::timeSincePerigee(e, n, th[k]) - t0) / 60.0, t_min, 1e-10) << k;
    if (k > 0) {
      EXPECT_GT(th[k], th[k - 1]);
    }
  }
  // Kepler: the anomaly advances faster near perigee; here (theta from 100 deg towards
  // apogee) the steps in true anomaly shrink.
  EXPECT_LT(th[80] - th[79], th[1] - th[0]);
  // A circular orbit: the true anomaly is the mean anomaly, theta0 + n t.
  const model::Spacecraft round = rigidInOrbit(0.0, period_s, 0.0);
  const std::vector<double> c = run::sampleThetas(round, inTime(3, 1), 0.0).toVector();
  ASSERT_EQ(c.size(), 4u);
  for (size_t k = 0; k < c.size(); ++k) EXPECT_NEAR(c[k], n * 60.0 * static_cast<double>(k), 1e-14);
  // In degrees the samples are theta0 + the offsets, as before.
  io::RunSettings deg;
  deg.theta_end_deg = 1.2;
  deg.step_deg = 0.5;
  const std::vector<double> d = run::sampleThetas(sc, deg, theta0).toVector();
  const std::vector<double> off = run::sampleOffsetsRad(deg).toVector();
  ASSERT_EQ(d.size(), off.size());
  for (size_t k = 0; k < d.size(); ++k) EXPECT_EQ(d[k], theta0 + off[k]);
}

TEST(RunSettingsTimeSpan, ASpanBeyondTheLongestRunIsRefused) {
  const model::Spacecraft sc = rigidInOrbit(0.0, 60.0, 0.0);  // one orbit a minute
  try {
    (void)run::sampleThetas(sc, inTime(2e5, 1e3), 0.0);
    ADD_FAILURE() << "accepted 2e5 orbits";
  } catch (const InputError& ex) {
    EXPECT_NE(std::string(ex.what()).find("--minutes: 200000 is not allowed"), std::string::npos)
        << ex.what();
  }
}

}  // namespace time_span
