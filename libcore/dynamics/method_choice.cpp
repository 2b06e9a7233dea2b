#include "dynamics/method_choice.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dynamics/equations.hpp"
#include "dynamics/generalized_forces.hpp"
#include "dynamics/orbit_time.hpp"
#include "dynamics/system_properties.hpp"

namespace dsdsa::dynamics {
namespace {

/// omega_max h_accuracy above which a run counts as stiff. The explicit Fehlberg 7(8) is
/// stable up to |h lambda| ~ 4.5 on the imaginary axis, but modes up to ~20 times that are
/// cheaper followed than damped: the Shuttle reference (223 per rad, ratio 12.6) takes 1.6k
/// evaluations with Adams (8.8k with dopri5) against 94k with BDF; the SFU's 1 m paddles
/// (ratio 1.3e4) 5.1M with rkf78 against 29k with BDF (Figure 6-11).
constexpr double kStiffnessRatio = 100.0;
/// The ratio above which BDF is chosen (a stiff run, H not conserved, no initial vibration);
/// between kStiffnessRatio and this, Adams. At 100, the array and the 10 m SFU paddles at
/// rtol 1e-7 (ratios 143, 133) went to BDF: Figure 6-43(b) took 1.06M evaluations and its yaw
/// was 1.8e-3 deg from rkf78's at rtol 1e-10, where Adams (rtol 1e-9) takes 134k and is within
/// 1.6e-6 deg (Figure 6-41(c): 111k, 1.7e-6 deg; BDF 662k, 1.8e-3 deg). Runs that start
/// vibrating keep rkf78 above kStiffnessRatio: Adams' angles on Figure 6-37(b) were 0.013 deg
/// from the rtol 1e-10 reference, rkf78's at 1e-7 3e-3 deg.
constexpr double kBdfStiffnessRatio = 300.0;
/// Initial modal amplitude, in modal tolerances, above which the vibration is followed: BDF
/// damps it (Figure 6-28, the Shuttle's beam deploying from 3 m with u1_x1 = 0.2 m: BDF's
/// first mode ends 0.075 m from rkf78's, yaw 0.009 deg).
constexpr double kFollowedVibration = 1e3;
/// Adams' tolerance relative to the run's rtol (chooseMethod).
constexpr double kAdamsRtolFactor = 1e-2;

}  // namespace

Eigen::VectorXd modalRatesPerRad(const model::Spacecraft& sc, double theta_begin,
                                 double theta_end) {
  const double e = sc.orbit().eccentricity;
  const double t_end = runTime_s(sc, theta_end);
  // Slowest orbital rate over the run: at apoapsis if the run reaches it.
  double nu_min = std::min(orbitalRateRatio(e, theta_begin), orbitalRateRatio(e, theta_end));
  if (theta_end - theta_begin >= 2.0 * M_PI || std::cos(theta_begin) * std::cos(theta_end) <= 0)
    nu_min = orbitalRateRatio(e, M_PI);
  Eigen::VectorXd rates = Eigen::VectorXd::Zero(sc.dof());
  for (size_t i = 0; i < sc.appendages().size(); ++i) {
    const model::Appendage& a = sc.appendages()[i];
    const model::AppendageCoordinates& c = sc.layout().appendages[i];
    const double l = std::max(a.length.minValue(t_end), 1e-3 * a.length_m);
    const Eigen::VectorXd w = clampedModalFrequencies(sc, i, l);  // [rad/s]
    for (int m = 0; m < c.modal_count && m < w.size(); ++m)
      rates[c.modal_offset + m] = w[m] / (sc.meanMotion() * nu_min);
    // The torsion modes (docs/model.md section 2.5) vibrate too.
    const Eigen::VectorXd wt = clampedTwistFrequencies(sc, i, l);
    for (int j = 0; j < c.torsion_count && j < wt.size(); ++j)
      rates[c.torsion_offset + j] = wt[j] / (sc.meanMotion() * nu_min);
  }
  return rates;
}

std::string methodName(Method m) {
  switch (m) {
    case Method::Auto:
      return "auto";
    case Method::Dopri5:
      return "dopri5";
    case Method::Rkf78:
      return "rkf78";
    case Method::Rosenbrock4:
      return "rosenbrock4";
    case Method::Bdf:
      return "bdf";
    case Method::Erk8:
      return "erk8";
    case Method::Adams:
      return "adams";
  }
  return "?";
}

namespace {

/// The largest initial modal amplitude relative to the modal tolerance: |u_j| and
/// |u_j'| / omega_j (the amplitude of a vibration with that rate).
double initialVibration(const model::Spacecraft& sc, const State& s0, const Eigen::VectorXd& rates,
                        double atol_modal) {
  double a = 0.0;
  for (int i = 0; i < sc.dof(); ++i)
    if (!sc.layout().isAngle(i) && rates[i] > 0.0)
      a = std::max({a, std::abs(s0.q[i]), std::abs(s0.qd[i]) / std::max(1.0, rates[i])});
  return a / atol_modal;
}

}  // namespace

MethodChoice chooseMethod(const model::Spacecraft& sc, const IntegratorOptions& opt,
                          const State& initial, double theta_end,
                          const std::vector<int>& quasi_static) {
  MethodChoice c;
  Eigen::VectorXd rates = modalRatesPerRad(sc, initial.theta, theta_end);
  for (int i : quasi_static) rates[i] = 0.0;
  c.max_modal_rate_per_rad = rates.size() > 0 ? rates.maxCoeff() : 0.0;
  const double h_accuracy = std::pow(opt.rtol, 1.0 / 8.0);  // [rad of true anomaly]
  const double stiffness = c.max_modal_rate_per_rad * h_accuracy;
  const bool jacobi_conserved =
      sc.orbit().eccentricity == 0.0 && !sc.hasPrescribedMotion() && !hasGeneralizedForces(sc);
  const double vibration =
      initialVibration(sc, initial, rates, opt.atol_modal_m > 0 ? opt.atol_modal_m : opt.atol);
  std::ostringstream why;
  why.precision(3);
  if (c.max_modal_rate_per_rad == 0.0) {
    why << (quasi_static.empty() ? "rigid: no modes" : "no integrated modes (quasi-static)");
  } else {
    why << "largest clamped modal frequency " << c.max_modal_rate_per_rad
        << " per rad of true anomaly x accuracy step rtol^(1/8) = " << h_accuracy << " rad gives "
        << stiffness;
  }
  const bool stiff = stiffness > kStiffnessRatio;
  const bool damped = stiff && !jacobi_conserved && vibration <= kFollowedVibration;
  if (damped && stiffness > kBdfStiffnessRatio) {
    c.method = Method::Bdf;
    why << " > " << kBdfStiffnessRatio << ": stiff, CVODE BDF (vibration below the modal "
        << "tolerance is not followed)";
  } else if (stiff && vibration > kFollowedVibration) {
    // The vibration is followed (it was there at the start) and sets the steps: rkf78
    // (Figure 6-28, 183k evaluations).
    c.method = Method::Rkf78;
    why << " > " << kStiffnessRatio << " but the initial vibration is " << vibration
        << " times the modal tolerance: followed, rkf78";
  } else if (stiff && !damped) {
    c.method = Method::Dopri5;
    why << " > " << kStiffnessRatio
        << " but the Jacobi integral is conserved: vibration followed, dopri5";
  } else {
    // Not stiff: the Adams methods (orders up to 12, about two evaluations a step, samples
    // interpolated), at rtol / 100, where their global error matches the one-step methods'
    // at rtol. Measured at rtol 1e-10 against rkf78 at 1e-11: Chapter 5's eight cases over
    // 360 deg within 3.3e-9 rad (Adams at rtol itself: up to 1.9e-6 rad, Case 5) with 10.5k
    // to 24k evaluations (rkf78: 19k to 38k); the Shuttle reference over 5 orbits 1.6k
    // within 1.4e-10 rad (dopri5 8.8k); the array figures (at rtol) 2 to 4 times fewer
    // than rkf78.
    c.method = Method::Adams;
    c.rtol_factor = kAdamsRtolFactor;
    if (damped)
      why << " <= " << kBdfStiffnessRatio << ": mildly stiff, followed";
    else if (c.max_modal_rate_per_rad > 0.0)
      why << " <= " << kStiffnessRatio << ": not stiff";
    why << ", CVODE Adams at rtol " << opt.rtol * kAdamsRtolFactor;
  }
  c.reason = "auto -> " + methodName(c.method) + " (" + why.str() + ")";
  return c;
}

}  // namespace dsdsa::dynamics
