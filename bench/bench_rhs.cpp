// Right-hand-side evaluations (M and f by AD, then q'' = M^-1 f) per second for the SFU
// (5 DOF), the Shuttle beam (7 DOF) and a synthetic 10-appendage spacecraft (~40 DOF);
// the point-by-point reference route for the ratio.
#include <benchmark/benchmark.h>

#include "../tests/dynamics/fixtures.hpp"
#include "dynamics/equations.hpp"

namespace {

using namespace dsdsa;

model::State someState(const model::Spacecraft& sc) {
  model::State s;
  s.theta = 0.3;
  s.q = Eigen::VectorXd::LinSpaced(sc.dof(), -0.1, 0.1);
  s.qd = Eigen::VectorXd::LinSpaced(sc.dof(), 0.05, -0.05);
  return s;
}

model::SpacecraftDescription synthetic(int appendages, int modes_each_way) {
  model::SpacecraftDescription d = testing::shuttle(0.0, 0.0);
  const model::Appendage beam = d.appendages[0];
  d.appendages.clear();
  for (int i = 0; i < appendages; ++i) {
    model::Appendage a = beam;
    a.modes_x = a.modes_y = modes_each_way;
    const double ang = 2 * M_PI * i / appendages;
    a.hinge_body_m = {2 * std::cos(ang), 2 * std::sin(ang), 0.5 * i};
    a.nominal_orientation = testing::rotZ(ang) * testing::rotY(M_PI / 2);
    a.slew[2].mode = i % 3 == 0 ? model::AxisMode::Free : model::AxisMode::Held;
    d.appendages.push_back(a);
  }
  return d;
}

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
void BM_RhsSynthetic(benchmark::State& st) {
  runRhs(st, synthetic(static_cast<int>(st.range(0)), static_cast<int>(st.range(1))));
}

BENCHMARK(BM_RhsSfu)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RhsShuttle)->Unit(benchmark::kMicrosecond);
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
