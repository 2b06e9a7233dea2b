// Butenin's approximate solution against the numerical solution of the general
// equations (dynamics::integrate, rtol 1e-10) for the eight Chapter 5 cases.
#include <gtest/gtest.h>

#include <cstdio>

#include "analysis/butenin.hpp"
#include "dynamics/integrate.hpp"

namespace {

using namespace dsdsa;
constexpr double kDeg = M_PI / 180.0;

struct Errors {
  double pitch_rad = 0, u = 0;  // max |analytical - numerical| of psi [rad] and u/l
  double pitch_slew = 0, u_slew = 0;
};

Errors measure(int k, const analysis::ButeninOptions& opt = {}, double slew_start_deg = 0) {
  const auto p = analysis::chapter5Case(k);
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
    if (s.theta <= p.dtheta_rad + slew_start_deg * kDeg)
      e.pitch_slew = std::max(e.pitch_slew, dp), e.u_slew = std::max(e.u_slew, du);
  }
  return e;
}

/// Max errors over 0..30 deg of true anomaly, measured with this code (Dopri5, rtol
/// 1e-10 reference) and given ~25 % headroom: pitch [deg], u/l. Row k-1 is Case k.
struct Tolerance {
  double pitch_deg, u;
};
// The thesis' method (eq. 5.13, hand-off by the physical state). Measured:
// pitch 0.208 0.253 0.405 0.607 0.259 0.474 0.311 0.252 deg,
// u/l 4.20e-4 1.80e-3 4.31e-4 1.37e-3 2.30e-3 4.99e-3 3.86e-3 9.71e-3.
constexpr Tolerance kThesisMethod[8] = {{0.26, 5.3e-4}, {0.32, 2.3e-3}, {0.51, 5.4e-4},
                                        {0.76, 1.7e-3}, {0.33, 2.9e-3}, {0.60, 6.3e-3},
                                        {0.39, 4.9e-3}, {0.32, 1.22e-2}};
// analysis::refinedButeninOptions(): first-order Jacobi-Anger alpha expansion, modal
// hand-off, exact rates. Measured:
// pitch 0.0202 0.0358 0.0953 0.0830 0.106 0.235 0.0800 0.621 deg,
// u/l 4.10e-4 1.82e-3 4.29e-4 1.42e-3 2.34e-3 5.14e-3 3.92e-3 1.06e-2.
constexpr Tolerance kRefined[8] = {{0.025, 5.1e-4}, {0.045, 2.3e-3}, {0.12, 5.4e-4},
                                   {0.104, 1.8e-3}, {0.13, 2.9e-3},  {0.29, 6.4e-3},
                                   {0.10, 4.9e-3},  {0.78, 1.33e-2}};

analysis::ButeninOptions refined() { return analysis::refinedButeninOptions(); }

class AnalysisButeninSolution : public ::testing::TestWithParam<int> {};

TEST_P(AnalysisButeninSolution, ThesisMethodAgreesWithNumericalSolution) {
  const int k = GetParam();
  const Errors e = measure(k);
  std::printf("Case %d (thesis method): max |d pitch| %.4f deg (slew %.4f), max |d u/l| %.2e\n", k,
              e.pitch_rad / kDeg, e.pitch_slew / kDeg, e.u);
  EXPECT_LT(e.pitch_rad / kDeg, kThesisMethod[k - 1].pitch_deg);
  EXPECT_LT(e.u, kThesisMethod[k - 1].u);
}

TEST_P(AnalysisButeninSolution, RefinedMethodAgreesWithNumericalSolution) {
  const int k = GetParam();
  const Errors e = measure(k, refined());
  std::printf("Case %d (refined): max |d pitch| %.4f deg (slew %.4f), max |d u/l| %.2e\n", k,
              e.pitch_rad / kDeg, e.pitch_slew / kDeg, e.u);
  EXPECT_LT(e.pitch_rad / kDeg, kRefined[k - 1].pitch_deg);
  EXPECT_LT(e.u, kRefined[k - 1].u);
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
  std::printf("Case 6, slew from 8 deg (refined): %.4f deg, %.2e\n", refined_e.pitch_rad / kDeg,
              refined_e.u);
  EXPECT_LT(refined_e.pitch_rad / kDeg, 0.34);  // measured 0.27
  EXPECT_LT(refined_e.u, 6.3e-3);               // measured 5.0e-3
  // The physical-state hand-off (thesis) puts the change of the vibration mode's pitch
  // share a_v (averaged over the slew vs. at alpha0) into the pitch mode: measured 2.7 deg.
  const Errors thesis_e = measure(6, {}, 8.0);
  std::printf("Case 6, slew from 8 deg (thesis method): %.4f deg, %.2e\n",
              thesis_e.pitch_rad / kDeg, thesis_e.u);
  EXPECT_GT(thesis_e.pitch_rad, 5 * refined_e.pitch_rad);
}

TEST(AnalysisButeninSolutionTrend, VariationOfParametersImprovesTheVibration) {
  // The averaged amplitude and phase rates (5.25) against the linear solution alone.
  for (int k : {1, 3, 8}) {
    analysis::ButeninOptions lin;
    lin.vary_parameters = false;
    EXPECT_LT(measure(k).u, 0.8 * measure(k, lin).u) << "Case " << k;
  }
}

}  // namespace
