// run::checkRunSettings and the sampled anomalies: one check for every tool.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "dsdsa_error.hpp"
#include "run/settings.hpp"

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
  const std::vector<double> th = run::sampleOffsetsRad(r);
  ASSERT_EQ(th.size(), 4u);
  EXPECT_DOUBLE_EQ(th.back(), 1.2 * M_PI / 180);
  r.theta_end_deg = 1.0;
  EXPECT_EQ(run::sampleOffsetsRad(r).size(), 3u);  // 0, 0.5, 1: the end is a step
}

TEST(RunSettings, MethodNamesRoundTrip) {
  for (const std::string& n : run::methodNames())
    EXPECT_EQ(run::methodName(run::parseMethod(n)), n);
  EXPECT_THROW(run::parseMethod("euler"), InputError);
}

}  // namespace
