// Heap allocations per right-hand side: none after the first call (issue 14), and a run's
// memory independent of its number of rows (issue 12). This test executable's malloc, calloc,
// realloc and free count every allocation and the live bytes (operator new and Eigen's
// aligned allocations both come through malloc) and forward to glibc's. Not under the
// sanitizers, which replace the allocator themselves.
#include <gtest/gtest.h>
#include <malloc.h>

#include <atomic>
#include <cstddef>

#include "dynamics/equations.hpp"
#include "io/spacecraft_file.hpp"
#include "run/sim_run.hpp"
#include "support/fixtures.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define DSDSA_COUNT_ALLOCATIONS 0
#else
#define DSDSA_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<long> g_allocations{0};
std::atomic<long> g_live_bytes{0}, g_peak_live_bytes{0};
}  // namespace

#if DSDSA_COUNT_ALLOCATIONS
namespace {
void addLive(long bytes) {
  const long live = g_live_bytes += bytes;
  long peak = g_peak_live_bytes.load();
  while (live > peak && !g_peak_live_bytes.compare_exchange_weak(peak, live)) {
  }
}
long usable(void* p) { return p ? static_cast<long>(malloc_usable_size(p)) : 0; }
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);
void* malloc(std::size_t size) {
  ++g_allocations;
  void* p = __libc_malloc(size);
  addLive(usable(p));
  return p;
}
void* calloc(std::size_t count, std::size_t size) {
  ++g_allocations;
  void* p = __libc_calloc(count, size);
  addLive(usable(p));
  return p;
}
void* realloc(void* p, std::size_t size) {
  ++g_allocations;
  const long before = usable(p);
  void* q = __libc_realloc(p, size);
  if (q || size == 0) addLive(usable(q) - before);
  return q;
}
void free(void* p) {
  g_live_bytes -= usable(p);
  __libc_free(p);
}
}
#endif

