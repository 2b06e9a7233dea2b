// Quasi-static fast modes (dynamics/fast_modes.hpp) and CVODE's Adams methods behind
// dynamics::integrate.
#include "dynamics/fast_modes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/integrate.hpp"
#include "dynamics/method_choice.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

model::State rest(const model::Spacecraft& sc) {
  model::State s;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  return s;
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

/// The SFU with 1 m paddles of 6 kg retrieving to 0.9 m in a minute: modes ~1e5 times the
/// orbital rate.
model::SpacecraftDescription retrievingShortPaddles() {
  auto d = testing::sfu('B', 1.0);
  for (model::Appendage& a : d.appendages) {
    a.mass_kg = 6.0;
    a.length_m = 1.0;
    a.length = model::Profile::constantRate(1.0, 0.9, 0, 60);
  }
  return d;
}

// The librations of the fully resolved explicit run (every cycle of the paddles followed)
// with the paddles quasi-static, at a small fraction of the evaluations; at every sample the
// modal rows of the equations balance (q_f'' = 0 at q_f' = 0), and the report names the modes.
TEST(DynamicsFastModes, QuasiStaticPaddlesFollowTheResolvedLibrations) {
  const model::Spacecraft sc(retrievingShortPaddles());
  model::State s0 = rest(sc);
  s0.q[1] = 1.0 * testing::kDeg;
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-11;
  opt.method = dynamics::Method::Rkf78;
  const std::vector<double> th = span(2 * testing::kDeg, 4);  // across the break point at 60 s
  const dynamics::IntegrationResult resolved = dynamics::integrate(sc, s0, th, opt);
  opt.method = dynamics::Method::Auto;
  opt.fast_modes = dynamics::FastModes::QuasiStatic;
  const dynamics::IntegrationResult quasi = dynamics::integrate(sc, s0, th, opt);
  ASSERT_FALSE(quasi.stopped) << quasi.stop_reason;
  ASSERT_EQ(quasi.samples.size(), th.size());
  EXPECT_LT(maxAngleDifference(resolved, quasi), 1e-5 * s0.q[1]);
  EXPECT_LT(50 * quasi.rhs_evaluations, resolved.rhs_evaluations)
      << "quasi-static " << quasi.rhs_evaluations << ", resolved " << resolved.rhs_evaluations;
  EXPECT_NE(quasi.fast_modes_report.find("u1_x1"), std::string::npos) << quasi.fast_modes_report;
  EXPECT_NE(quasi.fast_modes_report.find("u2_x1"), std::string::npos) << quasi.fast_modes_report;
  EXPECT_EQ(quasi.method_report.find("bdf"), std::string::npos) << quasi.method_report;
  for (const model::State& s : quasi.samples) {
    const Eigen::VectorXd qdd = dynamics::accelerations(sc, s);
    for (int c : {3, 4}) {
      EXPECT_EQ(s.qd[c], 0.0);
      // Against the elastic acceleration of the deflection itself (omega^2 q_f ~ 1e10 q_f).
      EXPECT_LT(std::abs(qdd[c]), 1e-6 * 1e10 * std::abs(s.q[c]) + 1e-12) << "theta " << s.theta;
    }
  }
}

// Modes slower than the threshold stay resolved: nothing is quasi-static, no report.
TEST(DynamicsFastModes, ModesBelowTheRatioAreResolved) {
  const model::Spacecraft sc(retrievingShortPaddles());
  const Eigen::VectorXd slowest = dynamics::slowestModalRatesPerRad(sc, 0.0, 0.01);
  EXPECT_GT(slowest[3], 1e4);
  EXPECT_LT(slowest[3], dynamics::modalRatesPerRad(sc, 0.0, 0.01)[3]) << "1 m against 0.9 m";
  dynamics::QuasiStaticModes above(sc, 0.0, 0.01, 2.0 * slowest[3], 1e-8, 1e-6);
  EXPECT_TRUE(above.empty());
  dynamics::QuasiStaticModes below(sc, 0.0, 0.01, 0.5 * slowest[3], 1e-8, 1e-6);
  EXPECT_EQ(below.coordinates(), (std::vector<int>{3, 4}));
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-8;
  opt.fast_modes = dynamics::FastModes::QuasiStatic;
  opt.fast_mode_ratio = 2.0 * slowest[3];
  const dynamics::IntegrationResult r = dynamics::integrate(sc, rest(sc), span(0.01, 2), opt);
  EXPECT_TRUE(r.fast_modes_report.empty()) << r.fast_modes_report;
}

// CVODE's Adams methods (samples interpolated) follow the Shuttle's deploying beam, vibration
// and break point included, as dopri5 does, with fewer evaluations.
TEST(DynamicsFastModes, AdamsAgreesWithDopri5OnANonStiffRun) {
  auto d = testing::shuttle(20 * testing::kDeg, 0.1);
  d.appendages[0].length = model::Profile::constantRate(30, 33, 0, 2 * 60);
  const model::Spacecraft sc(d);
  model::State s0 = rest(sc);
  s0.q[2] = 0.1;
  s0.q[3] = 0.05;  // u1_x1 [m]
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-13;
  opt.atol_modal_m = 1e-13;
  opt.method = dynamics::Method::Dopri5;
  const std::vector<double> th = span(0.4, 8);
  const dynamics::IntegrationResult dopri = dynamics::integrate(sc, s0, th, opt);
  opt.method = dynamics::Method::Adams;
  opt.rtol = 1e-12;
  const dynamics::IntegrationResult adams = dynamics::integrate(sc, s0, th, opt);
  ASSERT_FALSE(adams.stopped) << adams.stop_reason;
  ASSERT_EQ(adams.samples.size(), th.size());
  for (size_t k = 0; k < th.size(); ++k) EXPECT_EQ(adams.samples[k].theta, th[k]);
  EXPECT_LT(maxAngleDifference(dopri, adams), 1e-8);
  EXPECT_LT(adams.rhs_evaluations, dopri.rhs_evaluations);
}

}  // namespace
}  // namespace dsdsa
