// dsdsa-sim end to end: the built binary on the data files and on bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "support/tool_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using dsdsa::testing::maxAbs;
using dsdsa::testing::parseTable;
using dsdsa::testing::runSim;

const std::string kFast = " --quiet --rtol 1e-6 ";

TEST(SimTool, HeaderMetadataAndColumnsInOrder) {
  const auto r = runSim("data/ch3/config2.toml --theta-end 2 --step 1" + kFast);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = parseTable(r.out);
  const std::vector<std::string> expected = {"theta_deg", "orbit",     "t_min",     "yaw_deg",
                                             "roll_deg",  "pitch_deg", "u1_x1_m",   "u2_x1_m",
                                             "l1_m",      "l2_m",      "jacobi_rel"};
  EXPECT_EQ(t.columns, expected);
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.values("theta_deg"), (std::vector<double>{0, 1, 2}));
  // Metadata first: version, input and hash, options, tolerances.
  ASSERT_GE(t.meta.size(), 4u);
  EXPECT_EQ(t.meta[0].rfind("dsdsa-sim ", 0), 0u);
  EXPECT_EQ(t.meta[1].rfind("input: data/ch3/config2.toml fnv1a64:", 0), 0u) << t.meta[1];
  const auto has = [&](const std::string& s) {
    return std::ranges::any_of(
        t.meta, [&](const std::string& m) { return m.find(s) != std::string::npos; });
  };
  EXPECT_TRUE(has("theta_end_deg=2 step_deg=1 method=auto angle_limit_deg=0"));
  // The beams start vibrating: a one-step method follows them.
  EXPECT_TRUE(has("method_used: auto -> rkf78 (largest clamped modal frequency"));
  // Every tolerance in force, per kind: atol for each unless given on its own.
  EXPECT_TRUE(has("tolerances: rtol=1e-06 atol=1e-12 atol_angle=1e-12 atol_modal_m=1e-12"));
  // Elliptic orbit: the Jacobi integral is not conserved, the column is empty.
  for (double v : t.values("jacobi_rel")) EXPECT_TRUE(std::isnan(v));
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
}

TEST(SimTool, FreeRotationColumnsAndJacobiInACircularOrbit) {
  const auto r = runSim("data/ch3/config1.toml --theta-end 20 --step 10 --quiet --rtol 1e-10");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = parseTable(r.out);
  EXPECT_NE(t.column("alpha1_z_deg"), -1);
  EXPECT_NE(t.column("alpha2_z_deg"), -1);
  // Conserved to the integrator's tolerance (rtol 1e-10 over 20 deg: allow 1e-8).
  const double kJacobiTol = 1e-8;
  for (double v : t.values("jacobi_rel")) EXPECT_LT(std::abs(v), kJacobiTol);
  EXPECT_NEAR(t.values("orbit").back(), 20.0 / 360.0, 1e-12);
  EXPECT_NEAR(t.values("t_min").back(), 20.0 / 360.0 * 90.0, 1e-9);  // circular: t ~ theta
}

TEST(SimTool, ASpanInTimeHasRowsAtEqualTimes) {
  // Case 2 is elliptic: rows every 0.5 min for 3 min are at unequal steps of true anomaly, and
  // the angles at a row are those of the run in degrees at that row's true anomaly.
  const auto r = runSim("data/ch3/config2.toml --minutes 3 --step-min 0.5" + kFast);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = parseTable(r.out);
  const std::vector<double> minutes = t.values("t_min");
  ASSERT_EQ(minutes.size(), 7u);
  for (size_t k = 0; k < minutes.size(); ++k) EXPECT_NEAR(minutes[k], 0.5 * k, 1e-9);
  const std::vector<double> theta = t.values("theta_deg");
  EXPECT_NE(theta[1] - theta[0], theta[6] - theta[5]);
  const auto has = [&](const std::string& s) {
    return std::ranges::any_of(
        t.meta, [&](const std::string& m) { return m.find(s) != std::string::npos; });
  };
  EXPECT_TRUE(has("options: minutes=3 step_min=0.5 method=auto"));
  // The file's keys do the same; the command line's span in degrees replaces them.
  std::ifstream data(DSDSA_SOURCE_DIR "/data/ch3/config2.toml");
  std::string text((std::istreambuf_iterator<char>(data)), std::istreambuf_iterator<char>());
  const std::string deg = "orbits = 1\nstep_deg = 1.0\n";
  ASSERT_NE(text.find(deg), std::string::npos);
  text.replace(text.find(deg), deg.size(), "minutes = 3\nstep_min = 0.5\n");
  const std::string in = (dsdsa::testing::scratchDir() / "in_time.toml").string();
  std::ofstream(in) << text;
  const auto f = runSim("-" + kFast, in);
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_EQ(parseTable(f.out).values("t_min"), minutes);
  const auto d = runSim("- --theta-end 2 --step 1" + kFast, in);
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(parseTable(d.out).values("theta_deg"), (std::vector<double>{0, 1, 2}));
  EXPECT_NE(runSim("- --theta-end 2" + kFast, in).err.find("--step-min: a span in time"),
            std::string::npos);
}

