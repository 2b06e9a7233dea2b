// The default method (auto) is as accurate as the tolerances it prints: its global error on a
// Chapter 6 deployment is that of a one-step method at the same tolerances, and the tolerances
// line names every one in force (issue: "the default method as accurate as it prints").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "support/tool_helpers.hpp"

namespace dsdsa {
namespace {

using dsdsa::testing::parseTable;
using dsdsa::testing::runSim;

std::string metaLine(const io::Table& t, const std::string& prefix) {
  for (const std::string& m : t.meta)
    if (m.rfind(prefix, 0) == 0) return m;
  return {};
}

// Figure 6-29(a)'s first 60 deg (the Shuttle's 33 m beam deploying at 30 deg to the orbit
// normal, e = 0.1) at the defaults against Odeint's rkf78 at rtol 1e-11: every angle within
// 1e-6 deg, every modal column within 1e-3 of its peak. Before, auto's BDF held the modes to a
// fixed 1e-6 m whatever atol said and its second modes ended 1.4e-2 of their peak off.
TEST(AutoAccuracy, FollowsTheShuttleBeamAsAOneStepMethodDoes) {
  const std::string file = "data/ch6/shuttle/fig6-29a.toml --theta-end 60 --quiet";
  const auto a = runSim(file);
  const auto ref = runSim(file + " --method rkf78 --rtol 1e-11 --atol 1e-14");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(ref.status, 0) << ref.err;
  const io::Table ta = parseTable(a.out), tr = parseTable(ref.out);
  EXPECT_NE(metaLine(ta, "tolerances: rtol=1e-10 atol=1e-12 atol_angle=1e-12 atol_modal_m=1e-12"),
            "");
  ASSERT_EQ(ta.rows.size(), tr.rows.size());
  int modal_columns = 0;
  for (const std::string& c : ta.columns) {
    const std::vector<double> x = ta.values(c), y = tr.values(c);
    double diff = 0.0, peak = 0.0;
    for (size_t k = 0; k < x.size(); ++k) {
      diff = std::max(diff, std::abs(x[k] - y[k]));
      peak = std::max(peak, std::abs(y[k]));
    }
    if (c.ends_with("_deg") && c != "theta_deg") {
      EXPECT_LT(diff, 1e-6) << c;
    }
    if (c.rfind("u1_", 0) == 0) {
      ++modal_columns;
      EXPECT_LT(diff, 1e-3 * peak) << c << ": " << diff << " m of a peak of " << peak << " m";
    }
  }
  EXPECT_EQ(modal_columns, 4);
}

// An explicit atol applies to every kind unless atol_angle or atol_modal_m is given too.
TEST(AutoAccuracy, AtolAppliesToEveryKindUnlessGivenOnItsOwn) {
  const std::string file = "data/ch6/shuttle/fig6-29a.toml --theta-end 1 --quiet --atol 1e-9";
  const auto line = [&](const std::string& extra) {
    const auto r = runSim(file + extra);
    EXPECT_EQ(r.status, 0) << r.err;
    return metaLine(parseTable(r.out), "tolerances: ");
  };
  EXPECT_EQ(line(""), "tolerances: rtol=1e-10 atol=1e-09 atol_angle=1e-09 atol_modal_m=1e-09");
  EXPECT_EQ(line(" --set run.atol_modal_m=1e-6"),
            "tolerances: rtol=1e-10 atol=1e-09 atol_angle=1e-09 atol_modal_m=1e-06");
  EXPECT_EQ(line(" --set run.atol_angle=1e-11"),
            "tolerances: rtol=1e-10 atol=1e-09 atol_angle=1e-11 atol_modal_m=1e-09");
}

}  // namespace
}  // namespace dsdsa
