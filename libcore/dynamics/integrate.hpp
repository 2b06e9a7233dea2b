#pragma once
// Numerical integration of M q'' = f over the true anomaly, behind one seam: SUNDIALS
// (CVODE BDF, ARKODE Fehlberg 7(8) with dense output) and Boost.Odeint adaptive Runge-Kutta,
// chosen by the run (Method::Auto) or by the user; samples at exactly the requested true
// anomalies, and break points where a prescribed rate jumps handled by carrying the
// generalized momenta over (docs/model.md section 1).
#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include "dynamics/equations.hpp"
#include "dynamics/sample_times.hpp"

namespace dsdsa::dynamics {

/// Dopri5 (dense output) and Rkf78 are explicit. Rosenbrock4 (dense output) is the
/// L-stable linearly implicit method for stiff runs (short appendages: modal frequencies
/// 1e5 times the orbital rate); it needs the Jacobian, taken by central differences
/// (4 dof + 2 evaluations a step) of the autonomous system with theta as a state. Vibration it does
/// not resolve within the tolerances is damped, not followed: the Jacobi integral of such a run
/// measures what that costs.
///
/// Bdf is CVODE's variable-order BDF (stiff runs; Newton with a difference-quotient
/// Jacobian), Erk8 ARKODE's Fehlberg 7(8) with Hermite dense output (smooth runs, tight
/// tolerances), Adams CVODE's Adams-Moulton methods of orders 1-12 (non-stiff runs: about
/// two evaluations a step, samples interpolated). The SUNDIALS methods weigh errors per kind
/// of coordinate (atol_angle_rad, atol_modal_m, both atol unless given); the Odeint methods
/// take the one atol. Auto picks Adams, Erk8 or Dopri5 (dynamics/method_choice.hpp).
enum class Method { Dopri5, Rkf78, Rosenbrock4, Bdf, Erk8, Auto, Adams };

/// The methods' names as the files and command lines spell them ("auto", "bdf", "adams",
/// "erk8", "dopri5", "rkf78", "rosenbrock4"), in that order: the one list (run/settings
/// parses them).
const std::vector<std::string>& methodNames();

/// Resolved: every mode is integrated. QuasiStatic: modes whose slowest frequency over the
/// run is at least fast_mode_ratio times the orbital rate follow their static deflection
/// under the current loads instead of vibrating (dynamics/fast_modes.hpp). Auto: QuasiStatic
/// where Method::Auto would choose BDF for the resolved run (stiff modes, BDF damps their
/// vibration rather than follows it; dynamics/fast_modes.cpp), Resolved otherwise.
enum class FastModes { Resolved, QuasiStatic, Auto };

struct IntegratorOptions {
  double rtol = 1e-10;
  double atol = 1e-12;
  Method method = Method::Auto;
  /// Stop when any libration angle exceeds this [rad] in magnitude (0: no limit).
  double angle_limit_rad = 0.0;
  /// Absolute tolerance of the angles (libration, free slews) and their rates per rad of
  /// true anomaly, for Bdf, Adams and Erk8 [rad]; 0: atol.
  double atol_angle_rad = 0.0;
  /// Absolute tolerance of the modal coordinates and their rates per rad of true anomaly,
  /// for Bdf, Adams and Erk8 [m]; 0: atol. Bdf weighs a modal rate by the mode's frequency
  /// per rad of true anomaly and does not follow a vibration smaller than this.
  double atol_modal_m = 0.0;
  /// Ends the run when it becomes non-zero (a SIGINT handler's flag, run/interrupt.hpp):
  /// checked at every right-hand-side evaluation and sample; null: never.
  const volatile std::sig_atomic_t* interrupt = nullptr;
  /// Whether IntegrationResult::samples keeps the samples (false: on_sample alone sees them,
  /// memory independent of their number).
  bool keep_samples = true;
  FastModes fast_modes = FastModes::Auto;
  /// The threshold of FastModes::QuasiStatic: the slowest clamped modal frequency over the
  /// run (longest length, fastest orbital rate) per orbital rate.
  double fast_mode_ratio = kDefaultFastModeRatio;

  static constexpr double kDefaultFastModeRatio = 100.0;
};

/// The tolerances in force for the angles [rad] and the modal coordinates [m]: atol_angle_rad
/// and atol_modal_m where given (> 0), else atol.
inline double angleTolerance(const IntegratorOptions& opt) {
  return opt.atol_angle_rad > 0 ? opt.atol_angle_rad : opt.atol;
}
inline double modalTolerance(const IntegratorOptions& opt) {
  return opt.atol_modal_m > 0 ? opt.atol_modal_m : opt.atol;
}

struct IntegrationResult {
  std::vector<State> samples;  ///< at the requested true anomalies, up to a stop
  bool stopped = false;        ///< true when the run diverged or could not go on
  bool interrupted = false;    ///< stopped by IntegratorOptions::interrupt
  std::string stop_reason;     ///< where and why
  long rhs_evaluations = 0;
  std::string method_report;  ///< the method used, and for Auto why (for the metadata)
  /// Empty, or which modes were quasi-static and what that neglected (for the metadata).
  std::string fast_modes_report;
  /// The coordinates (indices into q) that were quasi-static: their columns show the static
  /// deflection, not a vibration (so no sampling note calls them aliased).
  std::vector<int> quasi_static_coordinates;
};

/// Integrates from `initial` through the increasing true anomalies `sample_thetas`
/// (the first may equal initial.theta; earlier ones are skipped), a rule or a list. `on_sample` (optional) sees each sample as it
/// is produced (progress).
IntegrationResult integrate(const model::Spacecraft& sc, const State& initial,
                            const SampleTimes& sample_thetas, const IntegratorOptions& opt,
                            const std::function<void(const State&)>& on_sample = {});

/// True anomalies [rad] of the spacecraft's break points (prescribed-rate jumps).
std::vector<double> breakPointAnomalies(const model::Spacecraft& sc);

}  // namespace dsdsa::dynamics
