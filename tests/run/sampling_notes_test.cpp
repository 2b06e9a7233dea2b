// dsdsa-sim's warning that an output step aliases the vibration of a mode.
#include <gtest/gtest.h>

#include "run/sim_run.hpp"

namespace dsdsa {
namespace {

run::SimResult finished(const model::Spacecraft& sc, double theta_deg, double length_m) {
  run::SimResult r;
  r.columns = run::simColumns(sc);
  std::vector<double> row(r.columns.size(), 0.0);
  row[0] = theta_deg;
  for (size_t k = 0; k < r.columns.size(); ++k)
    if (r.columns[k] == "l1_m" || r.columns[k] == "l2_m") row[k] = length_m;
  r.rows.push_back(row);
  return r;
}

// The SFU paddle at 10 m: first mode 1000 times the orbital rate, a period of 0.36 deg.
TEST(SamplingNotes, AStepLongerThanHalfAPeriodIsNamed) {
  const io::SpacecraftFile f =
      io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/data/ch6/sfu/fig6-09a.toml");
  const model::Spacecraft sc(f.description);
  io::RunSettings settings = f.run;
  settings.step_deg = 1.0;
  const std::vector<std::string> notes =
      run::samplingNotes(sc, settings, finished(sc, 180.0, 10.0));
  ASSERT_EQ(notes.size(), 2u) << "one per paddle";
  EXPECT_NE(notes[0].find("mode u1_x1"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("0.36 deg"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("--step 0.045 "), std::string::npos) << notes[0];
  settings.step_deg = 0.1;
  EXPECT_TRUE(run::samplingNotes(sc, settings, finished(sc, 180.0, 10.0)).empty());
  // At 1 m the period is a hundred times shorter.
  EXPECT_EQ(run::samplingNotes(sc, settings, finished(sc, 180.0, 1.0)).size(), 2u);
}

// --quiet: the notes of a run in one line, with the step that resolves the shortest period.
TEST(SamplingNotes, TheSummaryCountsTheColumnsInOneLine) {
  const io::SpacecraftFile f =
      io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/data/ch6/sfu/fig6-09a.toml");
  const model::Spacecraft sc(f.description);
  io::RunSettings settings = f.run;
  settings.step_deg = 1.0;
  const std::string s = run::samplingSummary(sc, settings, finished(sc, 180.0, 10.0));
  EXPECT_EQ(s.find('\n'), std::string::npos) << s;
  EXPECT_NE(s.find("2 modal columns are aliased"), std::string::npos) << s;
  EXPECT_NE(s.find("--step 0.045 "), std::string::npos) << s;
  settings.step_deg = 0.1;
  EXPECT_EQ(run::samplingSummary(sc, settings, finished(sc, 180.0, 10.0)), "");
}

// A quasi-static mode has no vibration to alias (its column is the static deflection): no note
// calls it aliased, the others keep theirs.
TEST(SamplingNotes, QuasiStaticColumnsAreNotAliased) {
  const io::SpacecraftFile f =
      io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/data/ch6/sfu/fig6-09a.toml");
  const model::Spacecraft sc(f.description);
  io::RunSettings settings = f.run;
  settings.step_deg = 1.0;
  run::SimResult r = finished(sc, 180.0, 10.0);
  r.quasi_static_modes = {"u1_x1"};
  const std::vector<std::string> notes = run::samplingNotes(sc, settings, r);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("mode u2_x1"), std::string::npos) << notes[0];
  EXPECT_NE(run::samplingSummary(sc, settings, r).find("1 modal column is aliased"),
            std::string::npos);
  r.quasi_static_modes = {"u1_x1", "u2_x1"};
  EXPECT_TRUE(run::samplingNotes(sc, settings, r).empty());
  EXPECT_EQ(run::samplingSummary(sc, settings, r), "");
}

TEST(SamplingNotes, NoModesNoNotes) {
  const io::SpacecraftFile f =
      io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/data/ch4/orientation-b.toml");
  io::RunSettings settings = f.run;
  settings.step_deg = 10.0;
  const model::Spacecraft sc(f.description);
  run::SimResult r;
  r.columns = run::simColumns(sc);
  r.rows.push_back(std::vector<double>(r.columns.size(), 0.0));
  for (const std::string& n : run::samplingNotes(sc, settings, r)) ADD_FAILURE() << n;
}

}  // namespace
}  // namespace dsdsa
