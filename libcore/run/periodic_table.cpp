#include "run/periodic_table.hpp"

#include <algorithm>
#include <chrono>
#include <ostream>

#include "analysis/chart.hpp"
#include "analysis/equivalent_potential.hpp"
#include "analysis/periodic.hpp"
#include "analysis/periodic_chart.hpp"
#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"
#include "io/table.hpp"
#include "model/units.hpp"
#include "run/equilibria_metadata.hpp"

namespace dsdsa::run {
namespace an = analysis;

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

std::string periodicWorkLine(const an::PeriodicWork& w, int count) {
  return "work: " + std::to_string(count) + (count == 1 ? " continuation, " : " continuations, ") +
         std::to_string(w.newton_iterations) + " Newton passes over the orbit, " +
         std::to_string(w.state_arcs) + " arcs with the state alone and " +
         std::to_string(w.variational_arcs) + " with the variational equations, " +
         std::to_string(w.steps) + " integrator steps, " + std::to_string(w.rhs) +
         " evaluations of q'', " + std::to_string(w.refused_steps) + " continuation steps refused";
}

std::vector<std::string> periodicNotes(const an::PeriodicOptions& o) {
  return {
      "periodic solutions (beyond the thesis): x(theta + 2 pi) = x(theta), x = [q; dq/dtheta], "
      "of the full equations in the elliptic orbit (every prescribed quantity frozen at "
      "--at-minute), by multiple shooting over " +
          std::to_string(o.segments) +
          " arcs with Newton, continued in e from the circular-orbit equilibrium (e = 0) in "
          "steps <= " +
          io::formatNumber(o.e_step) + "; closure max|x(theta0 + 2 pi) - x(theta0)| < " +
          io::formatNumber(o.closure_tol) + "; RKF78 rtol " + io::formatNumber(o.rtol) + ", atol " +
          io::formatNumber(o.atol),
      "Floquet: the monodromy matrix dx(theta0 + 2 pi)/dx(theta0) and its eigenvalues (the "
      "multipliers); stable when every multiplier has modulus <= 1 + " +
          io::formatNumber(o.multiplier_tol) +
          " (linear stability; for a conservative system they come in reciprocal pairs, "
          "multiplier_product = det = 1)"};
}

namespace {

std::string verdictCell(const an::PeriodicSolution& p) {
  return p.converged ? an::name(p.floquet.verdict) : "not_converged";
}

std::vector<std::string> periodicColumns(const model::Spacecraft& sc) {
  const model::CoordinateLayout& L = sc.layout();
  std::vector<std::string> cols = {"equilibrium",       "orientation",  "chart",
                                   "linear_verdict_e0", "eccentricity", "true_anomaly_deg"};
  for (int i = 0; i < L.size; ++i) cols.push_back(L.columnName(i));
  for (int i = 0; i < L.size; ++i) cols.push_back(L.rateName(i));
  cols.insert(cols.end(), {"closure", "continuation_steps", "max_abs_multiplier",
                           "multiplier_product", "verdict_floquet"});
  return cols;
}

std::vector<std::string> periodicCells(const model::Spacecraft& sc, const an::PeriodicSolution& p,
                                       int index) {
  const model::CoordinateLayout& L = sc.layout();
  const bool has = p.q0.size() == L.size;  // false: not even e = 0 converged
  std::vector<std::string> cells = {
      std::to_string(index),      orientationCell(p.origin.orientation),
      orientationCell(p.chart),   an::name(p.origin.stability.linear_verdict),
      numberCell(p.eccentricity), numberCell(p.theta0 / model::kDeg)};
  for (int i = 0; i < L.size; ++i)
    cells.push_back(has ? numberCell(L.toColumnUnit(i, p.q0[i])) : "");
  // Rates per rad of true anomaly: for angles rad per rad = deg per deg, unchanged.
  for (int i = 0; i < L.size; ++i) cells.push_back(has ? numberCell(p.qd0[i]) : "");
  const bool f = p.floquet.monodromy.size() > 0;
  cells.push_back(has ? numberCell(p.closure) : "");
  cells.push_back(std::to_string(p.continuation_steps));
  cells.push_back(f ? numberCell(p.floquet.max_abs_multiplier) : "");
  cells.push_back(f ? numberCell(p.floquet.multiplier_product) : "");
  cells.push_back(verdictCell(p));
  return cells;
}

}  // namespace

void writePeriodicTable(const EquilibriaRun& r, std::ostream& out,
                        std::vector<std::string>* warnings) {
  checkEquilibriaRun(r);
  const io::SpacecraftFile f = io::loadSpacecraftFile(r.file, r.sets);
  const model::Spacecraft nominal(f.description);  // validates
  const model::State s0 = io::initialState(nominal, f);
  const model::SpacecraftDescription frozen =
      an::frozenDescription(f.description, r.at_minute * 60.0);
  const auto t0 = Clock::now();
  const an::EquilibriumSearch search = searchOrNominal(r, an::circularDescription(frozen), s0.q);
  const double search_s = since(t0);
  const std::vector<an::Equilibrium>& eq = search.equilibria;
  const an::PeriodicOptions opt;
  std::vector<an::PeriodicSolution> sols(eq.size());
  const auto t1 = Clock::now();
  an::parallelFor(static_cast<int>(eq.size()), r.jobs, [&](int i) {
    sols[static_cast<size_t>(i)] =
        an::continuePeriodicSolution(frozen, eq[static_cast<size_t>(i)], opt);
  });
  const double periodic_s = since(t1);

  std::vector<std::string> meta = equilibriaMetadata(r, f);
  meta.push_back(countsLine(r, search, search_s) + " (of the circular copy, e = 0)");
  int converged = 0, stable = 0;
  for (const an::PeriodicSolution& p : sols) {
    converged += p.converged;
    stable += p.converged && p.floquet.verdict == an::FloquetVerdict::Stable;
  }
  meta.push_back("periodic solutions: " + std::to_string(converged) + " of " +
                 std::to_string(sols.size()) +
                 " continued to e = " + io::formatNumber(frozen.orbit.eccentricity) + ", " +
                 std::to_string(stable) + " stable by Floquet");
  for (const std::string& line : periodicNotes(opt)) meta.push_back(line);
  an::PeriodicWork work;
  for (const an::PeriodicSolution& p : sols) work += p.work;
  meta.push_back(periodicWorkLine(work, static_cast<int>(sols.size())));
  meta.push_back(
      "equilibrium: the row of the circular-orbit search it grows from (its orientation and "
      "chart; linear_verdict_e0 its gyroscopic verdict); eccentricity: reached");
  meta.push_back(
      "initial state at true_anomaly_deg (orbit.true_anomaly_deg) under dsdsa-sim's [initial] "
      "keys: angles in deg measured in `chart` (dsdsa-sim: central_body.reference = the chart's "
      "axes), rates d/dtheta (deg per deg = rad per rad; m per rad)");
  meta.push_back(
      "verdict_floquet: stable | unstable | not_converged (the continuation stopped at "
      "eccentricity; the row holds that e's solution)");
  meta.push_back(timeLine(periodic_s, std::min<int>(std::max<int>(1, static_cast<int>(eq.size())),
                                                    an::resolveJobs(r.jobs))));
  if (warnings) {
    for (const std::string& w : searchWarnings(search)) warnings->push_back(w);
    for (size_t i = 0; i < sols.size(); ++i)
      if (!sols[i].converged)
        warnings->push_back(
            "periodic solution " + std::to_string(i + 1) +
            ": the continuation stopped at e = " + io::formatNumber(sols[i].eccentricity));
  }
  const model::Spacecraft sc(frozen);
  io::TableWriter w(out, meta, periodicColumns(sc));
  for (size_t i = 0; i < sols.size(); ++i) {
    const an::PeriodicSolution& p = sols[i];
    if (r.stable_only && !(p.converged && p.floquet.verdict == an::FloquetVerdict::Stable))
      continue;
    w.textRow(periodicCells(sc, p, static_cast<int>(i) + 1));
  }
}

}  // namespace dsdsa::run
