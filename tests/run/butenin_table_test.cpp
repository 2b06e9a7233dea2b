// The dsdsa-butenin table: dsdsa-sim's first columns, readable by io::readTable, the
// rows being the solution at the sampled true anomalies.
#include "run/butenin_table.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "dsdsa_error.hpp"
#include "io/table.hpp"

namespace {

using namespace dsdsa;

TEST(AnalysisButeninTable, SameFirstColumnsAsTheSimulatorAndTheSolutionInTheRows) {
  const auto p = analysis::chapter5Case(2);
  const model::Spacecraft sc(analysis::planarSlewDescription(p));
  const model::State s0 = analysis::planarSlewInitialState(sc, p);
  const analysis::ButeninSolution sol(sc, s0);
  run::ButeninRun run;
  run.theta_end_deg = 30;
  run.step_deg = 0.5;
  std::stringstream out;
  run::writeButeninTable(sol, s0, run, {"dsdsa-butenin test"}, out);
  const io::Table t = io::readTable(out, "table");
  // dsdsa-sim's first columns (run::simColumns): theta, orbit, time, yaw, roll, pitch, mode.
  const std::vector<std::string> first = {"theta_deg", "orbit",     "t_min",  "yaw_deg",
                                          "roll_deg",  "pitch_deg", "u1_x1_m"};
  ASSERT_GE(t.columns.size(), first.size());
  for (size_t i = 0; i < first.size(); ++i) EXPECT_EQ(t.columns[i], first[i]);
  ASSERT_EQ(t.columns.size(), 9u);
  EXPECT_EQ(t.columns[7], "U");
  ASSERT_EQ(t.rows.size(), 61u);
  EXPECT_EQ(t.meta.front(), "dsdsa-butenin test");
  const double kDeg = M_PI / 180;
  for (const auto& r : t.rows) {
    const Eigen::Vector4d x = sol.state(r[0] * kDeg);
    EXPECT_EQ(r[3], 0.0);
    EXPECT_EQ(r[4], 0.0);
    EXPECT_NEAR(r[5], x[0] / kDeg, 1e-9);  // 12 significant digits in the table
    EXPECT_NEAR(r[6], x[1], 1e-12);
    EXPECT_NEAR(r[7], 2 * x[1] / sol.problem().l, 1e-12);  // the thesis' U = 2 u1_x1 / l
    EXPECT_NEAR(r[1], r[0] / 360.0, 1e-12);         // circular orbit: orbit = theta / 360 deg
    EXPECT_NEAR(r[2], r[1] * 5400.0 / 60.0, 1e-9);  // period 90 min
  }
  EXPECT_NEAR(t.rows.front()[5], 5.7, 1e-9);   // Case 2: psi(0) = 5.7 deg
  EXPECT_NEAR(t.rows.front()[7], 0.1, 1e-12);  // Case 2: U(0) = 0.1
  EXPECT_NEAR(t.rows.back()[8], 30.0, 1e-9);   // alpha after the slew
  // The end is included when it is not a multiple of the step.
  run.theta_end_deg = 1.2;
  std::stringstream out2;
  run::writeButeninTable(sol, s0, run, {}, out2);
  const io::Table t2 = io::readTable(out2, "table2");
  ASSERT_EQ(t2.rows.size(), 4u);
  EXPECT_NEAR(t2.rows.back()[0], 1.2, 1e-12);
}

TEST(AnalysisButeninTable, RefusesANonPositiveStep) {
  const auto p = analysis::chapter5Case(1);
  const model::Spacecraft sc(analysis::planarSlewDescription(p));
  const model::State s0 = analysis::planarSlewInitialState(sc, p);
  const analysis::ButeninSolution sol(sc, s0);
  run::ButeninRun run;
  run.step_deg = 0;
  std::stringstream out;
  EXPECT_THROW(run::writeButeninTable(sol, s0, run, {}, out), InputError);
  EXPECT_TRUE(out.str().empty());
}

// Issue 12: a step of 1e-300 deg or a span of 1e308 deg overflowed the row count (a crash);
// both are bad input before anything is written.
TEST(AnalysisButeninTable, RefusesAbsurdSpansAndSteps) {
  const auto p = analysis::chapter5Case(1);
  const model::Spacecraft sc(analysis::planarSlewDescription(p));
  const model::State s0 = analysis::planarSlewInitialState(sc, p);
  const analysis::ButeninSolution sol(sc, s0);
  for (const auto& [end, step] : {std::pair{360.0, 1e-300}, std::pair{1e308, 1.0},
                                  std::pair{1e308, 1e307}, std::pair{0.0, 1.0}}) {
    run::ButeninRun run;
    run.theta_end_deg = end;
    run.step_deg = step;
    std::stringstream out;
    EXPECT_THROW(run::writeButeninTable(sol, s0, run, {}, out), InputError) << end << " " << step;
    EXPECT_TRUE(out.str().empty());
  }
}

}  // namespace
