#pragma once
// Approximate analytical solution of the planar single-beam slew (thesis Chapter 5) by
// Butenin's method: reduction to the standard form (5.9)
//
//   C11 psi~'' + C12 u'' + C13 psi~ + C14 u = sum_i D1i sin(w_i theta + g_i) + f
//   C21 psi~'' + C22 u'' + C23 psi~ + C24 u = sum_i D2i sin(w_i theta + g_i) + g
//
// with psi = psi0 + psi~ (psi0 from the averaged gravitational moment, eq. 5.8),
// constant inertia and stiffness from averaged coefficients, the slew's forcing
// components, and f, g the (small) remainders; then variation of parameters with
// slowly varying amplitudes and phases (5.20-5.25) during the slew and the free solution
// after it (5.27), continued from the state at the end of the slew. docs/butenin.md.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "analysis/planar_slew.hpp"

namespace dsdsa::analysis {

/// The defaults are the variant that reproduces the thesis' printed post-slew solution
/// (Cases 1-4, docs/butenin.md "Which variant is the default"): first-order Jacobi-Anger
/// alpha, modal hand-off, exact rates. literalButeninOptions() is Sections 5.2-5.3 read
/// literally (eq. 5.13, physical-state hand-off, eta' = A w cos tau), which reproduces the
/// printed terms during the slew but not the amplitudes after it.
struct ButeninOptions {
  /// Order K of the Jacobi-Anger expansion of sin/cos(alpha) about the secular part
  /// alpha0 + s theta (s = Dalpha / Dtheta). K = 0 is the thesis' eq. (5.13),
  /// sin(alpha) ~ sin(s theta + alpha0); K > 0 adds the terms J_k(b) of the profile's
  /// sinusoid b sin(2 pi theta / Dtheta), b = Dalpha / (2 pi).
  int alpha_expansion_order = 1;
  /// Grid of the averages (5.25): points per fast phase and per slew (true anomaly).
  int average_phase_points = 24;
  int average_theta_points = 16;
  /// false: the linear solution only (amplitudes and phases constant), for comparison.
  bool vary_parameters = true;
  /// How the next phase starts. true: the free modes' amplitudes and phases carry over and
  /// only the forced part is re-projected (docs/butenin.md). false (thesis, Section 5.3):
  /// from the physical state (psi, u, psi', u') at the end of the previous phase.
  bool modal_handoff = true;
  /// true: the rates are the closed form's own derivative, A' sin(tau) + A (w + gamma')
  /// cos(tau), when matching a state and handing it over. false (thesis, Section 5.3): the
  /// form they have with constant amplitudes and phases, eta' = A w cos(tau).
  bool exact_rates = true;
};

/// The default variant (kept by name for callers that want to say so).
ButeninOptions refinedButeninOptions();
/// The thesis' Sections 5.2-5.3 read literally: eq. (5.13) (order 0), the physical-state
/// hand-off, eta' = A w cos(tau) (dsdsa-butenin --literal).
ButeninOptions literalButeninOptions();

/// A forcing component D1 sin(w theta + g) (pitch), D2 sin(w theta + g) (vibration);
/// w >= 0, g in (-pi/2, pi/2]; w = 0, g = pi/2 is a constant.
struct ForcingComponent {
  double frequency = 0, phase = 0;
  double D1 = 0, D2 = 0;  ///< [kg m^2], [kg m]
  double psi = 0, u = 0;  ///< forced response amplitudes [rad], [m]
};

/// The standard form (5.9) of one phase (before, during or after the slew).
struct StandardForm {
  bool slewing = false;
  double theta_begin = 0, theta_end = 0;  ///< [rad]; theta_end = inf for the last phase
  double alpha_begin = 0, alpha_end = 0;  ///< slew angle at the ends [rad]
  /// Averages over the phase of sin alpha, cos alpha, sin 2 alpha, cos 2 alpha (eq. 5.8:
  /// over alpha linear in theta; the values at alpha if the phase has no slew).
  double avg_sin = 0, avg_cos = 1, avg_sin2 = 0, avg_cos2 = 1;
  double psi0 = 0;              ///< pitch equilibrium offset, eq. (5.8) [rad]
  Eigen::Matrix2d C_inertia;    ///< [[C11, C12], [C21, C22]]
  Eigen::Matrix2d C_stiffness;  ///< [[C13, C14], [C23, C24]]
  std::vector<ForcingComponent> forcing;
  /// Slew rate s = Dalpha / Dtheta and the profile frequency w_s = 2 pi / Dtheta (0 if none).
  double slew_rate = 0, slew_frequency = 0;
  int alpha_expansion_order = 0;

