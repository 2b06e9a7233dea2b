#include "analysis/periodic_chart.hpp"

#include <exception>

#include "dsdsa_error.hpp"

namespace dsdsa::analysis {

namespace {

/// Continuation i through `es` (its points' key is i; the caller sets it).
std::vector<PeriodicChartPoint> oneContinuation(const IndexedPeriodicProblem& problem, int i,
                                                const std::vector<double>& es,
                                                const PeriodicOptions& opt) {
  std::vector<PeriodicChartPoint> out(es.size());
  for (size_t k = 0; k < es.size(); ++k) {
    out[k].eccentricity = es[k];
    out[k].key = i;
  }
  std::vector<PeriodicSolution> sols;
  try {
    const auto [d, q0] = problem(i);
    const std::optional<Equilibrium> eq = refineEquilibrium(circularDescription(d), q0);
    if (!eq) return out;
    for (PeriodicChartPoint& p : out) p.found = true;
    sols = continuePeriodicSolutions(d, *eq, es, opt);
  } catch (const InputError& err) {
    for (PeriodicChartPoint& p : out) {
      p.valid = false;
      p.invalid_reason = err.what();
    }
    return out;
  }
  for (size_t k = 0; k < es.size(); ++k) {
    PeriodicChartPoint& pt = out[k];
    pt.solution = sols[k];
    pt.converged = sols[k].converged;
    pt.max_abs_multiplier = sols[k].floquet.max_abs_multiplier;
    pt.verdict = pt.converged ? sols[k].floquet.verdict : FloquetVerdict::Unstable;
  }
  return out;
}

}  // namespace

std::vector<std::vector<PeriodicChartPoint>> periodicContinuations(
    int count, const IndexedPeriodicProblem& problem, const std::vector<double>& eccentricities,
    const PeriodicOptions& opt, int jobs) {
  for (size_t i = 1; i < eccentricities.size(); ++i)
    if (eccentricities[i] < eccentricities[i - 1])
      throw InputError("periodic chart: eccentricities must ascend");
  std::vector<std::vector<PeriodicChartPoint>> out(static_cast<size_t>(count));
  parallelFor(count, jobs, [&](int i) {
    out[static_cast<size_t>(i)] = oneContinuation(problem, i, eccentricities, opt);
  });
  for (const std::vector<PeriodicChartPoint>& c : out)
    if (c.empty() || c.front().valid) return out;
  for (const std::vector<PeriodicChartPoint>& c : out)
    if (!c.empty()) throw InputError(c.front().invalid_reason);
  return out;
}

std::vector<PeriodicChartPoint> periodicChart(const ChartAxis& eccentricity, const ChartAxis& key,
                                              const PeriodicProblem& problem,
                                              const PeriodicOptions& opt, int jobs) {
  const std::vector<double> es = eccentricity.values(), ks = key.values();
  const std::vector<std::vector<PeriodicChartPoint>> cont = periodicContinuations(
      static_cast<int>(ks.size()), [&](int j) { return problem(ks[static_cast<size_t>(j)]); }, es,
      opt, jobs);
  std::vector<PeriodicChartPoint> out(es.size() * ks.size());
  for (size_t j = 0; j < ks.size(); ++j)
    for (size_t i = 0; i < es.size(); ++i) {
      PeriodicChartPoint& p = out[i * ks.size() + j];
      p = cont[j][i];
      p.key = ks[j];
    }
  return out;
}

}  // namespace dsdsa::analysis
