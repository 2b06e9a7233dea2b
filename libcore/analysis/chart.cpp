#include "analysis/chart.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <thread>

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

int resolveJobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void parallelFor(int count, int jobs, const std::function<void(int)>& body) {
  if (count <= 0) return;
  const int threads = std::min(count, resolveJobs(jobs));
  std::vector<std::exception_ptr> errors(static_cast<size_t>(count));
  std::atomic<int> next{0};
  auto worker = [&]() {
    for (int i = next++; i < count; i = next++) {
      try {
        body(i);
      } catch (...) {
        errors[static_cast<size_t>(i)] = std::current_exception();
      }
    }
  };
  if (threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<size_t>(threads));
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

std::vector<ChartPoint> stabilityChart(const ChartAxis& a, const ChartAxis& b,
                                       const NominalProblem& problem, const SearchOptions& opt,
                                       int jobs) {
  const std::vector<double> va = a.values(), vb = b.values();
  const int nb = static_cast<int>(vb.size());
  std::vector<ChartPoint> out(va.size() * vb.size());
  parallelFor(static_cast<int>(out.size()), jobs, [&](int i) {
    ChartPoint& p = out[static_cast<size_t>(i)];
    p.a = va[static_cast<size_t>(i / nb)];
    p.b = vb[static_cast<size_t>(i % nb)];
    std::optional<Equilibrium> e;
    try {
      const auto [desc, q0] = problem(p.a, p.b);
      e = refineEquilibrium(desc, q0, opt);
    } catch (const InputError& err) {
      p.valid = false;
      p.invalid_reason = err.what();
      return;
    }
    if (e) {
      p.found = true;
      p.k_verdict = e->stability.k_verdict;
      p.linear_verdict = e->stability.linear_verdict;
      p.min_k_eigenvalue = e->stability.k_eigenvalues.minCoeff();
      p.equilibrium = *e;
    }
  });
  const bool any_valid =
      std::any_of(out.begin(), out.end(), [](const ChartPoint& p) { return p.valid; });
  if (!out.empty() && !any_valid) throw InputError(out.front().invalid_reason);
  return out;
}

}  // namespace dsdsa::analysis
