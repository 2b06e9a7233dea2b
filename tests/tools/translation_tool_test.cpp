// dsdsa-sim on files with [appendage.translation] (docs/spacecraft-file.md): a run of the
// documented example, and every bad input exit 2 with one line that names the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "support/tool_helpers.hpp"

namespace {

using dsdsa::testing::parseTable;
using dsdsa::testing::runSim;

// The example of docs/spacecraft-file.md on a small spinning body, gravity off.
const std::string kFile = R"(title = "arm carried along a track"
gravity_gradient = false
[orbit]
eccentricity = 0.0
period_min = 90.0
[central_body]
mass_kg = 1000.0
j1_kgm2 = 500.0
j2_kgm2 = 600.0
j3_kgm2 = 700.0
[[appendage]]
name = "arm"
type = "beam"
mass_kg = 50.0
length_m = 2.0
hinge_m = [1.5, -3.0, 0.0]
z_axis = "+x0"
y_axis = "+z0"
[appendage.translation]
axis = "+y0"
from_m = 0.0
to_m = 6.0
start_min = 5.0
duration_min = 10.0
[initial]
pitch_rate_deg_per_deg = 5.0
)";

std::string writeFile(const std::string& text) {
  const auto path = (dsdsa::testing::scratchDir() / "track.toml").string();
  std::ofstream(path) << text;
  return path;
}

TEST(TranslationTool, TheDocumentedExampleRuns) {
  const auto r = runSim(writeFile(kFile) + " --minutes 20 --step-min 1 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const dsdsa::io::Table t = parseTable(r.out);
  EXPECT_EQ(t.values("t_min").size(), 21u);
  // The arm crosses the body's x0 axis (y from -3 m to +3 m): the spin about z0 speeds up as
  // the arm nears the centre of mass and is back to its start once the arm is at the mirror
  // image of its start (same inertia, at rest again). d pitch / d theta = 5 before and after.
  const auto theta = t.values("theta_deg"), pitch = t.values("pitch_deg");
  auto slope = [&](size_t a, size_t b) { return (pitch[b] - pitch[a]) / (theta[b] - theta[a]); };
  EXPECT_NEAR(slope(0, 4), 5.0, 1e-6);    // t = 0..4 min: before the travel
  EXPECT_NEAR(slope(16, 20), 5.0, 1e-6);  // t = 16..20 min: after it
  EXPECT_GT(slope(9, 11), 5.5);           // mid-travel: the inertia is smallest
}

TEST(TranslationTool, BadInputExitsTwoWithOneLineNamingTheKey) {
  const std::string path = writeFile(kFile);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"appendage[1].translation.axis='y'", "appendage[1].translation.axis: \"y\" is not an axis"},
      {"appendage[1].translation.duration_min=0", "appendage[1].translation.duration_min: 0 min"},
      {"appendage[1].translation.start_min=-1", "appendage[1].translation.start_min: -1 min"},
      {"appendage[1].translation.to_m=nan", "appendage[1].translation.to_m: nan"},
      {"appendage[1].translation.from_m=2e5", "appendage[1].translation.from_m: 200000 m"},
      {"appendage[1].translation.profile='spin_up'", "appendage[1].translation.profile"},
      {"appendage[1].translation.rate=1", "unknown key 'appendage[1].translation.rate'"},
  };
  for (const auto& [set, message] : cases) {
    SCOPED_TRACE(set);
    const auto r = runSim(path + " --set \"" + set + "\" --quiet");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::ranges::count(r.err, '\n'), 1) << r.err;
  }
  // In the file itself the message has the line of the key.
  std::string text = kFile;
  text.replace(text.find("duration_min = 10.0"), 19, "duration_min = -10.0");
  const auto r = runSim(writeFile(text) + " --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("track.toml:24: appendage[1].translation.duration_min: -10 min is not "
                       "allowed (must be > 0)"),
            std::string::npos)
      << r.err;
}

}  // namespace
