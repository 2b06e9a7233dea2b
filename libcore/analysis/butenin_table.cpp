#include "analysis/butenin_table.hpp"

#include <cmath>
#include <ostream>
#include <sstream>

#include "dsdsa_error.hpp"
#include "io/table.hpp"
#include "model/units.hpp"

namespace dsdsa::analysis {

std::vector<std::string> buteninColumns(const PlanarSlew&) {
  // dsdsa-sim's columns up to the mode (docs/dsdsa-sim.md; yaw and roll stay zero in
  // planar motion), then the thesis' u and the slew angle.
  return {"theta_deg", "orbit",   "t_min",    "yaw_deg",     "roll_deg",
          "pitch_deg", "u1_x1_m", "u_over_l", "alpha1_y_deg"};
}

void writeButeninTable(const ButeninSolution& s, const model::State& initial,
                       const ButeninRun& run, const std::vector<std::string>& meta,
                       std::ostream& out) {
  if (!(run.step_deg > 0) || !std::isfinite(run.step_deg))
    throw InputError("--step " + io::formatCell(run.step_deg) + ": expected a step > 0 deg");
  if (!(run.theta_end_deg >= 0) || !std::isfinite(run.theta_end_deg))
    throw InputError("--theta-end " + io::formatCell(run.theta_end_deg) + ": expected >= 0 deg");
  const PlanarSlew& p = s.problem();
  std::vector<std::string> m = meta;
  std::ostringstream method;
  method << "method: Butenin's approximate analytical solution (thesis Ch. 5, docs/butenin.md); "
            "alpha expansion order "
         << run.method.alpha_expansion_order << ", hand-off "
         << (run.method.modal_handoff ? "modal" : "physical state") << ", rates "
         << (run.method.exact_rates ? "exact" : "A w cos(tau)") << ", variation of parameters "
         << (run.method.vary_parameters ? "on" : "off");
  m.push_back(method.str());
  io::TableWriter w(out, m, buteninColumns(p));
  using model::kDeg;
  const double n = 2 * M_PI / p.period_s;
  // theta0, theta0 + step, ..., theta0 + theta_end, the end included (as dsdsa-sim).
  std::vector<double> dths;
  const long count = static_cast<long>(std::floor(run.theta_end_deg / run.step_deg * (1 + 1e-12)));
  if (count > 10000000) throw InputError("--theta-end / --step: more than 10^7 rows");
  for (long i = 0; i <= count; ++i) dths.push_back(i * run.step_deg);
  if (run.theta_end_deg - dths.back() > 1e-9 * run.step_deg) dths.push_back(run.theta_end_deg);
  for (const double d : dths) {
    const double dth = d * kDeg;
    const double th = initial.theta + dth;
    const Eigen::Vector4d x = s.state(th);
    const double t = dth / n;  // circular orbit
    w.row({th / kDeg, t / p.period_s, t / 60.0, 0.0, 0.0, x[0] / kDeg, x[1], x[1] / p.l,
           p.alpha(th)[0] / kDeg});
  }
}

}  // namespace dsdsa::analysis
