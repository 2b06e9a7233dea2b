// Whole runs of thesis cases through run::simulate (what dsdsa-sim does): wall time and
// evaluations of the equations of motion, at two tolerances.
//   cmake -DDSDSA_BENCH=ON ... && build/bench/bench_runs
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "run/sim_run.hpp"

namespace {

void run(benchmark::State& state, const std::string& file, double theta_end_deg) {
  const auto f = dsdsa::io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR "/") + file);
  dsdsa::io::RunSettings r = f.run;
  r.theta_end_deg = theta_end_deg;
  r.step_deg = 1.0;
  r.rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  r.atol = state.range(0) == 7 ? 1e-10 : 1e-12;  // Chapter 6's figures: rtol 1e-7, atol 1e-10
  long rhs = 0;
  for (auto _ : state) {
    const auto res = dsdsa::run::simulate(f, r);
    if (res.stopped) state.SkipWithError(res.stop_reason.c_str());
    rhs = res.rhs_evaluations;
    benchmark::DoNotOptimize(res.rows.data());
  }
  state.counters["rhs"] = static_cast<double>(rhs);
  state.counters["s_per_rhs"] =
      benchmark::Counter(static_cast<double>(rhs), benchmark::Counter::kIsIterationInvariantRate |
                                                       benchmark::Counter::kInvert);
}

void Case1To30(benchmark::State& s) { run(s, "data/ch5/case1.toml", 30); }
void Case1To360(benchmark::State& s) { run(s, "data/ch5/case1.toml", 360); }
void SfuDeploymentA180(benchmark::State& s) { run(s, "data/ch6/sfu/fig6-06a.toml", 180); }
// The SFU's paddle retrievals to 1 m (method auto: CVODE BDF; rkf78 took 5.1M evaluations).
void Fig611Retrieval(benchmark::State& s) { run(s, "data/ch6/sfu/fig6-11.toml", 180); }
void Fig612bRetrieval(benchmark::State& s) { run(s, "data/ch6/sfu/fig6-12b.toml", 180); }
void ShuttleReference5Orbits(benchmark::State& s) {
  run(s, "data/ch6/shuttle/reference.toml", 1800);
}

// Arg: -log10(rtol).
BENCHMARK(Fig611Retrieval)->Arg(7)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(Fig612bRetrieval)->Arg(7)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(Case1To30)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(Case1To360)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(SfuDeploymentA180)
    ->Arg(8)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(ShuttleReference5Orbits)
    ->Arg(8)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
