// FastModes::Auto (the default): quasi-static modes where the resolved run would be stiff
// (MethodChoice::quasi_static_candidate) and a probe accepts them, resolved everywhere else; and Odeint's controlled steppers retrying a trial step
// that leaves the admissible set (dynamics/odeint_retry.hpp).
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "dsdsa_error.hpp"
#include "dynamics/fast_modes.hpp"
#include "dynamics/integrate.hpp"
#include "dynamics/method_choice.hpp"
#include "dynamics/odeint_retry.hpp"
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

/// The SFU with 1 m paddles of 6 kg retrieving to 0.9 m in a minute (modes ~1e5 times the
/// orbital rate, H not conserved): a candidate for quasi-static modes.
model::SpacecraftDescription retrievingShortPaddles() {
  auto d = testing::sfu('B', 1.0);
  for (model::Appendage& a : d.appendages) {
    a.mass_kg = 6.0;
    a.length_m = 1.0;
    a.length = model::Profile::constantRate(1.0, 0.9, 0, 60);
  }
  return d;
}

// With a modal tolerance of a micrometre, the stiff retrieval's paddles are quasi-static by
// default, said so in the report (with why), and the librations are those of the fully
// resolved explicit run.
TEST(DynamicsFastModesAuto, StiffRunsGetQuasiStaticModes) {
  const model::Spacecraft sc(retrievingShortPaddles());
  model::State s0 = rest(sc);
  s0.q[1] = 1.0 * testing::kDeg;
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-11;
  opt.atol_modal_m = 1e-6;
  ASSERT_EQ(opt.fast_modes, dynamics::FastModes::Auto) << "the default";
  ASSERT_TRUE(dynamics::chooseMethod(sc, opt, s0, 2 * testing::kDeg).quasi_static_candidate);
  const std::vector<double> th = span(2 * testing::kDeg, 4);
  const dynamics::IntegrationResult automatic = dynamics::integrate(sc, s0, th, opt);
  ASSERT_FALSE(automatic.stopped) << automatic.stop_reason;
  EXPECT_EQ(automatic.quasi_static_coordinates, (std::vector<int>{3, 4}));
  EXPECT_EQ(automatic.fast_modes_report.rfind("auto (the resolved run is stiff", 0), 0u)
      << automatic.fast_modes_report;
  EXPECT_NE(automatic.fast_modes_report.find("u1_x1"), std::string::npos);
  EXPECT_EQ(automatic.method_report.find("bdf"), std::string::npos) << automatic.method_report;
  opt.method = dynamics::Method::Rkf78;
  const dynamics::IntegrationResult resolved = dynamics::integrate(sc, s0, th, opt);
  EXPECT_TRUE(resolved.fast_modes_report.empty()) << "an explicit method: resolved";
  ASSERT_EQ(resolved.samples.size(), automatic.samples.size());
  for (size_t k = 0; k < th.size(); ++k)
    EXPECT_LT(
        (resolved.samples[k].q.head(3) - automatic.samples[k].q.head(3)).cwiseAbs().maxCoeff(),
        1e-5 * s0.q[1]);
  // The probe run (three samples per period of the 1e5-per-rad paddles) included.
  EXPECT_LT(10 * automatic.rhs_evaluations, resolved.rhs_evaluations);
}

