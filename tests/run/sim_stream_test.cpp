// run::simulateStreaming: the rows as they come, none kept, and an early end on the interrupt
// flag (issue 12: dsdsa-sim streams, Ctrl-C keeps the rows so far).
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>

#include "run/sim_run.hpp"

namespace dsdsa {
namespace {

io::SpacecraftFile caseFile() {
  return io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/data/ch5/case1.toml");
}

io::RunSettings shortRun(const io::SpacecraftFile& f) {
  io::RunSettings r = f.run;
  r.theta_end_deg = 3.0;
  r.step_deg = 0.5;
  return r;
}

// The streamed rows are simulate's rows, digit for digit; none is kept.
TEST(SimStreaming, TheRowsAreSimulatesRowsAndNoneIsKept) {
  const io::SpacecraftFile f = caseFile();
  const model::Spacecraft& sc = *f.spacecraft;
  const io::RunSettings r = shortRun(f);
  const run::SimResult all = run::simulate(f, r);
  std::vector<std::vector<double>> seen;
  run::SimStreaming stream;
  stream.row = [&](const std::vector<double>& row) { seen.push_back(row); };
  const run::SimResult s = run::simulateStreaming(sc, io::initialState(sc, f), r, stream);
  ASSERT_EQ(all.rows.size(), 7u);
  EXPECT_TRUE(s.rows.empty());
  EXPECT_EQ(s.row_count, 7);
  ASSERT_EQ(seen.size(), all.rows.size());
  for (size_t k = 0; k < seen.size(); ++k) {
    ASSERT_EQ(seen[k].size(), all.rows[k].size());
    for (size_t c = 0; c < seen[k].size(); ++c) {
      if (std::isnan(all.rows[k][c])) {
        EXPECT_TRUE(std::isnan(seen[k][c])) << k << " " << c;
      } else {
        EXPECT_EQ(seen[k][c], all.rows[k][c]) << k << " " << c;
      }
    }
  }
  EXPECT_EQ(s.last_row.size(), all.rows.back().size());
  EXPECT_EQ(s.last_row[0], all.rows.back()[0]);
  EXPECT_EQ(s.rhs_evaluations, all.rhs_evaluations);
  EXPECT_FALSE(s.stopped);
  EXPECT_FALSE(s.interrupted);
}

// A flag already set: the run ends at its first right-hand side, after the first sample.
TEST(SimStreaming, TheInterruptFlagEndsTheRunAfterTheSampleSoFar) {
  const io::SpacecraftFile f = caseFile();
  const model::Spacecraft& sc = *f.spacecraft;
  volatile std::sig_atomic_t flag = 1;
  long rows = 0;
  run::SimStreaming stream;
  stream.row = [&](const std::vector<double>&) { ++rows; };
  stream.interrupt = &flag;
  const run::SimResult s = run::simulateStreaming(sc, io::initialState(sc, f), shortRun(f), stream);
  EXPECT_TRUE(s.stopped);
  EXPECT_TRUE(s.interrupted);
  EXPECT_EQ(rows, 1);
  EXPECT_EQ(s.row_count, 1);
  EXPECT_NE(s.stop_reason.find("interrupted"), std::string::npos) << s.stop_reason;
  const std::vector<std::string> trailer = run::simTrailer(s);
  EXPECT_EQ(trailer.back().rfind("stopped: interrupted", 0), 0u) << trailer.back();
}

// What the row sink throws (a failed write) reaches the caller unchanged, not as a stop.
TEST(SimStreaming, WhatTheSinkThrowsReachesTheCaller) {
  const io::SpacecraftFile f = caseFile();
  const model::Spacecraft& sc = *f.spacecraft;
  struct SinkError {};
  run::SimStreaming stream;
  stream.row = [](const std::vector<double>&) { throw SinkError{}; };
  EXPECT_THROW(run::simulateStreaming(sc, io::initialState(sc, f), shortRun(f), stream), SinkError);
}

}  // namespace
}  // namespace dsdsa
