#pragma once
// Floquet stability charts in eccentricity against a parameter (issue 17; the classic
// pitch-libration charts of Zlatoustov et al. 1964 and Modi and Brereton, for any
// spacecraft): at each key value the nominal equilibrium of the circular orbit is
// continued in e through the chart's eccentricities (one continuation per key value).
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <utility>

#include "analysis/chart.hpp"
#include "analysis/periodic.hpp"

namespace dsdsa::analysis {

struct PeriodicChartPoint {
  double eccentricity = 0.0, key = 0.0;
  bool valid = true;  ///< false: the problem was rejected (InputError)
  std::string invalid_reason;
  bool found = false;      ///< the nominal equilibrium was found (refineEquilibrium)
  bool converged = false;  ///< the continuation reached this e
  double max_abs_multiplier = 0.0;
  FloquetVerdict verdict = FloquetVerdict::Unstable;  ///< Unstable too when not converged
  PeriodicSolution solution;
};

/// The problem at one key value: the frozen description (its e is ignored) and the
/// nominal coordinates the circular-orbit equilibrium is refined from.
using PeriodicProblem =
    std::function<std::pair<model::SpacecraftDescription, Eigen::VectorXd>(double key)>;

/// Row-major over the eccentricities (outer, the values of `eccentricity`, ascending)
/// and the key (inner), like stabilityChart. An InputError from `problem` marks that key's
/// points invalid; if every key is invalid the first error is rethrown. The key values'
/// continuations run on `jobs` threads (parallelFor; `problem` must be safe to call
/// concurrently); the result does not depend on `jobs`.
std::vector<PeriodicChartPoint> periodicChart(const ChartAxis& eccentricity, const ChartAxis& key,
                                              const PeriodicProblem& problem,
                                              const PeriodicOptions& opt = {}, int jobs = 1);

/// The problem of continuation i (as PeriodicProblem, by index).
using IndexedPeriodicProblem =
    std::function<std::pair<model::SpacecraftDescription, Eigen::VectorXd>(int i)>;

/// `count` independent continuations, each of the nominal equilibrium of problem(i)
/// through the ascending `eccentricities`: result[i][k] at eccentricities[k] (key = i).
/// InputError from problem(i) marks continuation i invalid; if all are, the first error is
/// rethrown. On `jobs` threads; the result does not depend on `jobs`.
std::vector<std::vector<PeriodicChartPoint>> periodicContinuations(
    int count, const IndexedPeriodicProblem& problem, const std::vector<double>& eccentricities,
    const PeriodicOptions& opt = {}, int jobs = 1);

}  // namespace dsdsa::analysis
