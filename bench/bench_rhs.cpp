// Right-hand-side evaluations (M and f by AD, then q'' = M^-1 f) per second for the
// spacecraft of bench_cases.hpp (the Shuttle reference, 7 DOF; the SFU deployment, 5 DOF;
// 10 beams x 2 modes, 47 DOF) and the growth with appendages and modes; the point-by-point
// reference route for the ratio.
#include <benchmark/benchmark.h>

#include "bench_cases.hpp"
#include "dynamics/equations.hpp"

namespace {

using namespace dsdsa;
using bench::someState;
using bench::synthetic;

void runRhs(benchmark::State& state, const model::SpacecraftDescription& d) {
  const model::Spacecraft sc(d);
  const model::State s = someState(sc);
  for (auto _ : state) benchmark::DoNotOptimize(dynamics::accelerations(sc, s));
  state.counters["dof"] = sc.dof();
  state.counters["evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// The same spacecraft through the point-by-point reference route (M and f only).
void runPointwise(benchmark::State& state, const model::SpacecraftDescription& d) {
  const model::Spacecraft sc(d);
  const model::State s = someState(sc);
  for (auto _ : state) benchmark::DoNotOptimize(dynamics::equationsOfMotionPointwise(sc, s));
  state.counters["dof"] = sc.dof();
}

void BM_RhsSfu(benchmark::State& st) { runRhs(st, testing::sfu('B')); }
void BM_PointwiseSfu(benchmark::State& st) { runPointwise(st, testing::sfu('B')); }
void BM_PointwiseShuttle(benchmark::State& st) {
  runPointwise(st, testing::shuttle(30 * testing::kDeg));
}
void BM_RhsShuttle(benchmark::State& st) { runRhs(st, testing::shuttle(30 * testing::kDeg)); }
void BM_RhsShuttleReference(benchmark::State& st) { runRhs(st, bench::shuttleReference()); }
void BM_RhsSfuDeployment(benchmark::State& st) { runRhs(st, bench::sfuDeployment()); }
void BM_RhsArray47(benchmark::State& st) { runRhs(st, bench::array47()); }
void BM_RhsSynthetic(benchmark::State& st) {
  runRhs(st, synthetic(static_cast<int>(st.range(0)), static_cast<int>(st.range(1))));
}

BENCHMARK(BM_RhsSfu)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RhsShuttle)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RhsShuttleReference)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RhsSfuDeployment)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RhsArray47)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PointwiseSfu)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PointwiseShuttle)->Unit(benchmark::kMicrosecond);
// Growth with appendages (1 mode each way) and with modes (one appendage).
BENCHMARK(BM_RhsSynthetic)
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({5, 1})
    ->Args({10, 1})
    ->Args({1, 4})
    ->Args({1, 8})
    ->Args({10, 2})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
