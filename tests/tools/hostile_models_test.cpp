// Models far from the thesis' that used to hang dsdsa-sim beyond Ctrl-C (issue 31, item 3): a
// bending rigidity of 1e20, an orbit of 1e50 min and paddles of 1e-20 kg make the modes 1e13 to
// 1e53 times the orbital rate; the fast-modes probe asked for ~1e18 samples in a loop that saw no
// interrupt. It now takes at most 1e5 samples, and each run ends with its modes quasi-static.
#include <gtest/gtest.h>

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
                      "--set orbit.period_min=1e50",
                      "--set appendage[1].mass_kg=1e-20 --set appendage[2].mass_kg=1e-20"));

}  // namespace
}  // namespace dsdsa
