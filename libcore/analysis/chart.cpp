#include "analysis/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "dsdsa_error.hpp"

namespace dsdsa::analysis {

std::vector<double> ChartAxis::values() const {
  std::vector<double> v;
  for (int i = 0; i < count; ++i)
    v.push_back(count == 1 ? from : from + (to - from) * i / (count - 1));
  return v;
}

ChartAxis parseChartAxis(const std::string& spec) {
  const std::string expect =
      "--chart '" + spec + "': expected KEY=FROM:TO:COUNT, e.g. central_body.j1_kgm2=400:900:26";
  const size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(expect);
  ChartAxis ax;
  ax.key = spec.substr(0, eq);
  const std::string rest = spec.substr(eq + 1);
  const size_t c1 = rest.find(':'), c2 = c1 == std::string::npos ? c1 : rest.find(':', c1 + 1);
  if (c2 == std::string::npos) throw InputError(expect);
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v))
      throw InputError(expect + " ('" + s + "' is not a number)");
    return v;
  };
  ax.from = number(rest.substr(0, c1));
  ax.to = number(rest.substr(c1 + 1, c2 - c1 - 1));
  const double n = number(rest.substr(c2 + 1));
  if (n < 1 || n > 10000 || n != std::floor(n))
    throw InputError(expect + " (COUNT must be an integer in [1, 10000])");
  ax.count = static_cast<int>(n);
  return ax;
}

std::vector<ChartPoint> stabilityChart(const ChartAxis& a, const ChartAxis& b,
                                       const NominalProblem& problem, const SearchOptions& opt) {
  std::vector<ChartPoint> out;
  for (double va : a.values())
    for (double vb : b.values()) {
      ChartPoint p;
      p.a = va;
      p.b = vb;
      std::optional<Equilibrium> e;
      try {
        const auto [desc, q0] = problem(va, vb);
        e = refineEquilibrium(desc, q0, opt);
      } catch (const InputError& err) {
        p.valid = false;
        p.invalid_reason = err.what();
        out.push_back(p);
        continue;
      }
      if (e) {
        p.found = true;
        p.k_verdict = e->stability.k_verdict;
        p.linear_verdict = e->stability.linear_verdict;
        p.min_k_eigenvalue = e->stability.k_eigenvalues.minCoeff();
        p.equilibrium = *e;
      }
      out.push_back(p);
    }
  const bool any_valid =
      std::any_of(out.begin(), out.end(), [](const ChartPoint& p) { return p.valid; });
  if (!out.empty() && !any_valid) throw InputError(out.front().invalid_reason);
  return out;
}

}  // namespace dsdsa::analysis
