// The torsion keys of a beam (docs/spacecraft-file.md, docs/model.md section 2.5): read into
// the description, the twists in the layout and in [initial], and every bad input refused with
// a one-line message naming the file, the line where it can, and the key.
#include <gtest/gtest.h>

#include <string>

#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::io {
namespace {

const std::string kRigid =
    "[orbit]\neccentricity = 0.0\nperiod_min = 90.0\n[central_body]\nmass_kg = 1000.0\n"
    "j1_kgm2 = 500.0\nj2_kgm2 = 600.0\nj3_kgm2 = 700.0\n";
const std::string kBeam = kRigid +
                          "[[appendage]]\nname = \"b\"\ntype = \"beam\"\nmass_kg = 10.0\n"
                          "length_m = 5.0\nei_x_nm2 = 1000.0\nhinge_m = [0.0, 0.0, 0.0]\n"
                          "z_axis = \"+x0\"\ny_axis = \"+y0\"\nmodes_x = 1\n";

std::string errorOf(const std::string& text) {
  try {
    parseSpacecraftFile(text, "case.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TorsionKeys, ReadIntoTheLayoutAndTheInitialState) {
  const SpacecraftFile f = parseSpacecraftFile(
      kBeam +
          "torsion_modes = 2\ngj_nm2 = 300.0\npolar_inertia_kgm = 0.02\n"
          "[initial]\nu1_t1_rad = 0.01\nu1_t2_rate_rad_per_rad = -3.0\nu1_x1_m = 0.1\n",
      "case.toml");
  const model::Appendage& a = f.description.appendages[0];
  EXPECT_EQ(a.torsion_modes, 2);
  EXPECT_DOUBLE_EQ(a.gj_nm2, 300.0);
  EXPECT_DOUBLE_EQ(a.polar_inertia_kgm, 0.02);
  const model::Spacecraft& sc = *f.spacecraft;
  ASSERT_EQ(sc.dof(), 6);
  EXPECT_EQ(sc.layout().columnName(3), "u1_x1_m");
  EXPECT_EQ(sc.layout().columnName(4), "u1_t1_rad");
  EXPECT_EQ(sc.layout().columnName(5), "u1_t2_rad");
  const model::State s = initialState(sc, f);
  EXPECT_DOUBLE_EQ(s.q[4], 0.01);  // radians, not degrees
  EXPECT_DOUBLE_EQ(s.qd[5], -3.0);
  EXPECT_DOUBLE_EQ(s.q[3], 0.1);
}

TEST(TorsionKeys, BadInputIsRefusedNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      // The issue 12 rule: a physical key is range-checked whether or not it is used.
      {kBeam + "gj_nm2 = -1.0\n", "gj_nm2"},
      {kBeam + "polar_inertia_kgm = -1.0\n", "polar_inertia_kgm"},
      {kBeam + "torsion_modes = 1\npolar_inertia_kgm = 0.02\n", "gj_nm2"},
      {kBeam + "torsion_modes = 1\ngj_nm2 = 10.0\n", "polar_inertia_kgm"},
      {kBeam + "torsion_modes = -1\ngj_nm2 = 10.0\npolar_inertia_kgm = 0.02\n", "torsion_modes"},
      {kBeam + "torsion_modes = 1.5\n", "torsion_modes"},
      {kBeam + "torsion_modes = 1\ngj_nm2 = 10.0\npolar_inertia_kgm = 0.02\n"
               "[initial]\nu1_t1_deg = 1.0\n",
       "u1_t1"},
      {kBeam + "torsion_modes = 1\ngj_nm2 = 10.0\npolar_inertia_kgm = 0.02\n"
               "[initial]\nu1_t1_rad = 100.0\n",
       "u1_t1_rad"},
      {kRigid + "[[appendage]]\nname = \"p\"\ntype = \"plate\"\nmass_kg = 10.0\nlength_m = 5.0\n"
                "width_m = 1.0\nhinge_m = [0.0, 0.0, 0.0]\nz_axis = \"+x0\"\ny_axis = \"+y0\"\n"
                "gj_nm2 = 10.0\n",
       "gj_nm2"},
  };
  for (const auto& [text, key] : cases) {
    SCOPED_TRACE(key);
    const std::string msg = errorOf(text);
    ASSERT_FALSE(msg.empty()) << text;
    EXPECT_NE(msg.find("case.toml"), std::string::npos) << msg;
    EXPECT_NE(msg.find(key), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

/// The layout has no twist coordinates without torsion modes (a file without them is as before).
TEST(TorsionKeys, NoTorsionNoTwistCoordinates) {
  const SpacecraftFile f = parseSpacecraftFile(kBeam, "case.toml");
  EXPECT_EQ(f.spacecraft->dof(), 4);
  EXPECT_EQ(f.spacecraft->layout().appendages[0].torsion_count, 0);
}

}  // namespace
}  // namespace dsdsa::io
