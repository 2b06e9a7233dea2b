#include "analysis/periodic_chart.hpp"

#include <exception>

#include "dsdsa_error.hpp"

namespace dsdsa::analysis {

std::vector<PeriodicChartPoint> periodicChart(const ChartAxis& eccentricity, const ChartAxis& key,
                                              const PeriodicProblem& problem,
                                              const PeriodicOptions& opt) {
  const std::vector<double> es = eccentricity.values(), ks = key.values();
  for (size_t i = 1; i < es.size(); ++i)
    if (es[i] < es[i - 1]) throw InputError("periodic chart: eccentricities must ascend");
  std::vector<PeriodicChartPoint> out(es.size() * ks.size());
  std::exception_ptr first_error;
  bool any_valid = false;
  for (size_t j = 0; j < ks.size(); ++j) {
    for (size_t i = 0; i < es.size(); ++i) {
      out[i * ks.size() + j].eccentricity = es[i];
      out[i * ks.size() + j].key = ks[j];
    }
    std::vector<PeriodicSolution> sols;
    try {
      const auto [d, q0] = problem(ks[j]);
      any_valid = true;
      const std::optional<Equilibrium> eq = refineEquilibrium(circularDescription(d), q0);
      if (!eq) continue;
      for (size_t i = 0; i < es.size(); ++i) out[i * ks.size() + j].found = true;
      sols = continuePeriodicSolutions(d, *eq, es, opt);
    } catch (const InputError& err) {
      if (!first_error) first_error = std::current_exception();
      for (size_t i = 0; i < es.size(); ++i) {
        out[i * ks.size() + j].valid = false;
        out[i * ks.size() + j].invalid_reason = err.what();
      }
      continue;
    }
    for (size_t i = 0; i < es.size(); ++i) {
      PeriodicChartPoint& pt = out[i * ks.size() + j];
      pt.solution = sols[i];
      pt.converged = sols[i].converged;
      pt.max_abs_multiplier = sols[i].floquet.max_abs_multiplier;
      pt.verdict = pt.converged ? sols[i].floquet.verdict : FloquetVerdict::Unstable;
    }
  }
  if (!any_valid && first_error) std::rethrow_exception(first_error);
  return out;
}

}  // namespace dsdsa::analysis
