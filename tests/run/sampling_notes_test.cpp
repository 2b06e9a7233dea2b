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

// A torsion mode's column is aliased as a bending mode's is (docs/model.md section 2.5): a
// 10 m shaft, GJ 500 N m^2, I_p 0.05 kg m, first shaft mode (pi / 20) sqrt(1e4) = 15.7 rad/s,
// a period of 0.4 s; at 1 deg of true anomaly (15 s of a 90 min orbit) its column is aliased.
TEST(SamplingNotes, TorsionModesAreNamedToo) {
  model::SpacecraftDescription d;
  d.body.mass_kg = 1000.0;
  d.body.J_body_kgm2 = {300, 400, 500};
  d.orbit.period_s = 5400.0;
  model::Appendage a;
  a.name = "shaft";
  a.mass_kg = 12.0;
  a.length_m = 10.0;
  a.length = model::Profile::constant(10.0);
  a.torsion_modes = 2;
  a.gj_nm2 = 500.0;
  a.polar_inertia_kgm = 0.05;
  d.appendages.push_back(a);
  const model::Spacecraft sc(d);
  io::RunSettings settings;
  settings.step_deg = 1.0;
  const std::vector<std::string> notes = run::samplingNotes(sc, settings, finished(sc, 0.0, 10.0));
  ASSERT_EQ(notes.size(), 2u) << "one per torsion mode";
  EXPECT_NE(notes[0].find("mode u1_t1"), std::string::npos) << notes[0];
  // The period in true anomaly: 360 deg x (2 pi / 15.708 s) / 5400 s = 0.0267 deg.
  EXPECT_NE(notes[0].find("0.0267 deg"), std::string::npos) << notes[0];
  EXPECT_NE(notes[1].find("mode u1_t2"), std::string::npos) << notes[1];
}

}  // namespace
}  // namespace dsdsa
