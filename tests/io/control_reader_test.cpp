// The [control] table and appendage damping_ratio keys of the spacecraft file
// (docs/spacecraft-file.md): values, defaults and errors naming file, line and key.
#include <gtest/gtest.h>

#include <cmath>

#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"

namespace dsdsa {
namespace {

const std::string kBase = R"(
[orbit]
eccentricity = 0.0
period_min = 90.0
[central_body]
mass_kg = 1000.0
j1_kgm2 = 800.0
j2_kgm2 = 900.0
j3_kgm2 = 1000.0
[[appendage]]
name = "beam"
type = "beam"
mass_kg = 10.0
length_m = 10.0
ei_x_nm2 = 1000.0
ei_y_nm2 = 1000.0
hinge_m = [1.0, 0.0, 0.0]
z_axis = "+x0"
y_axis = "+y0"
modes_x = 2
modes_y = 1
)";

std::string errorOf(const std::string& text) {
  try {
    io::parseSpacecraftFile(text, "case.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ControlReader, NoTableNoControlNoDamping) {
  const io::SpacecraftFile f = io::parseSpacecraftFile(kBase, "case.toml");
  EXPECT_FALSE(f.description.control);
  EXPECT_TRUE(f.description.appendages[0].damping_ratio.empty());
}

TEST(ControlReader, DampingOneNumberOrOnePerMode) {
  io::SpacecraftFile f = io::parseSpacecraftFile(kBase + "damping_ratio = 0.02\n", "case.toml");
  EXPECT_EQ(f.description.appendages[0].damping_ratio, (std::vector<double>{0.02, 0.02, 0.02}));
  f = io::parseSpacecraftFile(kBase + "damping_ratio = [0.01, 0.02, 0]\n", "case.toml");
  EXPECT_EQ(f.description.appendages[0].damping_ratio, (std::vector<double>{0.01, 0.02, 0.0}));
}

TEST(ControlReader, DampingErrorsNameFileLineAndKey) {
  const std::string wrong_count = errorOf(kBase + "damping_ratio = [0.01, 0.02]\n");
  EXPECT_NE(wrong_count.find("case.toml:22: appendage[1].damping_ratio: has 2 entries"),
            std::string::npos)
      << wrong_count;
  const std::string negative = errorOf(kBase + "damping_ratio = [0.01, -0.02, 0.0]\n");
  EXPECT_NE(negative.find("case.toml:22: appendage[1].damping_ratio"), std::string::npos)
      << negative;
  EXPECT_NE(negative.find(">= 0"), std::string::npos) << negative;
  const std::string text = errorOf(kBase + "damping_ratio = \"high\"\n");
  EXPECT_NE(text.find("expected a number"), std::string::npos) << text;
  const std::string inf = errorOf(kBase + "damping_ratio = inf\n");
  EXPECT_NE(inf.find("finite"), std::string::npos) << inf;
}

TEST(ControlReader, PdTable) {
  const io::SpacecraftFile f = io::parseSpacecraftFile(kBase + R"(
[control]
law = "pd"
natural_frequency_cycles_per_orbit = 5.0
damping_ratio = 0.7
max_torque_nm = 0.1
roll_deg = -2.0
)",
                                                       "case.toml");
  ASSERT_TRUE(f.description.control);
  const model::ControlSpec& c = *f.description.control;
  EXPECT_EQ(c.law, model::ControlLaw::Pd);
  EXPECT_EQ(c.natural_frequency_cycles_per_orbit, 5.0);
  EXPECT_EQ(c.damping_ratio, 0.7);
  EXPECT_EQ(c.max_torque_nm, 0.1);
  EXPECT_NEAR(c.reference_rad[1], -2.0 * M_PI / 180, 1e-15);
  EXPECT_EQ(c.reference_rad[0], 0.0);
}

TEST(ControlReader, ComputedTorqueWithoutSaturation) {
  const io::SpacecraftFile f = io::parseSpacecraftFile(kBase + R"(
[control]
law = "computed-torque"
natural_frequency_cycles_per_orbit = 10
damping_ratio = 1
)",
                                                       "case.toml");
  EXPECT_EQ(f.description.control->law, model::ControlLaw::ComputedTorque);
  EXPECT_TRUE(std::isinf(f.description.control->max_torque_nm));
}

TEST(ControlReader, Errors) {
  const std::string pd = "\n[control]\nlaw = \"pd\"\nnatural_frequency_cycles_per_orbit = 5\n";
  EXPECT_NE(errorOf(kBase + "\n[control]\nlaw = \"pid\"\n").find("control.law"), std::string::npos);
  EXPECT_NE(errorOf(kBase + pd).find("control.damping_ratio: missing"), std::string::npos);
  EXPECT_NE(errorOf(kBase + pd + "damping_ratio = 0.5\nq_angle = 1\n")
                .find("control.q_angle: is a key of law = \"lqr\""),
            std::string::npos);
  EXPECT_NE(errorOf(kBase + pd + "damping_ratio = -0.5\n").find("control.damping_ratio"),
            std::string::npos);
  EXPECT_NE(errorOf(kBase + pd + "damping_ratio = 0.5\nmax_torque_nm = 0\n")
                .find("control.max_torque_nm"),
            std::string::npos);
  EXPECT_NE(errorOf(kBase + pd + "damping_ratio = 0.5\nroll_deg = 90\n").find("control.roll_deg"),
            std::string::npos);
  EXPECT_NE(
      errorOf(kBase + pd + "damping_ratio = 0.5\ngain = 3\n").find("unknown key 'control.gain'"),
      std::string::npos);
  EXPECT_NE(errorOf(kBase + "\n[control]\nlaw = \"lqr\"\nq_angle = 1\nq_rate = 1\nr_torque = 0\n")
                .find("control.r_torque"),
            std::string::npos);
}

}  // namespace
}  // namespace dsdsa
