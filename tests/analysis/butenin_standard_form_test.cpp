// The standard form (5.9) against the general equations: its linear frequencies against
// analysis::linearize + linearEigenvalues about the same configuration, its forcing
// against the exact equations, and the refusal of anything outside the planar class.
#include <gtest/gtest.h>

#include <algorithm>

#include "analysis/butenin.hpp"
#include "analysis/linearize.hpp"
#include "dsdsa_error.hpp"

namespace {

using namespace dsdsa;
using analysis::PlanarSlew;
constexpr double kDeg = M_PI / 180.0;

/// linearize() takes central differences with h = 1e-6: truncation ~h^2, round-off
/// ~1e-16 / h relative to f, so eigenvalues agree to ~1e-8 relative.
constexpr double kFiniteDifferenceRel = 1e-7;

/// Sorted positive imaginary parts of the eigenvalues of the (pitch, u) block.
std::vector<double> planarFrequencies(const analysis::Linearization& lin, const PlanarSlew& ps,
                                      bool with_G) {
  const int i[2] = {ps.pitch_index, ps.u_index};
  analysis::Linearization b;
  b.M.resize(2, 2), b.G.resize(2, 2), b.K.resize(2, 2);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) {
      b.M(r, c) = lin.M(i[r], i[c]);
      b.K(r, c) = lin.K(i[r], i[c]);
      b.G(r, c) = with_G ? lin.G(i[r], i[c]) : 0.0;
    }
  std::vector<double> w;
  const Eigen::VectorXcd ev = analysis::linearEigenvalues(b);
  for (Eigen::Index k = 0; k < ev.size(); ++k)
    if (ev[k].imag() > 0) w.push_back(ev[k].imag());
  std::sort(w.begin(), w.end());
  return w;
}

class AnalysisButeninStandardForm : public ::testing::TestWithParam<int> {};

TEST_P(AnalysisButeninStandardForm, FrequenciesAfterTheSlewAreTheLinearizedOnes) {
  const auto p = analysis::chapter5Case(GetParam());
  const model::Spacecraft sc(analysis::planarSlewDescription(p));
  const PlanarSlew ps(sc);
  const double after = ps.slew_begin + ps.slew_duration;
  const analysis::StandardForm sf = analysis::standardForm(ps, after, INFINITY, false);
  // Same configuration: slew over, psi = psi0, u = 0, at rest in the orbital frame.
  model::State s;
  s.theta = after + 1 * kDeg;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  s.q[ps.pitch_index] = sf.psi0;
  const analysis::Linearization lin = analysis::linearize(sc, s);
  // The standard form's constant matrices are the general M and K there.
  const int i[2] = {ps.pitch_index, ps.u_index};
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(sf.C_inertia(r, c), lin.M(i[r], i[c]), 1e-12);
      EXPECT_NEAR(sf.C_stiffness(r, c), lin.K(i[r], i[c]),
                  kFiniteDifferenceRel * std::abs(lin.K(1, 1)) + 1e-9);
    }
  const analysis::ButeninSolution sol(sc, analysis::planarSlewInitialState(sc, p));
  const analysis::PhaseSolution& post = sol.phases().back();
  const std::vector<double> w = planarFrequencies(lin, ps, false);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(post.pitch.omega, w[0], kFiniteDifferenceRel * w[0]);
  EXPECT_NEAR(post.vibration.omega, w[1], kFiniteDifferenceRel * w[1]);
  // The standard form (5.9) leaves out the gyroscopic coupling 2 m1 mu L a1 sin(alpha)
  // (psi' in the u equation, u' in the pitch equation; it goes into f, g). Measured: it
  // shifts the frequencies by 0.6e-6 (Cases 3, 4) to 9.7e-6 (Case 6, alpha_f = 90 deg)
  // relative; bound 2e-5.
  const std::vector<double> wg = planarFrequencies(lin, ps, true);
  EXPECT_NEAR(post.pitch.omega, wg[0], 2e-5 * wg[0]);
  EXPECT_NEAR(post.vibration.omega, wg[1], 2e-5 * wg[1]);
  // After the slew the system is conservative: the averaged amplitude rates vanish
  // (thesis, after eq. 5.27), to the quadrature of the averages.
  EXPECT_NEAR(post.pitch.amplitude_rate, 0.0, 1e-12);
  EXPECT_NEAR(post.vibration.amplitude_rate, 0.0, 1e-12);
}

