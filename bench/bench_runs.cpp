// Whole runs of thesis cases through run::simulate (what dsdsa-sim does): wall time and
// evaluations of the equations of motion, at two tolerances.
//   cmake -DDSDSA_BENCH=ON ... && build/bench/bench_runs
// The goal rows of issue 13 are the *Defaults entries: the files' own settings (method auto,
// fast_modes auto), the SFU retrievals also with run.fast_modes = "quasi-static", and 10 beams
// x 4 modes.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "bench_cases.hpp"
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

/// A file with its own [run] settings, `fast_modes` "auto", "resolved" or "quasi-static".
void runDefaults(benchmark::State& state, const std::string& file, const std::string& fast_modes) {
  const auto f = dsdsa::io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR "/") + file);
  dsdsa::io::RunSettings r = f.run;
  r.fast_modes = fast_modes;
  long rhs = 0;
  for (auto _ : state) {
    const auto res = dsdsa::run::simulate(f, r);
    if (res.stopped) state.SkipWithError(res.stop_reason.c_str());
    rhs = res.rhs_evaluations;
    benchmark::DoNotOptimize(res.rows.data());
  }
  state.counters["rhs"] = static_cast<double>(rhs);
}

void Case1Defaults(benchmark::State& s) { runDefaults(s, "data/ch5/case1.toml", "resolved"); }
void ShuttleReferenceDefaults(benchmark::State& s) {
  runDefaults(s, "data/ch6/shuttle/reference.toml", "resolved");
}
// The retrievals exactly as `dsdsa-sim FILE` runs them (issue 13: <= 100k evaluations, < 5 s).
void Fig611Defaults(benchmark::State& s) { runDefaults(s, "data/ch6/sfu/fig6-11.toml", "auto"); }
void Fig612bDefaults(benchmark::State& s) { runDefaults(s, "data/ch6/sfu/fig6-12b.toml", "auto"); }
void Fig611QuasiStatic(benchmark::State& s) {
  runDefaults(s, "data/ch6/sfu/fig6-11.toml", "quasi-static");
}
void Fig612bQuasiStatic(benchmark::State& s) {
  runDefaults(s, "data/ch6/sfu/fig6-12b.toml", "quasi-static");
}

/// 10 Shuttle beams x 4 modes (2 each way), slews held: 43 DOF, circular orbit, one orbit
/// from pitch 0.05 rad with the first beam's first mode at 1 cm; Arg 0: resolved (Auto),
/// 1: quasi-static above 100 times the orbital rate.
void TenBeamsFourModesOneOrbit(benchmark::State& state) {
  auto d = dsdsa::bench::synthetic(10, 2);
  for (auto& a : d.appendages) a.slew[0].mode = dsdsa::model::AxisMode::Held;
  const dsdsa::model::Spacecraft sc(d);
  dsdsa::model::State s0;
  s0.q = Eigen::VectorXd::Zero(sc.dof());
  s0.qd = Eigen::VectorXd::Zero(sc.dof());
  s0.q[2] = 0.05;
  s0.q[3] = 0.01;
  dsdsa::io::RunSettings r;
  r.theta_end_deg = 360.0;
  r.fast_modes = state.range(0) == 1 ? "quasi-static" : "resolved";
  long rhs = 0;
  for (auto _ : state) {
    const auto res = dsdsa::run::simulate(sc, s0, r);
    if (res.stopped) state.SkipWithError(res.stop_reason.c_str());
    rhs = res.rhs_evaluations;
    benchmark::DoNotOptimize(res.rows.data());
  }
  state.counters["rhs"] = static_cast<double>(rhs);
  state.counters["dof"] = sc.dof();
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

BENCHMARK(Case1Defaults)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(ShuttleReferenceDefaults)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(Fig611Defaults)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(Fig612bDefaults)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(Fig611QuasiStatic)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(Fig612bQuasiStatic)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(TenBeamsFourModesOneOrbit)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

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
