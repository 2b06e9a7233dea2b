#pragma once
// Stability charts (thesis Chapter 4, Figures 4-2 to 4-8 in spirit): sweep two
// parameters over a grid and, at each point, classify the nominal equilibrium (the
// stationary point nearest to the nominal state).
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/equilibria.hpp"

namespace dsdsa::analysis {

/// One swept key: from, to (inclusive), count >= 1 values (count 1: `from` only).
struct ChartAxis {
  std::string key;
  double from = 0.0, to = 0.0;
  int count = 1;
  std::vector<double> values() const;
};

/// Parses "KEY=A:B:N"; InputError naming the spec and what was expected.
ChartAxis parseChartAxis(const std::string& spec);

struct ChartPoint {
  double a = 0.0, b = 0.0;
  bool valid = true;  ///< false: the problem was rejected (InputError), e.g. not a physical body
  std::string invalid_reason;
  bool found = false;  ///< the local solve reached a stationary point
  KVerdict k_verdict = KVerdict::Indefinite;
  LinearVerdict linear_verdict = LinearVerdict::Unstable;
  double min_k_eigenvalue = 0.0;  ///< [kg m^2 per rad^2 / m^2]
  Equilibrium equilibrium;
};

/// The problem at one grid point: the frozen description and the nominal coordinates.
using NominalProblem =
    std::function<std::pair<model::SpacecraftDescription, Eigen::VectorXd>(double a, double b)>;

/// Row-major over a (outer) and b (inner). An InputError from `problem` at a grid point
/// marks that point invalid (a swept body may violate the triangle inequality); if every
/// point is invalid the first error is rethrown. Other exceptions propagate (the first by
/// grid index). The grid points run on `jobs` threads (parallelFor); `problem` must be safe
/// to call concurrently. The result does not depend on `jobs`.
std::vector<ChartPoint> stabilityChart(const ChartAxis& a, const ChartAxis& b,
                                       const NominalProblem& problem, const SearchOptions& opt = {},
                                       int jobs = 1);

/// Threads for `jobs`: jobs itself when positive, else std::thread::hardware_concurrency()
/// (at least 1).
int resolveJobs(int jobs);

/// Calls body(0), ..., body(count - 1), each once, on resolveJobs(jobs) threads (no more
/// than count) taking the next index as they finish. Each call must write only its own
/// results. After every thread has finished, the exception of the lowest index that threw
/// (if any) is rethrown, so what propagates does not depend on the scheduling.
void parallelFor(int count, int jobs, const std::function<void(int)>& body);

}  // namespace dsdsa::analysis
