// SUNDIALS behind dynamics::integrate: CVODE BDF on stiff runs, ARKODE Fehlberg 7(8) with
// dense output, and Method::Auto's choice between them and Odeint.
#include "dynamics/method_choice.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/integrate.hpp"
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

model::SpacecraftDescription sfuShortPaddles() {
  auto d = testing::sfu('B', 1.0);
  for (model::Appendage& a : d.appendages) {
    a.mass_kg = 6.0;
    a.length_m = 1.0;
  }
  return d;
}

// ARKODE's Fehlberg 7(8), samples from its interpolant, follows the Shuttle's deploying beam
// (vibration included, a break point at the end of the deployment, e = 0.1) as dopri5 does.
TEST(DynamicsSundials, Erk8AgreesWithDopri5OnANonStiffRun) {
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
  opt.method = dynamics::Method::Erk8;
  const dynamics::IntegrationResult erk = dynamics::integrate(sc, s0, th, opt);
  ASSERT_FALSE(erk.stopped) << erk.stop_reason;
  ASSERT_EQ(erk.samples.size(), th.size());
  for (size_t k = 0; k < th.size(); ++k) EXPECT_EQ(erk.samples[k].theta, th[k]);
  EXPECT_LT(maxAngleDifference(dopri, erk), 1e-8);
  double du = 0.0;
  for (size_t k = 0; k < th.size(); ++k)
    du =
        std::max(du, (dopri.samples[k].q.tail(4) - erk.samples[k].q.tail(4)).cwiseAbs().maxCoeff());
  EXPECT_LT(du, 1e-7 * s0.q[3]) << "modal coordinates [m]";
}

// CVODE BDF on the SFU's 1 m paddles (modes ~1e5 times the orbital rate): the librations
// of the explicit run that follows every cycle, with a small fraction of the evaluations.
TEST(DynamicsSundials, BdfFollowsTheLibrationsOfAStiffSpacecraft) {
  const model::Spacecraft sc(sfuShortPaddles());
  model::State s0 = rest(sc);
  s0.q[1] = 1.0 * testing::kDeg;
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-11;
  opt.method = dynamics::Method::Rkf78;
  const std::vector<double> th = span(2 * testing::kDeg, 4);
  const dynamics::IntegrationResult explicit_run = dynamics::integrate(sc, s0, th, opt);
  opt.method = dynamics::Method::Bdf;
  const dynamics::IntegrationResult stiff_run = dynamics::integrate(sc, s0, th, opt);
  ASSERT_FALSE(stiff_run.stopped) << stiff_run.stop_reason;
  EXPECT_LT(maxAngleDifference(explicit_run, stiff_run), 1e-5 * s0.q[1]);
  EXPECT_LT(20 * stiff_run.rhs_evaluations, explicit_run.rhs_evaluations)
      << "stiff " << stiff_run.rhs_evaluations << ", explicit " << explicit_run.rhs_evaluations;
}