TEST(SimTool, StdinIsTheSameAsTheFile) {
  const auto a = runSim("data/ch5/case2.toml --theta-end 4 --step 1" + kFast);
  const auto b =
      runSim("- --theta-end 4 --step 1" + kFast, DSDSA_SOURCE_DIR "/data/ch5/case2.toml");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ta = parseTable(a.out), tb = parseTable(b.out);
  ASSERT_EQ(ta.rows.size(), tb.rows.size());
  const auto body = [](const std::string& text) { return text.substr(text.find("\ntheta_deg")); };
  EXPECT_EQ(body(a.out), body(b.out));  // rows identical to the printed digit
  EXPECT_NE(std::ranges::find_if(
                tb.meta, [](const std::string& m) { return m.rfind("input: - fnv1a64:", 0) == 0; }),
            tb.meta.end());
}

TEST(SimTool, SetChangesTheResult) {
  // Case 2 starts with pitch 5.7 deg: --set replaces it; the first row shows it.
  const auto r =
      runSim("data/ch5/case2.toml --theta-end 1 --step 1 --set initial.pitch_deg=2.5" + kFast);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = parseTable(r.out);
  EXPECT_DOUBLE_EQ(t.values("pitch_deg")[0], 2.5);
  EXPECT_NE(std::ranges::find(t.meta, std::string("set: initial.pitch_deg=2.5")), t.meta.end());
  // Without the beam's slew (held), the beam is not excited from rest: u stays 0 in Case 1.
  const auto held = runSim(
      "data/ch5/case1.toml --theta-end 10 --step 5 --set appendage[1].slew_y.failed=true" + kFast);
  ASSERT_EQ(held.status, 0) << held.err;
  EXPECT_EQ(maxAbs(parseTable(held.out), "u1_x1_m"), 0.0);
  const auto slewing = runSim("data/ch5/case1.toml --theta-end 10 --step 5" + kFast);
  EXPECT_GT(maxAbs(parseTable(slewing.out), "u1_x1_m"), 1e-3);  // the slew bends the beam (mm)
}

struct BadInput {
  std::string name, args, stdin_text, message;
};
// Readable test names in ctest instead of the struct's bytes.
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class SimToolBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(SimToolBadInput, ExitTwoOneMessageNothingOnStdout) {
  const BadInput& c = GetParam();
  std::string in;
  if (!c.stdin_text.empty()) {
    in = (dsdsa::testing::scratchDir() / "in.toml").string();
    std::ofstream(in) << c.stdin_text;
  }
  const auto r = runSim(c.args + " --quiet", in);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  EXPECT_EQ(std::ranges::count(r.err, '\n'), 1) << r.err;  // one message
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, SimToolBadInput,
    ::testing::Values(
        BadInput{"MissingFile", "no/such/file.toml", "",
                 "no/such/file.toml: cannot open: No such file or directory"},
        BadInput{"SyntaxError", "-", "[orbit]\neccentricity = = 0\n", "-:2:"},
        BadInput{"UnknownKey", "data/ch5/case1.toml --set orbit.eccentricty=0", "",
                 "unknown key 'orbit.eccentricty' (did you mean 'orbit.eccentricity'?)"},
        BadInput{"WrongType", "data/ch5/case1.toml --set 'central_body.mass_kg=\"x\"'", "",
                 "central_body.mass_kg: expected a number, got a string"},
        BadInput{
            "Nonphysical", "data/ch5/case1.toml --set central_body.j1_kgm2=-1", "",
            "data/ch5/case1.toml: central_body.j1_kgm2: -1 kg m^2 is not allowed (must be > 0)"},
        BadInput{"MissingTable", "-", "[orbit]\neccentricity = 0\nperiod_min = 90\n",
                 "-: [central_body]: missing table"},
        BadInput{"BadStep", "data/ch5/case1.toml --step 0", "",
                 "--step: 0 is not allowed (must be > 0)"},
        BadInput{"MinutesAndTheta", "data/ch5/case1.toml --minutes 1 --theta-end 2", "",
                 "--theta-end excludes --minutes"},
        BadInput{"MinutesWithoutStepMin", "data/ch5/case1.toml --minutes 1", "",
                 "--minutes: a span in time is sampled in time"},
        BadInput{"StepMinAndStep", "data/ch5/case1.toml --minutes 1 --step-min 0.1 --step 1", "",
                 "--step excludes --step-min"},
        BadInput{"FileMinutesAndTheta",
                 "data/ch5/case1.toml --set run.minutes=1 --set run.step_min=0.1", "",
                 "run.minutes: give either minutes or theta_end_deg, not both"},
        BadInput{"BadMethod", "data/ch5/case1.toml --method euler", "",
                 "--method: euler not in {auto,bdf,adams,erk8,dopri5,rkf78,rosenbrock4}"},
        BadInput{"BadOutputDir", "data/ch5/case1.toml -o /no/such/dir/out.tsv", "",
                 "no directory"}),
    [](const ::testing::TestParamInfo<BadInput>& p) { return p.param.name; });