// Where the resolved run is not a candidate, Auto resolves every mode: H conserved (free paddles),
// a run that starts vibrating, a non-stiff run; and "resolved" turns it off.
TEST(DynamicsFastModesAuto, OtherRunsStayResolved) {
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-8;
  const std::vector<double> th = span(0.2 * testing::kDeg, 2);
  auto free = retrievingShortPaddles();
  for (model::Appendage& a : free.appendages) a.length = model::Profile::constant(1.0);
  const model::Spacecraft conserved(free);
  EXPECT_FALSE(dynamics::quasiStaticModes(conserved, opt, rest(conserved), th.back()));

  const model::Spacecraft retrieving(retrievingShortPaddles());
  model::State vibrating = rest(retrieving);
  vibrating.q[3] = 2e-3;  // u1_x1 [m]: followed by rkf78
  EXPECT_FALSE(dynamics::quasiStaticModes(retrieving, opt, vibrating, th.back()));
  EXPECT_TRUE(dynamics::quasiStaticModes(retrieving, opt, rest(retrieving), th.back()));
  opt.fast_modes = dynamics::FastModes::Resolved;
  EXPECT_FALSE(dynamics::quasiStaticModes(retrieving, opt, rest(retrieving), th.back()));
  opt.fast_modes = dynamics::FastModes::Auto;
  opt.method = dynamics::Method::Bdf;  // a method asked for: Auto does not second-guess it
  EXPECT_FALSE(dynamics::quasiStaticModes(retrieving, opt, rest(retrieving), th.back()));

  opt.method = dynamics::Method::Auto;
  const model::Spacecraft shuttle(testing::shuttle(20 * testing::kDeg, 0.1));
  EXPECT_FALSE(dynamics::chooseMethod(shuttle, opt, rest(shuttle), 0.4).quasi_static_candidate);
  EXPECT_FALSE(dynamics::quasiStaticModes(shuttle, opt, rest(shuttle), 0.4));
}

// x' = 1/2 - x from 1 (x = (1 + exp(-t)) / 2) is defined only for x > 0 (as M only where it
// is positive definite): a first step of 30 (to the first sample) has trial stages outside. The
// retrying controller halves the step and reaches the exact solution; Odeint's own controller gives
// up with the evaluation error.
TEST(DynamicsOdeintRetry, ATrialStepOutsideTheAdmissibleSetIsRetried) {
  namespace odeint = boost::numeric::odeint;
  using Vec = std::vector<double>;
  auto f = [](const Vec& x, Vec& dxdt, double) {
    if (x[0] <= 0.0) throw EvaluationError("outside the admissible set");
    dxdt.assign(1, 0.5 - x[0]);
  };
  const std::vector<double> times{0.0, 30.0, 31.0};
  using Rkf78 = odeint::runge_kutta_fehlberg78<Vec>;
  using Controller = odeint::controlled_runge_kutta<Rkf78>;
  dynamics::RetryOnInvalidState<Controller> retrying(Controller(
      Controller::error_checker_type(1e-12, 1e-10), Controller::step_adjuster_type(), Rkf78()));
  Vec x{1.0}, seen;
  odeint::integrate_times(retrying, f, x, times.begin(), times.end(), 100.0,
                          [&](const Vec& xs, double) { seen.push_back(xs[0]); });
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_NEAR(seen[1], 0.5 * (1.0 + std::exp(-30.0)), 1e-9);
  EXPECT_NEAR(seen[2], 0.5 * (1.0 + std::exp(-31.0)), 1e-9);

  using Dopri5 = odeint::runge_kutta_dopri5<Vec>;
  using DopriController = odeint::controlled_runge_kutta<Dopri5>;
  odeint::dense_output_runge_kutta<dynamics::RetryOnInvalidState<DopriController>> dense(
      dynamics::RetryOnInvalidState<DopriController>(
          DopriController(DopriController::error_checker_type(1e-12, 1e-10),
                          DopriController::step_adjuster_type(), Dopri5())));
  x = {1.0};
  seen.clear();
  odeint::integrate_times(dense, f, x, times.begin(), times.end(), 100.0,
                          [&](const Vec& xs, double) { seen.push_back(xs[0]); });
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_NEAR(seen[1], 0.5 * (1.0 + std::exp(-30.0)), 1e-8);

  auto plain = odeint::make_controlled(1e-12, 1e-10, Rkf78());
  x = {1.0};
  EXPECT_THROW(odeint::integrate_times(plain, f, x, times.begin(), times.end(), 100.0,
                                       [](const Vec&, double) {}),
               EvaluationError);
}

}  // namespace
}  // namespace dsdsa
