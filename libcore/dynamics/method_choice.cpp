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

/// omega_max h_accuracy above which a run counts as stiff: the explicit Fehlberg 7(8) is
/// stable up to |h lambda| ~ 4.5 on the imaginary axis. Stiff runs whose H is conserved get
/// dopri5 (the Jacobi integral is the check of such a run: H of dopri5 drifts less than
/// Adams').
constexpr double kStiffnessRatio = 100.0;
/// The ratio above which the modes are candidates for the quasi-static treatment
/// (run.fast_modes = "auto", dynamics/fast_modes.cpp): a probe run then decides whether it
/// neglects less than the modal tolerance. At 100, the array and the 10 m SFU paddles at
/// rtol 1e-7 (ratios 143, 133) would be candidates although their vibration is above any
/// tolerance.
constexpr double kQuasiStaticRatio = 300.0;
/// Initial modal amplitude, in modal tolerances, above which the run is one that starts
/// vibrating: it gets Odeint's Fehlberg 7(8), a one-step method. Measured at rtol 1e-10, atol
/// 1e-12 against rkf78 at rtol 1e-12: Figure 6-37(b) (the array tumbles after its 0.4 m tip
/// deflection) yaw within 5.4e-7 deg with rkf78 (0.77M evaluations), 3.7e-8 deg with ARKODE's
/// erk8 (2.27M), 2.6e-5 deg with Adams at rtol/100 (0.57M), 2.1e-6 deg at rtol/1000. At rtol
/// 1e-7 with output every 0.04 deg ARKODE's error test failed repeatedly at 182 deg on 6-37(b)
/// (h = 2.4e-7 rad) where rkf78 went through with 0.48M evaluations.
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
      initialVibration(sc, initial, rates, modalTolerance(opt));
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
  c.quasi_static_candidate = stiffness > kQuasiStaticRatio && !jacobi_conserved &&
                             vibration <= kFollowedVibration;
  if (vibration > kFollowedVibration) {
    c.method = Method::Rkf78;
    why << "; the initial vibration is " << vibration
        << " times the modal tolerance: followed by a one-step method, rkf78";
  } else if (stiff && jacobi_conserved) {
    c.method = Method::Dopri5;
    why << " > " << kStiffnessRatio
        << " but the Jacobi integral is conserved: vibration followed, dopri5";
  } else {
    // The Adams methods (orders up to 12, about two evaluations a step, samples
    // interpolated), at rtol / 100, where their global error matches the one-step methods'
    // at rtol. Stiff modes are followed too, cycle by cycle: BDF would damp or dephase their
    // vibration. Measured at rtol 1e-10, atol 1e-12 against rkf78 at rtol 1e-12 on the 61
    // Chapter 6 files: every angle within 1e-6 deg and every modal column within 1e-3 of its
    // peak but Figure 6-37(b)'s yaw (a run that starts vibrating, rkf78 above), with 12.3M
    // evaluations in all against rkf78's 40.6M at rtol 1e-10 (BDF: yaw 2e-4 deg off, paddle
    // vibration 1.8 times its amplitude off). Chapter 5's eight cases over 360 deg within
    // 3.3e-9 rad (Adams at rtol itself: up to 1.9e-6 rad, Case 5).
    c.method = Method::Adams;
    c.rtol_factor = kAdamsRtolFactor;
    if (stiff)
      why << " > " << kStiffnessRatio << ": stiff, its vibration followed cycle by cycle";
    else if (c.max_modal_rate_per_rad > 0.0)
      why << " <= " << kStiffnessRatio << ": not stiff";
    why << ", CVODE Adams at rtol " << opt.rtol * kAdamsRtolFactor;
  }
  c.reason = "auto -> " + methodName(c.method) + " (" + why.str() + ")";
  return c;
}

}  // namespace dsdsa::dynamics