// Auto never picks BDF: the stiff paddles under a prescribed motion (H not conserved) get
// CVODE Adams at rtol / 100, which follows their vibration, and are candidates for the
// quasi-static treatment; a run that starts vibrating gets Odeint's rkf78 (a one-step method),
// stiff or not; a stiff run whose Jacobi integral is conserved dopri5; a rigid body Adams.
// The reason names the numbers.
TEST(DynamicsSundials, AutoPicksByStiffnessConservationAndVibration) {
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-7;
  ASSERT_EQ(dynamics::modalTolerance(opt), opt.atol) << "the modal tolerance is atol by default";
  auto retrieval = sfuShortPaddles();
  for (model::Appendage& a : retrieval.appendages)
    a.length = model::Profile::constantRate(1.0, 0.9, 0, 60);
  const model::Spacecraft retrieving(retrieval);
  const dynamics::MethodChoice stiff =
      dynamics::chooseMethod(retrieving, opt, rest(retrieving), 1.0);
  EXPECT_EQ(stiff.method, dynamics::Method::Adams) << stiff.reason;
  EXPECT_EQ(stiff.rtol_factor, 1e-2);
  EXPECT_TRUE(stiff.quasi_static_candidate);
  EXPECT_GT(stiff.max_modal_rate_per_rad, 1e4);
  EXPECT_NE(stiff.reason.find("stiff, its vibration followed"), std::string::npos);

  model::State vibrating = rest(retrieving);
  vibrating.q[3] = 900 * opt.atol;  // u1_x1 [m], 900 modal tolerances
  const dynamics::MethodChoice small = dynamics::chooseMethod(retrieving, opt, vibrating, 1.0);
  EXPECT_EQ(small.method, dynamics::Method::Adams) << small.reason;
  EXPECT_TRUE(small.quasi_static_candidate);
  vibrating.q[3] = 2000 * opt.atol;
  const dynamics::MethodChoice followed = dynamics::chooseMethod(retrieving, opt, vibrating, 1.0);
  EXPECT_EQ(followed.method, dynamics::Method::Rkf78) << followed.reason;
  EXPECT_FALSE(followed.quasi_static_candidate);
  EXPECT_NE(followed.reason.find("initial vibration"), std::string::npos);
  // The same vibration is below a modal tolerance given on its own.
  opt.atol_modal_m = 1e-6;
  EXPECT_EQ(dynamics::chooseMethod(retrieving, opt, vibrating, 1.0).method,
            dynamics::Method::Adams);
  opt.atol_modal_m = 0.0;

  const model::Spacecraft free_paddles(sfuShortPaddles());
  const dynamics::MethodChoice conserved =
      dynamics::chooseMethod(free_paddles, opt, rest(free_paddles), 1.0);
  EXPECT_EQ(conserved.method, dynamics::Method::Dopri5) << conserved.reason;
  EXPECT_FALSE(conserved.quasi_static_candidate);
  EXPECT_NE(conserved.reason.find("Jacobi"), std::string::npos);

  const model::Spacecraft rigid(testing::rigidBody(300, 500, 700));
  const dynamics::MethodChoice r = dynamics::chooseMethod(rigid, opt, rest(rigid), 1.0);
  EXPECT_EQ(r.method, dynamics::Method::Adams);
  EXPECT_EQ(r.rtol_factor, 1e-2);
  EXPECT_EQ(r.max_modal_rate_per_rad, 0.0);
  EXPECT_FALSE(r.quasi_static_candidate);
}

// The default options (Auto) report what they chose.
TEST(DynamicsSundials, AutoReportsItsChoice) {
  const model::Spacecraft sc(testing::rigidBody(300, 500, 700, 0.1));
  model::State s0 = rest(sc);
  s0.q[2] = 0.1;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, span(1.0, 4), {});
  EXPECT_EQ(r.method_report.rfind("auto -> adams", 0), 0u) << r.method_report;
}

// A beam rigid in bending with one fast torsion mode (docs/model.md section 2.5): its shaft
// frequency (pi / 2l) sqrt(GJ / I_p) is in the stiffness test, so the run counts as stiff.
TEST(DynamicsSundials, AFastTorsionModeAloneMakesARunStiff) {
  model::SpacecraftDescription d = testing::rigidBody(300, 500, 700, 0.1);
  model::Appendage a;
  a.name = "shaft";
  a.mass_kg = 2.0;
  a.length_m = 2.0;
  a.hinge_body_m = {0.5, 0, 0};
  a.length = model::Profile::constant(2.0);
  a.torsion_modes = 1;
  a.gj_nm2 = 500.0;
  a.polar_inertia_kgm = 0.01;
  d.appendages.push_back(a);
  const model::Spacecraft sc(d);
  ASSERT_EQ(sc.layout().appendages[0].modal_count, 0);
  const int t1 = sc.layout().appendages[0].torsion_offset;
  const double w1 = M_PI / (2 * 2.0) * std::sqrt(500.0 / 0.01);  // 176 rad/s
  // The slowest orbital rate over a whole orbit: at apoapsis, nu = (1 - e)^2 / (1 - e^2)^1.5.
  const double nu_min = std::pow(1 - 0.1, 2) / std::pow(1 - 0.1 * 0.1, 1.5);
  const Eigen::VectorXd rates = dynamics::modalRatesPerRad(sc, 0.0, 2 * M_PI);
  EXPECT_NEAR(rates[t1], w1 / (sc.meanMotion() * nu_min), 1e-9 * rates[t1]);
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-7;
  const dynamics::MethodChoice c = dynamics::chooseMethod(sc, opt, rest(sc), 2 * M_PI);
  EXPECT_NE(c.reason.find("stiff"), std::string::npos) << c.reason;
  EXPECT_DOUBLE_EQ(c.max_modal_rate_per_rad, rates[t1]);
  // Without the torsion mode the beam is rigid: no modes.
  d.appendages[0].torsion_modes = 0;
  const model::Spacecraft rigid(d);
  EXPECT_EQ(dynamics::chooseMethod(rigid, opt, rest(rigid), 2 * M_PI).max_modal_rate_per_rad, 0.0);
}

}  // namespace
}  // namespace dsdsa
