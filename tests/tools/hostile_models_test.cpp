// Models far from the thesis' that used to hang dsdsa-sim beyond Ctrl-C (issue 31, item 3): a
// bending rigidity of 1e20 and paddles of 1e-20 kg make the modes 1e13 and 1e15 times the
// orbital rate; the fast-modes probe asked for ~1e18 samples in a loop that saw no interrupt.
// It now takes at most 1e5 samples, and each run ends with its modes quasi-static. An orbit of
// 1e50 min (1e53 times) is refused at load (model::kMaxTime_min).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "support/tool_helpers.hpp"

namespace dsdsa {
namespace {

using dsdsa::testing::parseTable;
using dsdsa::testing::runSim;

class HostileModel : public ::testing::TestWithParam<std::string> {};

TEST_P(HostileModel, EndsWithItsModesQuasiStatic) {
  const auto r = runSim("data/ch6/sfu/fig6-21a.toml --theta-end 30 --quiet " + GetParam());
  ASSERT_EQ(r.status, 0) << r.err;
  const io::Table t = parseTable(r.out);
  EXPECT_EQ(t.rows.size(), 31u);
  bool quasi_static = false;
  for (const std::string& m : t.meta)
    if (m.rfind("fast_modes: auto (the resolved run is stiff", 0) == 0) quasi_static = true;
  EXPECT_TRUE(quasi_static);
}

INSTANTIATE_TEST_SUITE_P(
    Sim, HostileModel,
    ::testing::Values("--set appendage[1].d_nm=1e20 --set appendage[2].d_nm=1e20",
                      "--set appendage[1].mass_kg=1e-20 --set appendage[2].mass_kg=1e-20"));

TEST(HostileModel, AnOrbitOf1e50MinutesIsRefused) {
  const auto r = runSim("data/ch6/sfu/fig6-21a.toml --quiet --set orbit.period_min=1e50");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("orbit.period_min"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

// A run that leaves the linear modal model (a 4 m first-mode coordinate on the Shuttle's beam
// deployed to 3 m) is warned once, on stderr and in the table's trailing lines (issue 31, item
// 12: 1.6e10 m on a 3 m beam came out with exit 0 and no note); a run within it is not.
TEST(HostileModel, LeavingTheLinearModalModelIsWarnedOnce) {
  const auto r = runSim("data/ch6/shuttle/fig6-28.toml --theta-end 2 --quiet --set initial.u1_x1_m=4");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string warning =
      "warning: u1_x1_m = 4 m at theta = 0 deg passes 10% of the deployed length, 0.3 m: beyond "
      "the linear modal model (small deflections) from there on";
  EXPECT_NE(r.err.find("dsdsa-sim: " + warning + "\n"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("warning", r.err.find("warning") + 1), std::string::npos) << "once";
  const io::Table t = parseTable(r.out);
  EXPECT_EQ(std::count(t.meta.begin(), t.meta.end(), warning), 1);
  const auto ok = runSim("data/ch6/shuttle/fig6-28.toml --theta-end 2 --quiet");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.err.find("warning"), std::string::npos) << ok.err;
}

}  // namespace
}  // namespace dsdsa
