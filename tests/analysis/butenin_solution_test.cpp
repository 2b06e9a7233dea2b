// Butenin's approximate solution against the numerical solution of the general
// equations (dynamics::integrate, rtol 1e-10) for the eight Chapter 5 cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "analysis/butenin.hpp"
#include "dynamics/integrate.hpp"

namespace {

using namespace dsdsa;
constexpr double kDeg = M_PI / 180.0;

struct Errors {
  double pitch_rad = 0, u = 0;  // max |analytical - numerical| of psi [rad] and u1_x1 / l
  double pitch_slew = 0, u_slew = 0;
  double pitch_peak_rad = 0, u_peak = 0;  // max |numerical| of psi [rad] and u1_x1 / l
};

/// Case k with its slew and initial disturbances (psi(0), u(0)) scaled by `scale`, the
/// initial deflection by `u0_scale` besides.
Errors measure(int k, const analysis::ButeninOptions& opt = {}, double slew_start_deg = 0,
               double scale = 1.0, double u0_scale = 1.0) {
  auto p = analysis::chapter5Case(k);
  p.dalpha_rad *= scale;
  p.psi0_rad *= scale;
  p.u0 *= scale * u0_scale;
  model::SpacecraftDescription d = analysis::planarSlewDescription(p);
  d.appendages[0].slew[1].profile.start_s = slew_start_deg * kDeg / (2 * M_PI / d.orbit.period_s);
  const model::Spacecraft sc(d);
  const model::State s0 = analysis::planarSlewInitialState(sc, p);
  const analysis::ButeninSolution sol(sc, s0, opt);
  std::vector<double> th;
  for (int i = 0; i <= 300; ++i) th.push_back(i * 0.1 * kDeg);
  const auto r = dynamics::integrate(sc, s0, th, {1e-10, 1e-12, dynamics::Method::Dopri5, 0});
  EXPECT_FALSE(r.stopped);
  Errors e;
  const double l = sol.problem().l;
  for (const auto& s : r.samples) {
    const Eigen::Vector4d x = sol.state(s.theta);
    const double dp = std::abs(x[0] - s.q[2]), du = std::abs(x[1] - s.q[3]) / l;
    e.pitch_rad = std::max(e.pitch_rad, dp);
    e.u = std::max(e.u, du);
    e.pitch_peak_rad = std::max(e.pitch_peak_rad, std::abs(s.q[2]));
    e.u_peak = std::max(e.u_peak, std::abs(s.q[3]) / l);
    if (s.theta <= p.dtheta_rad + slew_start_deg * kDeg)
      e.pitch_slew = std::max(e.pitch_slew, dp), e.u_slew = std::max(e.u_slew, du);
  }
  return e;
}

// The bounds are the orders of the terms the method neglects, not measured values. Butenin's
// method (thesis Sections 5.2-5.3) replaces the exact planar equations by a linear system
// with constant coefficients (the averages over the slew of sin alpha, cos alpha, sin 2 alpha,
// cos 2 alpha, eq. 5.8, 5.10-5.11) plus forcing, and solves that to first order with slowly
// varying amplitudes and phases. Relative to the response, each neglected term is at most
// one of the expansion's small parameters:
// - the coefficients vary over the slew by |sin(alpha) - avg| <= Dalpha [rad]: the largest
//   of them, so max |error of psi| <= Dalpha max |psi|, either method;
// - eq. (5.13) drops the profile's sinusoid b sin(2 pi theta / Dtheta), b = Dalpha / (2 pi),
//   from alpha in the forcing's geometric factors: the first neglected term of the forcing.
//   The vibration is forced by the slew directly and, as the thesis says even of Case 8
//   (Section 5.4), "continues to be predicted accurately": max |error of u| <= b max |u|.
// The response is the numerical solution's own max |psi| and max |u/l| over the window.
void expectWithinTheNeglectedOrder(int k, const Errors& e) {
  const double dalpha = analysis::chapter5Case(k).dalpha_rad, b = dalpha / (2 * M_PI);
  EXPECT_LT(e.pitch_rad, dalpha * e.pitch_peak_rad)
      << "Case " << k << ": max |d pitch| " << e.pitch_rad / kDeg << " deg of a response of "
      << e.pitch_peak_rad / kDeg << " deg";
  EXPECT_LT(e.u, b * e.u_peak) << "Case " << k << ": max |d u/l| " << e.u << " of " << e.u_peak;
}

analysis::ButeninOptions refined() { return analysis::refinedButeninOptions(); }
analysis::ButeninOptions literal() { return analysis::literalButeninOptions(); }

class AnalysisButeninSolution : public ::testing::TestWithParam<int> {};

TEST_P(AnalysisButeninSolution, ThesisMethodAgreesWithNumericalSolution) {
  // The thesis' Sections 5.2-5.3 read literally (eq. 5.13, hand-off by the physical state).
  expectWithinTheNeglectedOrder(GetParam(), measure(GetParam(), literal()));
}

TEST_P(AnalysisButeninSolution, RefinedMethodAgreesWithNumericalSolution) {
  // The default (analysis::refinedButeninOptions()): first-order Jacobi-Anger alpha
  // expansion, modal hand-off, exact rates.
  expectWithinTheNeglectedOrder(GetParam(), measure(GetParam(), refined()));
}

INSTANTIATE_TEST_SUITE_P(Chapter5, AnalysisButeninSolution, ::testing::Range(1, 9));

TEST(AnalysisButeninSolutionTrend, CaseEightPitchDiscrepancyGrowsWithTime) {
  // Thesis Section 5.4: Cases 1-7 virtually coincide; in Case 8 (fast slew, low stiffness:
  // the slew's forcing at 2 pi/Dtheta - Dalpha/Dtheta = 66 per rad sits on the vibration
  // frequency) a small pitch discrepancy appears and grows with time.
  const Errors e8 = measure(8, refined());
  for (int k = 1; k <= 7; ++k)
    EXPECT_LT(measure(k, refined()).pitch_rad, e8.pitch_rad) << "Case " << k;
  EXPECT_GT(e8.pitch_rad, 3 * e8.pitch_slew);
}

TEST(AnalysisButeninSolutionTrend, SlewStartingLaterHasAFreePhaseBefore) {
  // Case 6 (beam at 60 deg, deflected) with the slew from theta = 8 deg: three phases,
  // the free one before the slew continued into the slew while the beam vibrates.
  const Errors refined_e = measure(6, refined(), 8.0);
  expectWithinTheNeglectedOrder(6, refined_e);
  // The physical-state hand-off (thesis) puts the change of the vibration mode's pitch
  // share a_v (averaged over the slew vs. at alpha0) into the pitch mode: measured 2.7 deg.
  const Errors thesis_e = measure(6, literal(), 8.0);
  EXPECT_GT(thesis_e.pitch_rad, 5 * refined_e.pitch_rad);
}

TEST(AnalysisButeninSolutionTrend, VariationOfParametersImprovesTheVibration) {
  // The averaged amplitude and phase rates (5.25) against the linear solution alone, in
  // the literal variant. Their gain in the vibration grows with its amplitude (the
  // amplitude-dependent frequency shift): Case 8 is held to the 20 % gain with the tip
  // deflected to U(0) = 0.2 (u1_x1(0) = 0.1 l, the test's case before issue 15 read the
  // thesis' U(0) = 0.1 as u1_x1(0) = 0.05 l); at the file's U(0) = 0.1 only to a gain.
  analysis::ButeninOptions lin = literal();
  lin.vary_parameters = false;
  for (int k : {1, 3}) EXPECT_LT(measure(k, literal()).u, 0.8 * measure(k, lin).u) << "Case " << k;
  EXPECT_LT(measure(8, literal(), 0, 1.0, 2.0).u, 0.8 * measure(8, lin, 0, 1.0, 2.0).u);
  EXPECT_LT(measure(8, literal()).u, measure(8, lin).u);
}

}  // namespace