TEST_P(AnalysisButeninStandardForm, ForcingIsTheExactEquationsAtTheOffsetForALinearSlew) {
  // With the profile's secular part only (eq. 5.13 exact when alpha is linear in theta),
  // forcing = -E(psi0, u = 0, rates 0) up to the alpha approximation; with the
  // Jacobi-Anger expansion to order 8 it is exact to ~J_9(b) ~ 1e-20.
  const auto p = analysis::chapter5Case(GetParam());
  const model::Spacecraft sc(analysis::planarSlewDescription(p));
  const PlanarSlew ps(sc);
  analysis::ButeninOptions opt;
  opt.alpha_expansion_order = 8;
  const analysis::StandardForm sf =
      analysis::standardForm(ps, ps.slew_begin, ps.slew_begin + ps.slew_duration, true, opt);
  double worst = 0, scale = 0;
  for (int k = 0; k <= 20; ++k) {
    const double th = ps.slew_begin + ps.slew_duration * k / 20.0;
    const Eigen::Vector2d F = sf.forcingAt(th);
    const Eigen::Vector2d E = ps.residual(ps.alpha(th), {sf.psi0, 0}, {0, 0}, {0, 0});
    worst = std::max(worst, (F + E).cwiseAbs().maxCoeff());
    scale = std::max(scale, F.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(scale, 1e-3);  // the slew does force the system
  EXPECT_LT(worst, 1e-12 * std::max(1.0, scale));
  // Thesis eq. (5.13) (order 0): the error is that of sin(alpha) ~ sin(alpha0 + s theta),
  // at most Dalpha/(2 pi) in the angle. Measured 0.8 % (Case 5) to 3.5 % (Case 6) of the
  // largest forcing over the slew; bound 5 %.
  const analysis::StandardForm sf0 = analysis::standardForm(
      ps, ps.slew_begin, ps.slew_begin + ps.slew_duration, true, analysis::literalButeninOptions());
  double worst0 = 0;
  for (int k = 0; k <= 20; ++k) {
    const double th = ps.slew_begin + ps.slew_duration * k / 20.0;
    const Eigen::Vector2d E = ps.residual(ps.alpha(th), {sf0.psi0, 0}, {0, 0}, {0, 0});
    worst0 = std::max(worst0, (sf0.forcingAt(th) + E).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(worst0, 1e-6);
  EXPECT_LT(worst0, 0.05 * scale);
}

TEST_P(AnalysisButeninStandardForm, OffsetZeroesTheAveragedGravitationalMoment) {
  const auto p = analysis::chapter5Case(GetParam());
  const model::Spacecraft sc(analysis::planarSlewDescription(p));
  const PlanarSlew ps(sc);
  const analysis::StandardForm sf =
      analysis::standardForm(ps, ps.slew_begin, ps.slew_begin + ps.slew_duration, true);
  EXPECT_NEAR(ps.averagedPitchMoment(sf.psi0, sf.avg_sin, sf.avg_cos, sf.avg_sin2, sf.avg_cos2),
              0.0, 1e-14);
  // After the slew (5.8 with alpha_f) psi0 is the rigid-beam equilibrium: the general
  // model's pitch force vanishes there with the beam undeformed.
  const analysis::StandardForm post =
      analysis::standardForm(ps, ps.slew_begin + ps.slew_duration, INFINITY, false);
  model::State s;
  s.theta = ps.slew_begin + ps.slew_duration + 1 * kDeg;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  s.q[ps.pitch_index] = post.psi0;
  EXPECT_NEAR(dynamics::equationsOfMotion(sc, s).f[ps.pitch_index], 0.0, 1e-13);
  EXPECT_LT(post.psi0, 0.0);  // positive slew: the beam turns toward +y0, pitch goes negative
}

INSTANTIATE_TEST_SUITE_P(Chapter5, AnalysisButeninStandardForm, ::testing::Range(1, 9));

// ---- refusal of anything that is not the planar single-beam slew -------------------

model::SpacecraftDescription base() {
  return analysis::planarSlewDescription(analysis::chapter5Case(1));
}

void expectRefused(const model::SpacecraftDescription& d, const std::string& words) {
  try {
    const model::Spacecraft sc(d);
    const PlanarSlew ps(sc);
    ADD_FAILURE() << "accepted; expected a refusal mentioning '" << words << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(AnalysisButeninValidation, AcceptsTheChapter5Cases) {
  for (int k = 1; k <= 8; ++k)
    EXPECT_NO_THROW(
        PlanarSlew(model::Spacecraft(analysis::planarSlewDescription(analysis::chapter5Case(k)))));
  EXPECT_THROW(analysis::chapter5Case(9), InputError);
}

TEST(AnalysisButeninValidation, RefusesOtherConfigurations) {
  auto d = base();
  d.appendages.push_back(d.appendages[0]);
  d.appendages[1].hinge_body_m = {-1, 0, 0};
  expectRefused(d, "2 appendages");
  d = base();
  d.orbit.eccentricity = 0.1;
  expectRefused(d, "circular");
  d = base();
  d.appendages[0].slew[0].mode = model::AxisMode::Prescribed;
  d.appendages[0].slew[0].profile = model::Profile::sinusoidal(0, 0.5, 0, 100);
  expectRefused(d, "out of the orbit plane");
  d = base();
  d.appendages[0].slew[1].mode = model::AxisMode::Free;
  expectRefused(d, "free");
  d = base();
  d.appendages[0].slew[1].profile = model::Profile::constantRate(0, 0.5, 0, 100);
  expectRefused(d, "sinusoidal");
  d = base();
  d.appendages[0].modes_y = 1;
  expectRefused(d, "one in-plane mode");
  d = base();
  d.appendages[0].modes_x = 2;
  expectRefused(d, "one in-plane mode");
  d = base();
  d.appendages[0].hinge_body_m = {1, 0.5, 0};
  expectRefused(d, "hinge");
  d = base();
  d.appendages[0].nominal_orientation = Eigen::Matrix3d::Identity();  // beam along z0
  expectRefused(d, "beam frame");
  d = base();
  d.appendages[0].length = model::Profile::constantRate(1, 3, 0, 100);
  expectRefused(d, "deploy");
  d = base();
  d.gravity_gradient = false;
  expectRefused(d, "gravity");
  d = base();
  d.body.reference_orientation =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  expectRefused(d, "reference orientation");
}

TEST(AnalysisButeninValidation, RefusesOutOfPlaneInitialMotion) {
  const auto p = analysis::chapter5Case(1);
  const model::Spacecraft sc(analysis::planarSlewDescription(p));
  model::State s = analysis::planarSlewInitialState(sc, p);
  s.q[1] = 0.01;  // roll
  EXPECT_THROW(analysis::ButeninSolution(sc, s), InputError);
}

}  // namespace
