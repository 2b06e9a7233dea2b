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
};

/// The stiffness test (as LSODA's, but once, before the run): the largest clamped modal
/// frequency over the run (at the shortest deployed length, at the slowest orbital rate)
/// times the step an 8th-order method needs for the tolerance, about rtol^(1/8) rad, against
/// a bound (method_choice.cpp, measured). Stiff runs get CVODE BDF, which does not resolve
/// vibration below the modal tolerance, except where the Jacobi integral is conserved
/// (circular orbit, nothing prescribed, no generalized force): BDF's damping would show
/// there as a drift of H, and where the run starts vibrating (modal amplitude above 1e3 modal
/// tolerances): then the vibration is followed by Odeint's rkf78 (initial vibration) or
/// dopri5 (H conserved). Every other run gets CVODE's Adams methods at rtol / 100, the mildly
/// stiff ones too (a ratio up to 300, where BDF was both slower and less accurate).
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