TEST(SimTool, UnstableOrientationBStopsWithExitThreeKeepingRows) {
  // Figure 4-4: orientation (b) is always unstable; the yaw grows past 10 deg within 2 orbits.
  const auto r = runSim("data/ch4/orientation-b.toml --orbits 2 --step 5 --angle-limit 10" + kFast);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("exceeds the angle limit 10 deg"), std::string::npos) << r.err;
  const auto t = parseTable(r.out);
  EXPECT_GT(t.rows.size(), 2u);
  EXPECT_LT(t.values("theta_deg").back(), 720.0);
  EXPECT_GT(maxAbs(t, "yaw_deg"), 10.0);
  EXPECT_NE(r.out.find("\n# stopped: "), std::string::npos);
}

TEST(SimTool, OutputFileIsWrittenWholeOrNotAtAll) {
  const auto dir = dsdsa::testing::scratchDir();
  const auto out = dir / "case1.tsv";
  fs::remove(out);
  const auto ok = runSim("data/ch5/case1.toml --theta-end 2 --step 1 -o " + out.string() + kFast);
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(ok.out.empty());
  EXPECT_EQ(parseTable(dsdsa::testing::slurp(out)).rows.size(), 3u);
  const auto bad = dir / "bad.tsv";
  fs::remove(bad);
  const auto b = runSim("data/ch5/case1.toml --set orbit.period_min=-1 -o " + bad.string() + kFast);
  EXPECT_EQ(b.status, 2);
  EXPECT_FALSE(fs::exists(bad));
  for (const auto& e : fs::directory_iterator(dir))  // no temporary left behind
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(SimTool, HelpHasAnExample) {
  const auto r = runSim("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("Example:"), std::string::npos);
  EXPECT_NE(r.out.find("--theta-end"), std::string::npos);
}

TEST(SimTool, ProgressLinesWithoutQuiet) {
  const auto r = runSim("data/ch5/case1.toml --theta-end 10 --step 1 --rtol 1e-6");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("dsdsa-sim: 100%"), std::string::npos) << r.err;  // stderr is not a terminal
}

TEST(SimTool, SampleOnABreakPoint) {
  // The retrieval of Figure 6-12 ends at 12 min = 48 deg, on a 1 deg sample (rigid paddles to
  // keep the run short). This crashed dynamics::integrate before sim_run put such samples
  // exactly on the break point.
  const auto r = runSim(
      "data/ch6/sfu/fig6-12a.toml --theta-end 50 --step 1 --set appendage[1].plate_modes=[] "
      "--set appendage[2].plate_modes=[]" +
      kFast);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = parseTable(r.out);
  ASSERT_EQ(t.rows.size(), 51u);
  EXPECT_DOUBLE_EQ(t.values("l1_m")[48], 1.0);
  EXPECT_DOUBLE_EQ(t.values("l1_m")[47],
                   1.0 + 9.0 / 48.0);  // 9 m over 48 deg, 1 deg before the end
}

}  // namespace

