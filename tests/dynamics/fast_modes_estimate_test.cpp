// What the quasi-static modes neglect (dynamics/fast_modes.hpp): the estimate in the report
// does not depend on the output step, and at a break point it is the vibration the resolved
// run actually starts there.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dynamics/integrate.hpp"
#include "dynamics/orbit_time.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

/// The number after `key` in the report (the first coordinate's).
double reported(const std::string& report, const std::string& key) {
  const size_t at = report.find(key);
  EXPECT_NE(at, std::string::npos) << report;
  return at == std::string::npos ? NAN : std::stod(report.substr(at + key.size()));
}

/// The SFU's 10 m paddles (about 1e3 times the orbital rate) deploying from 9.5 m at a constant
/// rate for half a minute, then held: the stop starts a vibration.
model::SpacecraftDescription deployThenStop() {
  auto d = testing::sfu('B', 9.5);
  for (model::Appendage& a : d.appendages)
    a.length = model::Profile::constantRate(9.5, 10.0, 0, 30);  // [m], [s]
  return d;
}

std::vector<double> span(double end, int n) {
  std::vector<double> th;
  for (int k = 0; k <= n; ++k) th.push_back(end * k / n);
  return th;
}

model::State rest(const model::Spacecraft& sc) {
  return model::State{0.0, Eigen::VectorXd::Zero(sc.dof()), Eigen::VectorXd::Zero(sc.dof())};
}

// The samples' second differences of the deflection, taken across the break, saw its step
// over the spacing squared: 25 times more for a five times finer step. Now they restart at
// the break and the step is estimated there itself.
TEST(DynamicsFastModesEstimate, TheNeglectedInertiaDoesNotDependOnTheOutputStep) {
  const model::Spacecraft sc(deployThenStop());
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-9;
  opt.fast_modes = dynamics::FastModes::QuasiStatic;
  const double end = 8.0 * testing::kDeg;  // 2 min
  const dynamics::IntegrationResult coarse = dynamics::integrate(sc, rest(sc), span(end, 40), opt);
  const dynamics::IntegrationResult fine = dynamics::integrate(sc, rest(sc), span(end, 1000), opt);
  ASSERT_FALSE(coarse.stopped || fine.stopped);
  const double a = reported(coarse.fast_modes_report, "neglected inertia ~");
  const double b = reported(fine.fast_modes_report, "neglected inertia ~");
  EXPECT_GT(a, 0.0);
  EXPECT_NEAR(b / a, 1.0, 0.2) << coarse.fast_modes_report << "\n" << fine.fast_modes_report;
  EXPECT_EQ(reported(coarse.fast_modes_report, "started at break points ~"),
            reported(fine.fast_modes_report, "started at break points ~"));
}

// The resolved run (rkf78) vibrates about the quasi-static deflection after the stop with
// the amplitude the report gives (from the step of the deflection and the mode's rate given
// by the momenta's continuity, over its frequency).
TEST(DynamicsFastModesEstimate, TheVibrationStartedAtABreakIsTheResolvedRuns) {
  const model::Spacecraft sc(deployThenStop());
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-13;
  const double end = 8.0 * testing::kDeg;
  const std::vector<double> th = span(end, 1600);
  opt.fast_modes = dynamics::FastModes::QuasiStatic;
  const dynamics::IntegrationResult quasi = dynamics::integrate(sc, rest(sc), th, opt);
  opt.fast_modes = dynamics::FastModes::Resolved;
  opt.method = dynamics::Method::Rkf78;
  model::State start = rest(sc);
  start.q = quasi.samples.front().q;  // from the static deflection: no vibration before the stop
  const dynamics::IntegrationResult resolved = dynamics::integrate(sc, start, th, opt);
  ASSERT_FALSE(quasi.stopped || resolved.stopped) << quasi.stop_reason << resolved.stop_reason;
  const double estimate = reported(quasi.fast_modes_report, "started at break points ~");
  const int u = sc.layout().appendages[0].modal_offset;
  const double t_stop = 30.0;  // [s]
  double before = 0.0, after = 0.0;
  for (size_t k = 0; k < th.size(); ++k) {
    const double d = std::abs(resolved.samples[k].q[u] - quasi.samples[k].q[u]);
    double& side = dynamics::runTime_s(sc, th[k]) < t_stop ? before : after;
    side = std::max(side, d);
  }
  EXPECT_LT(before, 0.1 * after) << "the vibration starts at the stop";
  EXPECT_GT(estimate, 0.8 * after) << quasi.fast_modes_report;
  EXPECT_LT(estimate, 1.25 * after) << quasi.fast_modes_report;
}

}  // namespace
}  // namespace dsdsa
