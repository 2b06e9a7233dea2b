#include "dynamics/method_choice.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dynamics/equations.hpp"
#include "dynamics/orbit_time.hpp"
#include "dynamics/system_properties.hpp"

namespace dsdsa::dynamics {
namespace {

/// omega_max h_accuracy above which a run counts as stiff. The explicit Fehlberg 7(8) is
/// stable up to |h lambda| ~ 4.5 on the imaginary axis, but modes up to ~20 times that are
/// cheaper followed than damped: the Shuttle reference (223 per rad, ratio 12.6) takes 8.8k
/// evaluations with dopri5 against 94k with BDF; the SFU's 1 m paddles (ratio 1.3e4) 5.1M
/// with rkf78 against 29k with BDF (Figure 6-11).
constexpr double kStiffnessRatio = 100.0;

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
  }
  return rates;
}

namespace {
double maxModalRatePerRad(const model::Spacecraft& sc, double theta_begin, double theta_end) {
  const Eigen::VectorXd r = modalRatesPerRad(sc, theta_begin, theta_end);
  return r.size() > 0 ? r.maxCoeff() : 0.0;
}

}  // namespace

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
  }
  return "?";
}

MethodChoice chooseMethod(const model::Spacecraft& sc, const IntegratorOptions& opt,
                          double theta_begin, double theta_end) {
  MethodChoice c;
  c.max_modal_rate_per_rad = maxModalRatePerRad(sc, theta_begin, theta_end);
  const double h_accuracy = std::pow(opt.rtol, 1.0 / 8.0);  // [rad of true anomaly]
  const double stiffness = c.max_modal_rate_per_rad * h_accuracy;
  const bool jacobi_conserved = sc.orbit().eccentricity == 0.0 && !sc.hasPrescribedMotion() &&
                                !sc.description().generalized_force;
  std::ostringstream why;
  why.precision(3);
  if (c.max_modal_rate_per_rad == 0.0) {
    why << "rigid: no modes";
  } else {
    why << "largest clamped modal frequency " << c.max_modal_rate_per_rad
        << " per rad of true anomaly x accuracy step rtol^(1/8) = " << h_accuracy << " rad gives "
        << stiffness;
  }
  if (stiffness > kStiffnessRatio && !jacobi_conserved) {
    c.method = Method::Bdf;
    why << " > " << kStiffnessRatio << ": stiff, CVODE BDF (vibration below the modal "
        << "tolerance is not followed)";
  } else {
    // Not stiff: Odeint's dopri5 with its dense output. ARKODE's Fehlberg 7(8) with Hermite
    // output was measured and does not pay: Ch5 Case 1 (360 deg, rtol 1e-10) 45.6k against
    // dopri5's 82k but rkf78's 37k; the Shuttle reference 14.2k against dopri5's 8.8k.
    c.method = Method::Dopri5;
    if (stiffness > kStiffnessRatio)
      why << " > " << kStiffnessRatio
          << " but the Jacobi integral is conserved: vibration resolved, dopri5";
    else if (c.max_modal_rate_per_rad > 0.0)
      why << " <= " << kStiffnessRatio << ": not stiff, dopri5";
    else
      why << ", dopri5";
  }
  c.reason = "auto -> " + methodName(c.method) + " (" + why.str() + ")";
  return c;
}

}  // namespace dsdsa::dynamics
