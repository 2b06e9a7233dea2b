// dsdsa-butenin --coefficients: the Butenin solution term by term (thesis Figure 5-2 ff.).
// Fixed-point text with 3 to 6 decimals for a reader (a format of its own, not a table cell).
#include <cmath>
#include <iomanip>
#include <sstream>

#include "run/butenin_table.hpp"

namespace dsdsa::run {
namespace {

using analysis::ForcingComponent;
using analysis::FreeMode;
using analysis::PhaseSolution;
using analysis::PlanarSlew;
using analysis::StandardForm;

/// The thesis' U per metre of u1_x1: U = 2 u1_x1 / l (docs/butenin.md, "The thesis' U").
double uScale(const PlanarSlew& p) { return 2.0 / p.l; }

std::string num(double v, int prec = 4) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(prec) << v;
  return o.str();
}

std::string signedTerm(double v, int prec = 4) {
  return (v < 0 ? " - " : " + ") + num(std::abs(v), prec);
}

std::string sinArg(double w, double g) {
  std::string a = "sin(" + num(w) + " theta";
  if (g != 0.0) a += signedTerm(g);
  return a + ")";
}

/// The phase in (-pi, pi] (as analysis/butenin.cpp wraps it).
double wrapPhase(double x) { return std::remainder(x, 2 * M_PI); }

/// The phase's span, the standard form's constants, averages and forcing components. `os`
/// carries its number format from one call to the next (fixed; precision 6, or 5 after a
/// forcing line).
void describeStandardForm(std::ostream& os, const PlanarSlew& p, const StandardForm& sf) {
  const double tb = sf.theta_begin;
  os << "\n"
     << (sf.slewing ? "During slew" : (sf.theta_end < 1e300 ? "Before slew" : "After slew"))
     << ": theta from " << num(tb * 180 / M_PI, 3) << " deg"
     << (std::isfinite(sf.theta_end) ? " to " + num(sf.theta_end * 180 / M_PI, 3) + " deg"
                                     : std::string())
     << ", alpha " << num(sf.alpha_begin * 180 / M_PI, 3) << " -> "
     << num(sf.alpha_end * 180 / M_PI, 3) << " deg\n";
  os << "  standard form (5.9): C11 " << std::setprecision(6) << sf.C_inertia(0, 0) << "  C12 "
     << sf.C_inertia(0, 1) << "  C21 " << sf.C_inertia(1, 0) << "  C22 " << sf.C_inertia(1, 1)
     << "\n"
     << "                      C13 " << sf.C_stiffness(0, 0) << "  C14 " << sf.C_stiffness(0, 1)
     << "  C23 " << sf.C_stiffness(1, 0) << "  C24 " << sf.C_stiffness(1, 1) << "   (m0 = " << p.m0
     << " kg, L = " << p.L << " m, u in m)\n";
  os << "  averages: sin a " << num(sf.avg_sin, 6) << ", cos a " << num(sf.avg_cos, 6)
     << ", sin 2a " << num(sf.avg_sin2, 6) << ", cos 2a " << num(sf.avg_cos2, 6) << "; psi0 (5.8) "
     << num(sf.psi0, 6) << " rad\n";
  if (sf.slewing)
    os << "  slew rate s " << num(sf.slew_rate, 6) << ", profile frequency w_s "
       << num(sf.slew_frequency, 6) << ", alpha expansion order " << sf.alpha_expansion_order
       << "\n";
  os << "  forcing components (frequency, phase, D1 [kg m^2], D2 [kg m]; forced psi [rad], "
        "U = 2 u1_x1 / l):\n";
  for (const ForcingComponent& c : sf.forcing)
    os << "    " << num(c.frequency, 6) << "  " << num(c.phase, 6) << "  " << std::scientific
       << std::setprecision(5) << c.D1 << "  " << c.D2 << "  " << c.psi << "  " << c.u * uScale(p)
       << std::fixed << "\n";
}

/// The two free modes, then psi and U term by term (global theta).
void describeModesAndTerms(std::ostream& os, const PlanarSlew& p, const PhaseSolution& ph) {
  const StandardForm& sf = ph.sf;
  const double tb = sf.theta_begin;
  const FreeMode* modes[2] = {&ph.pitch, &ph.vibration};
  const char* names[2] = {"pitch", "vibration"};
  for (int k = 0; k < 2; ++k) {
    const FreeMode& m = *modes[k];
    os << "  " << names[k] << " mode: w " << num(m.omega, 6) << ", shape "
       << (k == 0 ? "a_p (U per psi) " : "a_v (psi per U) ")
       << num(k == 0 ? m.shape * uScale(p) : m.shape / uScale(p), 6) << ", A(theta_b) "
       << num(m.amplitude_begin * (k ? uScale(p) : 1), 6) << ", A' "
       << num(m.amplitude_rate * (k ? uScale(p) : 1), 6) << ", gamma' " << num(m.phase_rate, 6)
       << "\n";
  }
  auto modeTerm = [&](const FreeMode& m, double coeff) {
    const double rate = coeff * m.amplitude_rate;
    const double icpt = coeff * (m.amplitude_begin - m.amplitude_rate * tb);
    const double w = m.omega + m.phase_rate;
    const double g = wrapPhase(m.phase_begin - w * tb);
    if (std::abs(rate) >= 5e-5)
      return " + (" + num(rate) + " theta" + signedTerm(icpt) + ") " + sinArg(w, g);
    return signedTerm(icpt) + " " + sinArg(w, g);
  };
  double const_psi = sf.psi0, const_u = 0;
  for (const ForcingComponent& c : sf.forcing)
    if (c.frequency == 0.0) const_psi += c.psi, const_u += c.u;
  std::string psi = "  psi = " + num(const_psi) + modeTerm(ph.pitch, 1.0) +
                    modeTerm(ph.vibration, ph.vibration.shape);
  const double us = uScale(p);
  std::string u = "  U   = " + num(const_u * us) + modeTerm(ph.pitch, ph.pitch.shape * us) +
                  modeTerm(ph.vibration, us);
  for (const ForcingComponent& c : sf.forcing) {
    if (c.frequency == 0.0) continue;
    psi += signedTerm(c.psi) + " " + sinArg(c.frequency, c.phase);
    u += signedTerm(c.u * us) + " " + sinArg(c.frequency, c.phase);
  }
  os << psi << "\n" << u << "\n";
}

}  // namespace

std::string describeSolution(const analysis::ButeninSolution& s) {
  const PlanarSlew& p = s.problem();
  std::ostringstream os;
  os << std::fixed;
  os << "# theta: true anomaly [rad]; psi: pitch [rad]; U = 2 u1_x1 / l: the thesis' printed U "
        "(tip deflection / length; docs/butenin.md)\n";
  for (const PhaseSolution& ph : s.phases()) {
    describeStandardForm(os, p, ph.sf);
    describeModesAndTerms(os, p, ph);
  }
  return os.str();
}

}  // namespace dsdsa::run