namespace dsdsa {
namespace {

model::State someState(const model::Spacecraft& sc, double theta) {
  model::State s;
  s.theta = theta;
  s.q = Eigen::VectorXd::LinSpaced(sc.dof(), -0.1, 0.1);
  s.qd = Eigen::VectorXd::LinSpaced(sc.dof(), 0.05, -0.05);
  return s;
}

/// Allocations of `count` right-hand sides after a first call (into reused outputs), then
/// of `count` evaluations of M and f after theirs.
long allocationsPerRhs(const model::Spacecraft& sc, int count) {
  model::State s = someState(sc, 0.3);
  Eigen::VectorXd qdd;
  dynamics::accelerations(sc, s, {}, qdd);
  long before = g_allocations.load();
  for (int k = 0; k < count; ++k) {
    s.theta = 0.3 + 1e-3 * k;
    s.q[0] = 0.01 * k;
    dynamics::accelerations(sc, s, {}, qdd);
  }
  long allocations = g_allocations.load() - before;
  dynamics::Equations eq;
  dynamics::equationsOfMotion(sc, s, {}, eq);
  before = g_allocations.load();
  for (int k = 0; k < count; ++k) {
    s.theta = 0.2 - 1e-3 * k;
    dynamics::equationsOfMotion(sc, s, {}, eq);
  }
  return allocations + g_allocations.load() - before;
}

TEST(Allocations, CounterSeesAllocations) {
  if (!DSDSA_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under the sanitizers";
  const long before = g_allocations.load();
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(100);
  EXPECT_GT(g_allocations.load(), before);
  EXPECT_EQ(v.size(), 100);
}

TEST(Allocations, NoneAfterTheFirstRhsShuttle) {
  if (!DSDSA_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under the sanitizers";
  const model::Spacecraft sc(testing::shuttle(30 * testing::kDeg));
  EXPECT_EQ(allocationsPerRhs(sc, 20), 0);
}

TEST(Allocations, NoneAfterTheFirstRhsSfuDeployment) {
  if (!DSDSA_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under the sanitizers";
  const auto f =
      io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/data/ch6/sfu/fig6-06a.toml");
  const model::Spacecraft sc(f.description);
  EXPECT_EQ(allocationsPerRhs(sc, 20), 0);
}

TEST(Allocations, NoneAfterTheFirstRhsTiltedSections) {
  if (!DSDSA_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under the sanitizers";
  // Two beams with section inertia and different numbers of modes (docs/model.md section 2.5):
  // the tilted sections' scratch is shared and must not reallocate from one to the other.
  model::SpacecraftDescription d = testing::shuttle(30 * testing::kDeg);
  model::Appendage& a = d.appendages[0];
  a.torsion_modes = 2;
  a.gj_nm2 = 2000.0;
  a.polar_inertia_kgm = 3.0;
  model::Appendage b = a;
  b.name = "second";
  b.modes_x = 1;
  b.modes_y = 0;
  b.torsion_modes = 0;
  b.hinge_body_m = {-1.0, 0.0, 0.0};
  d.appendages.push_back(b);
  const model::Spacecraft sc(d);
  EXPECT_EQ(allocationsPerRhs(sc, 20), 0);
}

TEST(Allocations, NoneAfterTheFirstRhsShuttleReferenceFile) {
  if (!DSDSA_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under the sanitizers";
  const auto f =
      io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/data/ch6/shuttle/reference.toml");
  const model::Spacecraft sc(f.description);
  EXPECT_EQ(allocationsPerRhs(sc, 20), 0);
}

/// The peak of the live heap above its level at the start, over a streamed dsdsa-sim run of
/// the Shuttle reference file with `rows` rows (each dropped as it comes).
long peakBytesOfRun(const io::SpacecraftFile& f, long rows) {
  io::RunSettings run = f.run;
  run.step_deg = 0.01;
  run.theta_end_deg = run.step_deg * static_cast<double>(rows - 1);
  run::SimStreaming stream;
  long seen = 0;
  stream.row = [&seen](const std::vector<double>&) { ++seen; };
  const long base = g_live_bytes.load();
  g_peak_live_bytes = base;
  const run::SimResult r =
      run::simulateStreaming(*f.spacecraft, io::initialState(*f.spacecraft, f), run, stream);
  EXPECT_FALSE(r.stopped) << r.stop_reason;
  EXPECT_EQ(seen, rows);
  return g_peak_live_bytes.load() - base;
}

/// A run's memory does not grow with its rows: the samples are a rule, the rows stream out.
/// 100 times the rows (2 x 10^5) may not add 8 bytes a row (one stored double each).
TEST(Allocations, RunMemoryIndependentOfTheRowCount) {
  if (!DSDSA_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under the sanitizers";
  const auto f =
      io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/data/ch6/shuttle/reference.toml");
  const long few = 2000, many = 200000;
  const long small = peakBytesOfRun(f, few);
  const long large = peakBytesOfRun(f, many);
  EXPECT_GT(small, 0);  // the counter sees the run's working memory
  EXPECT_LT(large - small, 8 * (many - few) / 100)
      << "peak " << small << " B for " << few << " rows, " << large << " B for " << many;
}

/// The value-returning interface allocates only what it returns.
TEST(Allocations, ValueInterfaceAllocatesOnlyItsResult) {
  if (!DSDSA_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under the sanitizers";
  const model::Spacecraft sc(testing::shuttle(30 * testing::kDeg));
  const model::State s = someState(sc, 0.3);
  (void)dynamics::accelerations(sc, s);
  const long before = g_allocations.load();
  const Eigen::VectorXd qdd = dynamics::accelerations(sc, s);
  EXPECT_EQ(g_allocations.load() - before, 1);
  EXPECT_TRUE(qdd.allFinite());
}

/// A mass matrix that is not positive definite stops the evaluation with the state named.
TEST(Allocations, SingularMassMatrixNamesTheState) {
  // A thin beam free to slew about its own axis has no inertia about it when undeflected.
  model::SpacecraftDescription d = testing::shuttle(0.0, 0.0);
  d.appendages[0].slew[2].mode = model::AxisMode::Free;
  const model::Spacecraft sc(d);
  model::State s;
  s.theta = 0.5;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  try {
    (void)dynamics::accelerations(sc, s);
    FAIL() << "expected EvaluationError";
  } catch (const EvaluationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not positive definite"), std::string::npos) << what;
    EXPECT_NE(what.find("theta = 28.6478"), std::string::npos) << what;
    EXPECT_NE(what.find("alpha1_z_deg = 0"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace dsdsa
