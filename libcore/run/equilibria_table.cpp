#include "run/equilibria_table.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <ostream>
#include <sstream>

#include "analysis/equilibria.hpp"
#include "analysis/equivalent_potential.hpp"
#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"
#include "io/table.hpp"
#include "run/equilibria_metadata.hpp"

namespace dsdsa::run {
namespace an = analysis;

void checkStarts(int starts) {
  if (starts < 1 || starts > kMaxStarts)
    throw InputError("--starts must be in [1, " + std::to_string(kMaxStarts) + "], got " +
                     std::to_string(starts));
}

void checkEquilibriaRun(const EquilibriaRun& r) {
  checkStarts(r.starts);
  if (!std::isfinite(r.at_minute) || r.at_minute < 0)
    throw InputError("--at-minute must be a finite time >= 0 [min]");
  if (r.jobs < 0 || r.jobs > kMaxJobs)
    throw InputError("--jobs must be in [0, " + std::to_string(kMaxJobs) +
                     "] (0: all cores), got " + std::to_string(r.jobs));
}

namespace {

std::vector<std::string> searchColumns(const model::Spacecraft& sc) {
  const int n = sc.dof();
  std::vector<std::string> cols = {"index", "orientation", "chart"};
  for (int i = 0; i < n; ++i) cols.push_back(sc.layout().columnName(i));
  cols.push_back("Ve_kgm2");
  cols.push_back("grad_norm");
  for (int i = 0; i < n; ++i) cols.push_back("k_eig" + std::to_string(i + 1));
  cols.insert(cols.end(),
              {"k_verdict", "linear_verdict", "max_re_per_rad", "k_negative_coordinates"});
  for (int i = 0; i < n; ++i) cols.push_back("freq" + std::to_string(i + 1) + "_cpo");
  cols.push_back("hits");
  return cols;
}

std::vector<std::string> searchCells(const model::Spacecraft& sc, const an::Equilibrium& e,
                                     int index) {
  const int n = sc.dof();
  const an::StabilityReport& r = e.stability;
  std::vector<std::string> cells = {std::to_string(index), orientationCell(e.orientation),
                                    orientationCell(e.chart)};
  for (int i = 0; i < n; ++i) cells.push_back(numberCell(sc.layout().toColumnUnit(i, e.q[i])));
  cells.push_back(numberCell(e.potential));
  cells.push_back(numberCell(e.gradient_norm));
  for (int i = 0; i < n; ++i) cells.push_back(numberCell(r.k_eigenvalues[i]));
  cells.push_back(an::name(r.k_verdict));
  cells.push_back(an::name(r.linear_verdict));
  cells.push_back(numberCell(r.max_real_part));
  std::string unstable;
  for (const std::string& u : r.k_negative_coordinates)
    unstable += (unstable.empty() ? "" : ",") + u;
  cells.push_back(unstable.empty() ? "-" : unstable);
  for (int i = 0; i < n; ++i)
    cells.push_back(
        i < static_cast<int>(r.frequencies_cpo.size()) ? numberCell(r.frequencies_cpo[i]) : "");
  cells.push_back(std::to_string(e.hits));
  return cells;
}

}  // namespace

std::string countsLine(const EquilibriaRun& r, const analysis::EquilibriumSearch& search,
                       double secs) {
  int k_stable = 0, lin_stable = 0;
  for (const an::Equilibrium& e : search.equilibria) {
    k_stable += e.stability.k_verdict == an::KVerdict::Definite;
    lin_stable += e.stability.linear_verdict == an::LinearVerdict::Stable;
  }
  const std::string stable = " (" + std::to_string(k_stable) + " stable by K, " +
                             std::to_string(lin_stable) + " linearly stable), search " +
                             io::formatNumber(secs) + " s";
  if (r.nominal)
    return "equilibria: the nominal one only (--nominal: Newton steps from the file's initial "
           "state, no search; hits is 1)" +
           stable;
  return "equilibria: " + std::to_string(search.equilibria.size()) + " from " +
         std::to_string(search.candidate_starts) + " symmetric candidates and " +
         std::to_string(search.random_starts) + " random starts in " +
         std::to_string(search.rounds) + " rounds" + stable;
}

analysis::EquilibriumSearch searchOrNominal(const EquilibriaRun& r,
                                            const model::SpacecraftDescription& frozen,
                                            const Eigen::VectorXd& q0) {
  an::SearchOptions so;
  so.starts = r.starts;
  so.seed = r.seed;
  so.random_free_angles = r.random_free_angles;
  if (!r.nominal) return an::searchEquilibria(frozen, so);
  const std::optional<an::Equilibrium> e = an::refineEquilibrium(frozen, q0, so);
  if (!e)
    throw EvaluationError(
        "--nominal: no stationary point reached from the file's initial state (try the search "
        "without --nominal)");
  an::EquilibriumSearch s;
  s.equilibria.push_back(*e);
  s.stable = true;
  return s;
}

namespace {

/// K's eigenvalues that vanish (|k| <= 1e-9 of the largest inertia, M's diagonal: K and M are
/// both in kg m^2): directions along which the equilibrium is not isolated.
int nullDirections(const an::Equilibrium& e) {
  const double scale = e.stability.lin.M.diagonal().cwiseAbs().maxCoeff();
  int n = 0;
  for (const double k : e.stability.k_eigenvalues) n += std::abs(k) <= 1e-9 * scale;
  return n;
}

}  // namespace

std::vector<std::string> searchWarnings(const analysis::EquilibriumSearch& search) {
  // Equilibria on a continuum (K singular) are found anew by every start: one line for all.
  std::vector<int> lone;
  int continuum = 0, flat = 0;
  for (const int i : search.reached_once) {
    const an::Equilibrium& e = search.equilibria[static_cast<size_t>(i)];
    const int zero = nullDirections(e);
    if (zero == 0) lone.push_back(i);
    continuum += zero > 0;
    flat += zero == static_cast<int>(e.stability.k_eigenvalues.size());
  }
  std::vector<std::string> out;
  if (continuum > 1) {
    const std::string n = std::to_string(search.equilibria.size());
    out.push_back(
        flat == continuum
            ? "V_e is the same at every orientation (K vanishes: a sphere, J1 = J2 = J3): every "
              "orientation is an equilibrium; the " +
                  n + " rows are a sample of them"
            : "the equilibria are not isolated: K is singular at " + std::to_string(continuum) +
                  " of the " + n +
                  " found, which lie on continua of equilibria (e.g. a spherical central body "
                  "turning one way and free appendages the other); each start lands on another "
                  "point of one, so the rows are a sample and the search does not end");
  } else {
    if (!search.stable)
      out.push_back(
          "the search hit its cap of rounds while still finding new equilibria: "
          "some may be missing (raise --starts)");
    lone = search.reached_once;
  }
  for (const int i : lone)
    out.push_back("equilibrium " + std::to_string(i + 1) +
                  " was reached by one random start only: others like it may be missing");
  return out;
}

void writeEquilibriaTable(const EquilibriaRun& r, std::ostream& out,
                          std::vector<std::string>* warnings) {
  checkEquilibriaRun(r);
  const io::SpacecraftFile f = io::loadSpacecraftFile(r.file, r.sets);
  const model::Spacecraft nominal(f.description);        // validates
  const model::State s0 = io::initialState(nominal, f);  // the initial coordinates' names
  const model::SpacecraftDescription frozen =
      an::frozenDescription(f.description, r.at_minute * 60.0);
  const auto t0 = std::chrono::steady_clock::now();
  const an::EquilibriumSearch search = searchOrNominal(r, frozen, s0.q);
  const std::vector<an::Equilibrium>& eq = search.equilibria;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const model::Spacecraft sc(frozen);

  std::vector<std::string> meta = equilibriaMetadata(r, f);
  meta.push_back(countsLine(r, search, secs));
  for (const std::string& line : searchColumnNotes()) meta.push_back(line);
  if (warnings)
    for (const std::string& w : searchWarnings(search)) warnings->push_back(w);

  io::TableWriter w(out, meta, searchColumns(sc));
  int index = 0;
  for (const an::Equilibrium& e : eq) {
    ++index;
    const an::StabilityReport& s = e.stability;
    if (r.stable_only && s.k_verdict != an::KVerdict::Definite &&
        s.linear_verdict != an::LinearVerdict::Stable)
      continue;
    w.textRow(searchCells(sc, e, index));
  }
}

}  // namespace dsdsa::run
