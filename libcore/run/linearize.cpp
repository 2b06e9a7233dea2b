#include "run/linearize.hpp"

#include <cmath>

#include "analysis/equilibria.hpp"
#include "analysis/equivalent_potential.hpp"
#include "dsdsa_error.hpp"
#include "run/equilibria_table.hpp"

namespace dsdsa::run {

namespace an = analysis;

LinearModel linearizeFile(const io::SpacecraftFile& f, const LinearizeSettings& s) {
  if (!std::isfinite(s.at_minute) || s.at_minute < 0)
    throw InputError("--at-minute must be a finite time >= 0 [min]");
  if (s.equilibrium < 0) throw InputError("--equilibrium must be >= 0");
  checkStarts(s.starts);  // as dsdsa-equilibria's
  const model::Spacecraft nominal(f.description);
  const model::State s0 = io::initialState(nominal, f);
  const model::SpacecraftDescription frozen = an::frozenDescription(f.description, s.at_minute * 60.0);
  an::requireEquilibriumProblem(model::Spacecraft(frozen));
  std::optional<an::Equilibrium> eq;
  if (s.equilibrium == 0) {
    eq = an::refineEquilibrium(frozen, s0.q);
    if (!eq) throw EvaluationError("no equilibrium near the file's initial state");
  } else {
    an::SearchOptions so;
    so.starts = s.starts;
    so.seed = s.seed;
    const std::vector<an::Equilibrium> all = an::findEquilibria(frozen, so);
    if (s.equilibrium > static_cast<int>(all.size()))
      throw InputError("--equilibrium " + std::to_string(s.equilibrium) + ": the search found " +
                       std::to_string(all.size()) + " equilibria");
    eq = all[static_cast<size_t>(s.equilibrium - 1)];
  }
  const model::Spacecraft sc(an::withChart(frozen, eq->chart));
  const model::State at{0.0, eq->q, Eigen::VectorXd::Zero(sc.dof())};
  return {an::stateSpace(sc, at, s.inputs), "equilibrium " + an::orientationName(eq->orientation) +
                                               " (chart " + an::orientationName(eq->chart) + ")"};
}

}  // namespace dsdsa::run
