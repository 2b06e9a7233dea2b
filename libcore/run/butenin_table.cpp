#include "run/butenin_table.hpp"

#include <cmath>
#include <ostream>
#include <sstream>

#include "io/table.hpp"
#include "model/units.hpp"
#include "run/metadata.hpp"
#include "run/settings.hpp"

namespace dsdsa::run {

std::vector<std::string> buteninColumns(const analysis::PlanarSlew&) {
  // dsdsa-sim's columns up to the mode (docs/dsdsa-sim.md; yaw and roll stay zero in
  // planar motion), then the thesis' U = 2 u1_x1 / l (docs/butenin.md, "The thesis' U") and
  // the slew angle. dsdsa-compare matches columns by name: u1_x1_m (metres) is the one both
  // tables have.
  return {"theta_deg", "orbit",   "t_min", "yaw_deg",     "roll_deg",
          "pitch_deg", "u1_x1_m", "U",     "alpha1_y_deg"};
}

std::vector<std::string> buteninMetadata(const io::SpacecraftFile& f, const ButeninRun& run,
                                         bool coefficients, const std::vector<std::string>& sets) {
  std::vector<std::string> meta = metadataHeader("dsdsa-butenin", f);
  std::ostringstream opts;
  opts << "options: --theta-end " << io::formatNumber(run.theta_end_deg) << " --step "
       << io::formatNumber(run.step_deg)
       << (run.method.modal_handoff && run.method.exact_rates ? "" : " --literal")
       << " --alpha-order " << run.method.alpha_expansion_order
       << (run.method.modal_handoff && !run.method.exact_rates ? " --modal-handoff" : "")
       << (run.method.exact_rates && !run.method.modal_handoff ? " --exact-rates" : "")
       << (coefficients ? " --coefficients" : "") << setOptions(sets);
  meta.push_back(opts.str());
  return meta;
}

void writeButeninTable(const analysis::ButeninSolution& s, const model::State& initial,
                       const ButeninRun& run, const std::vector<std::string>& meta,
                       std::ostream& out) {
  io::RunSettings span;
  span.theta_end_deg = run.theta_end_deg;
  span.step_deg = run.step_deg;
  checkRunSettings(span);
  const analysis::PlanarSlew& p = s.problem();
  std::vector<std::string> m = meta;
  std::ostringstream method;
  method << "method: Butenin's approximate analytical solution (thesis Ch. 5, docs/butenin.md); "
            "alpha expansion order "
         << run.method.alpha_expansion_order << ", hand-off "
         << (run.method.modal_handoff ? "modal" : "physical state") << ", rates "
         << (run.method.exact_rates ? "exact" : "A w cos(tau)") << ", variation of parameters "
         << (run.method.vary_parameters ? "on" : "off");
  m.push_back(method.str());
  m.push_back(
      "U = 2 u1_x1 / l: the thesis' printed U (tip deflection / length; its prose says half of "
      "it, docs/butenin.md \"The thesis' U\"); u1_x1_m in metres");
  io::TableWriter w(out, m, buteninColumns(p));
  using model::kDeg;
  const double n = 2 * M_PI / p.period_s;
  // theta0, theta0 + step, ..., theta0 + theta_end, the end included (as dsdsa-sim).
  for (const double dth : sampleOffsetsRad(span)) {
    const double th = initial.theta + dth;
    const Eigen::Vector4d x = s.state(th);
    const double t = dth / n;  // circular orbit
    w.row({th / kDeg, t / p.period_s, t / 60.0, 0.0, 0.0, x[0] / kDeg, x[1], 2 * x[1] / p.l,
           p.alpha(th)[0] / kDeg});
  }
}

}  // namespace dsdsa::run