  /// Forcing at theta: (sum D1i sin, sum D2i sin).
  Eigen::Vector2d forcingAt(double theta) const;
  /// Forced (particular) response q_f, q_f', q_f'' at theta (columns).
  Eigen::Matrix<double, 2, 3> forcedResponse(double theta) const;
};

/// Reduction of the exact planar equations over [theta_begin, theta_end] (slewing: the
/// slew interval) to the standard form. Throws EvaluationError at a resonance of a forcing
/// frequency with a linear frequency, or for an unstable linear system.
StandardForm standardForm(const PlanarSlew& p, double theta_begin, double theta_end, bool slewing,
                          const ButeninOptions& opt = {});

/// The remainders (f, g) of eq. (5.9): C q~'' + K q~ - forcing(theta) - E(q, q', q'')
/// with q = (psi0 + psi~, u) and E the exact planar equations (the slew exact).
Eigen::Vector2d remainder(const PlanarSlew& p, const StandardForm& sf, double theta,
                          const Eigen::Vector2d& qt, const Eigen::Vector2d& qtd,
                          const Eigen::Vector2d& qtdd);

/// One free mode of the standard form with its slowly varying amplitude and phase,
/// A(theta) = A_rate theta + A_intercept, phase (w + phase_rate) theta + phase_intercept.
struct FreeMode {
  double omega = 0;  ///< linear frequency of the standard form [per rad]
  double shape = 0;  ///< a_p (u per psi, pitch mode) or a_v (psi per u, vibration)
  double amplitude_begin = 0, phase_begin = 0;  ///< A and w theta + gamma at theta_begin
  double amplitude_rate = 0, phase_rate = 0;    ///< A', gamma' (eq. 5.25)
  double amplitudeAt(double theta, double theta_begin) const {
    return amplitude_begin + amplitude_rate * (theta - theta_begin);
  }
  double phaseAt(double theta, double theta_begin) const {
    return phase_begin + (omega + phase_rate) * (theta - theta_begin);
  }
  /// eta and eta' at theta (exact: the closed form's derivative; else A w cos(tau)).
  std::pair<double, double> valueAndRate(double theta, double theta_begin, bool exact) const;
};

struct PhaseSolution {
  StandardForm sf;
  FreeMode pitch;            ///< psi component 1, u component pitch.shape
  FreeMode vibration;        ///< psi component vibration.shape, u component 1
  bool exact_rates = false;  ///< see ButeninOptions::exact_rates
  /// (psi, u, psi', u') at theta [rad, m, per rad].
  Eigen::Vector4d state(double theta) const;
};

class ButeninSolution {
 public:
  ButeninSolution(const model::Spacecraft& sc, const model::State& initial,
                  const ButeninOptions& opt = {});
  const PlanarSlew& problem() const { return problem_; }
  const std::vector<PhaseSolution>& phases() const { return phases_; }
  /// (psi, u, psi', u') at theta >= the initial true anomaly.
  Eigen::Vector4d state(double theta) const;

 private:
  PlanarSlew problem_;
  std::vector<PhaseSolution> phases_;
};

}  // namespace dsdsa::analysis