// Issue 12, quiet means quiet: ten paddles with two modes each, all aliased by a 1 deg step.
// Without -q one note per column; with -q one line for the run, and nothing else.
TEST(SimTool, QuietCollapsesTheNotesOfTenAppendagesIntoOneLine) {
  std::ostringstream f;
  f << "title = \"ten paddles\"\n[orbit]\neccentricity = 0.0\nperiod_min = 90.0\n"
       "[central_body]\nmass_kg = 4000.0\nj1_kgm2 = 4250.0\nj2_kgm2 = 9290.0\n"
       "j3_kgm2 = 11150.0\nlength_m = 5.0\n";
  for (int i = 0; i < 10; ++i) {
    const int side = i < 5 ? 1 : -1;
    f << "[[appendage]]\nname = \"p" << i + 1 << "\"\ntype = \"plate\"\nmass_kg = 10.0\n"
      << "length_m = 10.0\nwidth_m = 0.4\nd_nm = 2738.3\nhinge_m = [" << 2.5 * side << ", "
      << 0.5 * (i % 5 - 2) << ", 0.0]\nz_axis = \"" << (side > 0 ? "+" : "-") << "x0\"\n"
      << "y_axis = \"+z0\"\nplate_modes = [[1, 0], [2, 0]]\n";
  }
  const auto path = dsdsa::testing::scratchDir() / "ten.toml";
  std::ofstream(path) << f.str();
  const dsdsa::testing::ToolResult loud =
      dsdsa::testing::runSim(path.string() + " --theta-end 2 --step 1");
  ASSERT_EQ(loud.status, 0) << loud.err;
  size_t notes = 0;
  for (size_t p = 0; (p = loud.err.find("dsdsa-sim: note: ", p)) != std::string::npos; ++p) ++notes;
  EXPECT_EQ(notes, 20u) << loud.err;
  const dsdsa::testing::ToolResult quiet =
      dsdsa::testing::runSim(path.string() + " --theta-end 2 --step 1 -q");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(std::count(quiet.err.begin(), quiet.err.end(), '\n'), 1) << quiet.err;
  EXPECT_NE(quiet.err.find("20 modal columns are aliased"), std::string::npos) << quiet.err;
  EXPECT_EQ(dsdsa::testing::parseTable(quiet.out).rows.size(), 3u);
}

namespace {
// Issue 32: the torque and impulse columns printed -0 (a zero torque negated); a zero is 0 in
// every table.
TEST(SimTool, NoCellIsNegativeZero) {
  const auto r = runSim("data/beyond/fig6-30a-pd.toml --theta-end 10 -q");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream in(r.out);
  int cells = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind('#', 0) == 0) continue;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, '\t'); ++cells) EXPECT_NE(cell, "-0") << line;
  }
  EXPECT_GT(cells, 100);
}

// Issue 31: --theta-end 1e-300 reached CVODE (exit 3); a span below the minimum is bad input,
// and the shortest allowed span runs, from its start to its end, whatever the step.
TEST(SimTool, ASpanTooShortToIntegrateIsBadInput) {
  for (const char* args : {"--theta-end 1e-300", "--minutes 1e-300 --step-min 1"}) {
    SCOPED_TRACE(args);
    const auto r = runSim(std::string("data/ch4/orientation-b.toml -q ") + args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const auto shortest = runSim("data/ch4/orientation-b.toml -q --theta-end 1e-9 --step 1");
  ASSERT_EQ(shortest.status, 0) << shortest.err;
  EXPECT_EQ(parseTable(shortest.out).values("theta_deg"), (std::vector<double>{0, 1e-9}));
}

// Issue 31: a newline in a --set value dropped what followed it, unknown keys included.
TEST(SimTool, ANewlineInASetValueIsBadInput) {
  const auto r = runSim("data/ch5/case1.toml --theta-end 1 -q --set 'run.rtol=1e-8\nbogus=1'");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("--set"), std::string::npos) << r.err;
}

}  // namespace

namespace {

// Issue 32: the help said dsdsa-sim integrates with Boost.Odeint; the default is SUNDIALS
// CVODE through --method auto.
TEST(SimTool, TheHelpNamesTheDefaultIntegrator) {
  const auto r = runSim("--help");
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(r.out.find("(Boost.Odeint)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SUNDIALS CVODE Adams or Odeint rkf78 by default"), std::string::npos)
      << r.out;
}

}  // namespace
