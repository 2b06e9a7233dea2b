// The standard form against the solutions printed in the thesis (Figures 5-2 to 5-5):
// the forced terms, the offsets and the free terms, to the printed 4 decimals.
#include <gtest/gtest.h>

#include "analysis/butenin.hpp"

namespace {

using namespace dsdsa;

/// The thesis prints 4 decimals; half a unit of the last one plus our 0.3 % smaller
/// vibration frequency's effect on the small forced terms near it.
constexpr double kPrinted = 1.2e-4;

/// Forced pitch amplitude at (frequency, phase) (sums components that match).
double forcedPsi(const analysis::StandardForm& sf, double w, double g) {
  double a = 0;
  bool found = false;
  for (const auto& c : sf.forcing)
    if (std::abs(c.frequency - w) < 1e-9 && std::abs(c.phase - g) < 1e-3) a += c.psi, found = true;
  EXPECT_TRUE(found) << "no forcing component at w = " << w << ", phase " << g;
  return a;
}

/// Case k (U(0) = 2 u1_x1(0) / l replaced by U0 if >= 0) by the literal variant (eq. 5.13,
/// physical-state hand-off: the thesis' printed terms during the slew) or the default.
analysis::ButeninSolution solve(int k, double U0 = -1, bool literal = true) {
  auto p = analysis::chapter5Case(k);
  if (U0 >= 0) p.u0 = U0;
  const model::Spacecraft sc(analysis::planarSlewDescription(p));
  return analysis::ButeninSolution(
      sc, analysis::planarSlewInitialState(sc, p),
      literal ? analysis::literalButeninOptions() : analysis::refinedButeninOptions());
}

TEST(AnalysisButeninThesis, Case1PrintedForcedTermsAndOffsets) {
  // Figure 5-2: psi = (..) sin(1.4669 theta + 2.9826) ... - 0.1138 sin(3.0006 theta)
  // + 0.0175 sin(3.0006 theta - 0.0823) + 0.0109 sin(36.0068 theta) + 0.0036 sin(6.0011 theta
  // - 0.0823) + 0.0015 sin(33.0062 theta) + 0.0015 sin(39.0074 theta) - 0.0084; after the
  // slew psi = -0.0798 + 0.0190 sin(1.4431 theta + ...). (The thesis' 3.0006 = 3 and
  // 36.0068 = 36 in its degree conversion.)
  const auto s = solve(1);
  const auto& slew = s.phases().front().sf;
  const double g = 2 * slew.psi0;
  EXPECT_NEAR(g, -0.0823, 1e-4);
  EXPECT_NEAR(forcedPsi(slew, 3, 0), -0.1138, kPrinted);
  EXPECT_NEAR(forcedPsi(slew, 3, g), 0.0175, kPrinted);
  EXPECT_NEAR(forcedPsi(slew, 36, 0), 0.0109, kPrinted);
  EXPECT_NEAR(forcedPsi(slew, 6, g), 0.0036, kPrinted);
  EXPECT_NEAR(forcedPsi(slew, 33, 0), 0.0015, kPrinted);
  EXPECT_NEAR(forcedPsi(slew, 39, 0), 0.0015, kPrinted);
  EXPECT_NEAR(slew.psi0 + forcedPsi(slew, 0, M_PI / 2), -0.0084, kPrinted);
  EXPECT_NEAR(s.phases().front().pitch.amplitude_begin, 0.0639, 3e-4);
  EXPECT_NEAR(s.phases().front().pitch.phase_begin, 2.9826, 1e-3);
  const auto& post = s.phases().back();
  EXPECT_NEAR(post.sf.psi0, -0.0798, kPrinted);
  EXPECT_NEAR(post.pitch.omega + post.pitch.phase_rate, 1.4431, 2e-4);
}

TEST(AnalysisButeninThesis, Case3PrintedForcedTermsAndOffsets) {
  // Figure 5-4: -0.0029 + ... - 0.0558 sin(5.998 theta) + 0.0057 sin(71.97 theta)
  // + 0.0011 sin(65.97 theta) + 0.0011 sin(77.97 theta) + 0.0025 sin(5.998 theta - 0.0471)
  // + 0.0004 sin(12.00 theta - 0.0471); after: -0.0453 + 0.0131 sin(1.438 theta + ...).
  const auto s = solve(3);
  const auto& slew = s.phases().front().sf;
  const double g = 2 * slew.psi0;
  EXPECT_NEAR(g, -0.0471, 1e-4);
  EXPECT_NEAR(forcedPsi(slew, 6, 0), -0.0558, kPrinted);
  EXPECT_NEAR(forcedPsi(slew, 72, 0), 0.0057, kPrinted);
  EXPECT_NEAR(forcedPsi(slew, 66, 0), 0.0011, kPrinted);
  EXPECT_NEAR(forcedPsi(slew, 78, 0), 0.0011, kPrinted);
  EXPECT_NEAR(forcedPsi(slew, 6, g), 0.0025, kPrinted);
  EXPECT_NEAR(forcedPsi(slew, 12, g), 0.0004, kPrinted);
  EXPECT_NEAR(slew.psi0 + forcedPsi(slew, 0, M_PI / 2), -0.0029, kPrinted);
  const auto& post = s.phases().back();
  EXPECT_NEAR(post.sf.psi0, -0.0453, kPrinted);
  EXPECT_NEAR(post.pitch.omega + post.pitch.phase_rate, 1.438, 5e-4);
}

TEST(AnalysisButeninThesis, PrintedInitialDeflectionIsTheTipDeflectionOverTheLength) {
  // Figure 5-3 (Case 2, u(0) = 0.1): psi = ... + (0.0037 theta + 0.1375) sin(1.5397 theta
  // + 2.0548) - 0.0995 (0.0007 theta + 0.1023) sin(66.0254 theta + 1.3585). The pitch
  // terms (physical: radians) are reproduced when the thesis' u(0) = 0.1 is read as
  // U(0) = 2 u1_x1(0) / l = 0.1 (chapter5Case, the data files), not with the prose's
  // U = u1_x1 / l (lines 2270-2272), i.e. 2 u1_x1(0) / l = 0.2.
  const double thesis_Ap = 0.1375, thesis_vib = -0.0995 * 0.1023;
  const auto tip = solve(2).phases().front();
  EXPECT_NEAR(tip.pitch.amplitude_begin, thesis_Ap, 3e-3);
  EXPECT_NEAR(tip.pitch.phase_begin, 2.0548, 0.03);
  EXPECT_NEAR(tip.vibration.shape * tip.vibration.amplitude_begin, -std::abs(thesis_vib), 3e-4);
  const auto half = solve(2, 0.2).phases().front();
  EXPECT_GT(std::abs(half.pitch.amplitude_begin - thesis_Ap), 5e-3);
  EXPECT_GT(std::abs(half.vibration.shape * half.vibration.amplitude_begin + std::abs(thesis_vib)),
            5e-3);
}

TEST(AnalysisButeninThesis, DefaultReproducesThePrintedSolutionAfterTheSlew) {
  // Lines 2619-2621, 2657-2658, 2666, 2735-2736: after the slew psi = psi0 + A sin(w theta +
  // g) - ..., U = ... + A_U sin(...). The default variant (docs/butenin.md "Which variant is
  // the default") gives the pitch amplitudes within the fidelity table's 5 % (measured 0.5 %,
  // 0.2 %, 1.5 %, 0.4 %) and the frequency to the printed digits; the literal variant's
  // physical-state hand-off at the end of the slew does not (measured +16 % and +50 % in
  // Cases 1 and 3: it hands the 3 % change of a_v times the vibration's share of psi' and
  // the error of eq. 5.13 over the slew to the slow pitch mode).
  const struct {
    int k;
    double A, w, U;  // thesis: pitch amplitude [rad], frequency, U amplitude (0: not printed)
  } printed[] = {{1, 0.0190, 1.4431, 0},
                 {2, 0.1257, 1.4376, 0.0821},
                 {3, 0.0131, 1.4388, 0},
                 {4, 0.1157, 1.4332, 0.0783}};
  for (const auto& t : printed) {
    const auto s = solve(t.k, -1, false);
    const auto& post = s.phases().back();
    EXPECT_NEAR(post.pitch.amplitude_begin, t.A, 0.05 * t.A) << "Case " << t.k;
    EXPECT_NEAR(post.pitch.omega + post.pitch.phase_rate, t.w, 1e-3) << "Case " << t.k;
    if (t.U > 0) {
      EXPECT_NEAR(2 * post.vibration.amplitude_begin / s.problem().l, t.U, 0.05 * t.U)
          << "Case " << t.k;
    }
  }
  for (int k : {1, 3}) {
    const double A = solve(k).phases().back().pitch.amplitude_begin;
    EXPECT_GT(std::abs(A - printed[k - 1].A), 0.1 * printed[k - 1].A) << "Case " << k;
  }
}

}  // namespace

namespace {

TEST(AnalysisButeninThesisComments, PitchHardlyMovesTheBeamWhileTheBeamModulatesPitch) {
  // Thesis Section 5.4: "pitch motion has very little effect on the appendage vibration;
  // the appendage vibration significantly modulates the pitch response at the appendage
  // frequency". In mode shapes: u/l per rad of the pitch mode (measured 1.2e-5 to 6.8e-4)
  // against rad of pitch per u/l of the vibration mode (0.105 to 0.40).
  for (int k = 1; k <= 8; ++k) {
    const auto s = solve(k);
    const double l = s.problem().l;
    for (const auto& ph : s.phases()) {
      EXPECT_LT(std::abs(ph.pitch.shape / l), 1e-3) << "Case " << k;
      EXPECT_GT(std::abs(ph.vibration.shape * l), 0.05) << "Case " << k;
    }
  }
}

}  // namespace
