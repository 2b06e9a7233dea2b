#pragma once
// Method::Auto: which integrator a run gets, and why (for the output's metadata).
#include <Eigen/Dense>
#include <string>

#include "dynamics/integrate.hpp"

namespace dsdsa::dynamics {

struct MethodChoice {
  Method method = Method::Dopri5;
  std::string reason;  ///< one line: what was chosen and the numbers that decided it
  /// Largest clamped modal frequency over the run per radian of true anomaly (0: rigid).
  double max_modal_rate_per_rad = 0.0;
  /// The method runs at rtol times this (Adams: its global error at a given local
  /// tolerance is larger than the one-step methods', method_choice.cpp).
  double rtol_factor = 1.0;
  /// True when the resolved run is stiff (a ratio above 300), H is not conserved and the run
  /// does not start vibrating: run.fast_modes = "auto" then tries the quasi-static modes
  /// (dynamics/fast_modes.hpp), which a probe run accepts where they neglect less than the
  /// modal tolerance.
  bool quasi_static_candidate = false;
};

/// The stiffness test (as LSODA's, but once, before the run): the largest clamped modal
/// frequency over the run (at the shortest deployed length, at the slowest orbital rate)
/// times the step an 8th-order method needs for the tolerance, about rtol^(1/8) rad, against
/// a bound (method_choice.cpp, measured). Auto follows every resolved vibration: it never
/// picks BDF, which damps or dephases a vibration above the tolerance. A run that starts
/// vibrating (modal amplitude above 1e3 modal tolerances) gets Odeint's rkf78; a stiff run whose
/// Jacobi integral is conserved (circular orbit, nothing prescribed, no generalized force)
/// Odeint's dopri5; every other run CVODE's Adams methods at rtol / 100, the stiff ones too
/// (cycle by cycle). Where the modes are stiff, run.fast_modes = "auto" may make them
/// quasi-static instead (MethodChoice::quasi_static_candidate).
/// `quasi_static`: modal coordinates that are not integrated (dynamics/fast_modes.hpp).
MethodChoice chooseMethod(const model::Spacecraft& sc, const IntegratorOptions& opt,
                          const State& initial, double theta_end,
                          const std::vector<int>& quasi_static = {});

/// Per coordinate of q: the clamped modal frequency of a modal coordinate over the run (at
/// the shortest deployed length, the slowest orbital rate) per rad of true anomaly; 0 for
/// the angles. A vibration of amplitude A [m] has rates of amplitude A times this.
Eigen::VectorXd modalRatesPerRad(const model::Spacecraft& sc, double theta_begin, double theta_end);

/// "dopri5", "rkf78", ... (the names of io's [run] method key).
std::string methodName(Method m);

}  // namespace dsdsa::dynamics
