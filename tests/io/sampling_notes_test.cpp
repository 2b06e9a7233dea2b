// dsdsa-sim's warning that an output step aliases the vibration of a mode.
#include <gtest/gtest.h>

#include "io/sim_run.hpp"

namespace dsdsa {
namespace {

io::SimResult finished(const io::SpacecraftFile& f, double theta_deg, double length_m) {
  const model::Spacecraft sc(f.description);
  io::SimResult r;
  r.columns = io::simColumns(sc);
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
  io::RunSettings run = f.run;
  run.step_deg = 1.0;
  const std::vector<std::string> notes = io::samplingNotes(f, run, finished(f, 180.0, 10.0));
  ASSERT_EQ(notes.size(), 2u) << "one per paddle";
  EXPECT_NE(notes[0].find("mode u1_x1"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("0.36 deg"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("--step 0.045 "), std::string::npos) << notes[0];
  run.step_deg = 0.1;
  EXPECT_TRUE(io::samplingNotes(f, run, finished(f, 180.0, 10.0)).empty());
  // At 1 m the period is a hundred times shorter.
  EXPECT_EQ(io::samplingNotes(f, run, finished(f, 180.0, 1.0)).size(), 2u);
}

TEST(SamplingNotes, NoModesNoNotes) {
  const io::SpacecraftFile f =
      io::loadSpacecraftFile(std::string(DSDSA_SOURCE_DIR) + "/data/ch4/orientation-b.toml");
  io::RunSettings run = f.run;
  run.step_deg = 10.0;
  const model::Spacecraft sc(f.description);
  io::SimResult r;
  r.columns = io::simColumns(sc);
  r.rows.push_back(std::vector<double>(r.columns.size(), 0.0));
  for (const std::string& n : io::samplingNotes(f, run, r)) ADD_FAILURE() << n;
}

}  // namespace
}  // namespace dsdsa
