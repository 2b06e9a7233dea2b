// The spacecraft file: parsing, every kind of bad input, overrides, the hash.
#include "io/spacecraft_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "dsdsa_error.hpp"
#include "io/text_distance.hpp"

namespace {

using dsdsa::InputError;
using dsdsa::io::parseSpacecraftFile;
constexpr double kDeg = M_PI / 180.0;
constexpr double kExact = 1e-15;  // values pass through one multiplication by pi/180

const std::string kBase = R"(title = "test"
[orbit]
eccentricity = 0.1
period_min = 90
[central_body]
mass_kg = 1000
j1_kgm2 = 500
j2_kgm2 = 600
j3_kgm2 = 700
[[appendage]]
name = "beam"
type = "beam"
mass_kg = 10
length_m = 5
ei_x_nm2 = 100
ei_y_nm2 = 100
hinge_m = [1, 0, 0]
z_axis = "+x0"
y_axis = "+z0"
modes_x = 1
[appendage.slew_y]
mode = "prescribed"
profile = "sinusoidal"
from_deg = 0
to_deg = 30
start_min = 1
duration_min = 2.5
[initial]
pitch_deg = 5.7
u1_x1_m = 0.3
pitch_rate_deg_per_deg = 0.01
[run]
theta_end_deg = 30
step_deg = 0.5
)";

std::string errorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    (void)parseSpacecraftFile(text, "case.toml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return text.replace(p, from.size(), to);
}

TEST(SpacecraftFile, ReadsEveryQuantityInSI) {
  const auto f = parseSpacecraftFile(kBase, "case.toml");
  const auto& d = f.description;
  EXPECT_EQ(f.title, "test");
  EXPECT_DOUBLE_EQ(d.orbit.eccentricity, 0.1);
  EXPECT_DOUBLE_EQ(d.orbit.period_s, 5400.0);
  EXPECT_DOUBLE_EQ(d.body.J_body_kgm2[2], 700.0);
  ASSERT_EQ(d.appendages.size(), 1u);
  const auto& a = d.appendages[0];
  EXPECT_EQ(a.kind, dsdsa::model::AppendageKind::Beam);
  EXPECT_EQ(a.modes_x, 1);
  // Frame: z_i = +x0, y_i = +z0, so x_i = y_i x z_i = +y0.
  EXPECT_EQ(a.nominal_orientation.col(0), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(a.nominal_orientation.col(2), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(a.slew[1].mode, dsdsa::model::AxisMode::Prescribed);
  EXPECT_EQ(a.slew[1].profile.kind, dsdsa::model::ProfileKind::Sinusoidal);
  EXPECT_NEAR(a.slew[1].profile.value1, 30 * kDeg, kExact);
  EXPECT_DOUBLE_EQ(a.slew[1].profile.start_s, 60.0);
  EXPECT_DOUBLE_EQ(a.slew[1].profile.duration_s, 150.0);
  EXPECT_DOUBLE_EQ(a.length.value(0.0), 5.0);  // no deployment: the full length
  EXPECT_NEAR(f.initial_q.at("pitch"), 5.7 * kDeg, kExact);
  EXPECT_DOUBLE_EQ(f.initial_q.at("u1_x1"), 0.3);
  EXPECT_DOUBLE_EQ(f.initial_qd.at("pitch"), 0.01);  // deg per deg = rad per rad
  EXPECT_DOUBLE_EQ(f.run.theta_end_deg, 30.0);
  EXPECT_DOUBLE_EQ(f.run.step_deg, 0.5);

  const dsdsa::model::Spacecraft sc(d);
  const auto s = dsdsa::io::initialState(sc, f);
  EXPECT_NEAR(s.q[2], 5.7 * kDeg, kExact);
  EXPECT_DOUBLE_EQ(s.q[3], 0.3);
  EXPECT_DOUBLE_EQ(s.qd[2], 0.01);
}

TEST(SpacecraftFile, ReferenceAxesAreTheBodyAxesInOrbitalComponents) {
  // Orientation (b) of Chapter 4: x0 along +X, y0 along +Z, z0 along -Y.
  const auto f = parseSpacecraftFile(
      replaced(kBase, "j3_kgm2 = 700\n", "j3_kgm2 = 700\nreference = [\"+X\", \"+Z\", \"-Y\"]\n"),
      "c");
  const Eigen::Matrix3d& A = f.description.body.reference_orientation;  // orbital -> body
  EXPECT_EQ(A * Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 1, 0));    // Z is y0
  EXPECT_EQ(A * Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, 1));   // -Y is z0
  EXPECT_NE(errorOf(replaced(kBase, "j3_kgm2 = 700\n",
                             "j3_kgm2 = 700\nreference = [\"+X\", \"+Z\", \"+Y\"]\n"))
                .find("central_body.reference: [\"+X\", \"+Z\", \"+Y\"] is not a right-handed"),
            std::string::npos);
}

TEST(SpacecraftFile, OrientationDegIsTheBryantRotation) {
  // [0, 30, 0]: z_i tilted from +z0 toward +x0 by 30 deg (Shuttle, Figure 6-29a).
  const auto f = parseSpacecraftFile(
      replaced(kBase, "z_axis = \"+x0\"\ny_axis = \"+z0\"\n", "orientation_deg = [0, 30, 0]\n"),
      "c");
  const Eigen::Vector3d z = f.description.appendages[0].nominal_orientation.col(2);
  EXPECT_NEAR(z.x(), 0.5, 1e-15);
  EXPECT_NEAR(z.z(), std::sqrt(3.0) / 2, 1e-15);
}

TEST(SpacecraftFile, FailedManeuversFollowModelChoices) {
  std::string t = replaced(kBase, "duration_min = 2.5\n", "duration_min = 2.5\nfailed = true\n");
  t = replaced(
      t, "[initial]",
      "[appendage.deployment]\nfrom_m = 1\nto_m = 5\nduration_min = 3\nfailed = true\n[initial]");
  const auto f = parseSpacecraftFile(t, "c");
  const auto& a = f.description.appendages[0];
  EXPECT_TRUE(a.slew[1].profile.isConstant());
  EXPECT_EQ(a.slew[1].profile.value0, 0.0);  // a failed slew stays at the nominal orientation
  EXPECT_TRUE(a.length.isConstant());
  EXPECT_EQ(a.length.value0, 1.0);  // a failed deployment keeps its initial length
}

TEST(SpacecraftFile, SpinUpReadsItsRateDurationAndStart) {
  const std::string spin =
      "profile = \"spin_up\"\nfrom_deg = 10\nrate_deg_per_min = 120\nstart_min = 1\n"
      "duration_min = 2.5\n";
  const std::string t = replaced(
      kBase,
      "profile = \"sinusoidal\"\nfrom_deg = 0\nto_deg = 30\nstart_min = 1\nduration_min = 2.5\n",
      spin);
  const auto f = parseSpacecraftFile(t, "c");
  const dsdsa::model::Profile& p = f.description.appendages[0].slew[1].profile;
  EXPECT_EQ(p.kind, dsdsa::model::ProfileKind::SpinUp);
  EXPECT_NEAR(p.value0, 10 * kDeg, kExact);
  EXPECT_NEAR(p.rate_per_s, 2 * kDeg, kExact);  // 120 deg/min
  EXPECT_DOUBLE_EQ(p.start_s, 60.0);
  EXPECT_DOUBLE_EQ(p.duration_s, 150.0);
  // The keys of the other profiles are not a spin-up's; its duration is required.
  EXPECT_NE(errorOf(replaced(t, "from_deg = 10\n", "from_deg = 10\nto_deg = 30\n"))
                .find("appendage[1].slew_y.to_deg"),
            std::string::npos);
  EXPECT_EQ(errorOf(replaced(t, "duration_min = 2.5\n", "")),
            "case.toml: appendage[1].slew_y.duration_min: missing (a number is required)");
  EXPECT_EQ(errorOf(replaced(t, "duration_min = 2.5\n", "duration_min = 2.5\nfailed = true\n")),
            "(no error)");
}

TEST(SpacecraftFile, FreeSlewReadsItsHingeSpringAndDamper) {
  const std::string prescribed =
      "mode = \"prescribed\"\nprofile = \"sinusoidal\"\nfrom_deg = 0\nto_deg = 30\nstart_min = "
      "1\nduration_min = 2.5\n";
  const std::string t = replaced(kBase, prescribed,
                                 "mode = \"free\"\nstiffness_nm_per_rad = 2.5\n"
                                 "damping_nms_per_rad = 0.25\nrest_deg = -15\n");
  const auto f = parseSpacecraftFile(t, "c");
  const dsdsa::model::SlewAxis& ax = f.description.appendages[0].slew[1];
  EXPECT_EQ(ax.mode, dsdsa::model::AxisMode::Free);
  EXPECT_DOUBLE_EQ(ax.stiffness_nm_per_rad, 2.5);
  EXPECT_DOUBLE_EQ(ax.damping_nms_per_rad, 0.25);
  EXPECT_NEAR(ax.rest_rad, -15 * kDeg, kExact);
  // Without the keys: the thesis' rigid joint.
  const auto rigid = parseSpacecraftFile(replaced(kBase, prescribed, "mode = \"free\"\n"), "c");
  EXPECT_EQ(rigid.description.appendages[0].slew[1].stiffness_nm_per_rad, 0.0);
  EXPECT_EQ(rigid.description.appendages[0].slew[1].damping_nms_per_rad, 0.0);
  // Negative values are the model's errors with the key; a prescribed slew has no spring.
  EXPECT_EQ(errorOf(replaced(t, "stiffness_nm_per_rad = 2.5", "stiffness_nm_per_rad = -1")),
            "case.toml: appendage[1].slew_y.stiffness_nm_per_rad: -1 N m/rad is not allowed "
            "(must be >= 0)");
  EXPECT_EQ(errorOf(replaced(t, "damping_nms_per_rad = 0.25", "damping_nms_per_rad = -0.5")),
            "case.toml: appendage[1].slew_y.damping_nms_per_rad: -0.5 N m s/rad is not allowed "
            "(must be >= 0)");
  EXPECT_NE(errorOf(replaced(kBase, "duration_min = 2.5\n", "duration_min = 2.5\nrest_deg = 3\n"))
                .find("unknown key 'appendage[1].slew_y.rest_deg'"),
            std::string::npos);
}

TEST(SpacecraftFile, GeometricStiffeningIsOnUnlessTheFileSaysFalse) {
  // docs/model.md section 2.3: default true; the thesis' data files set false.
  EXPECT_TRUE(parseSpacecraftFile(kBase, "c").description.appendages[0].geometric_stiffening);
  const std::string off =
      replaced(kBase, "type = \"beam\"\n", "type = \"beam\"\ngeometric_stiffening = false\n");
  EXPECT_FALSE(parseSpacecraftFile(off, "c").description.appendages[0].geometric_stiffening);
  const auto on = parseSpacecraftFile(off, "c", {"appendage[1].geometric_stiffening=true"});
  EXPECT_TRUE(on.description.appendages[0].geometric_stiffening);
  EXPECT_NE(
      errorOf(replaced(kBase, "type = \"beam\"\n", "type = \"beam\"\ngeometric_stiffening = 1\n"))
          .find("geometric_stiffening"),
      std::string::npos);
}

TEST(SpacecraftFile, SyntaxErrorGivesFileLineColumn) {
  const std::string msg = errorOf(replaced(kBase, "period_min = 90", "period_min = = 90"));
  EXPECT_EQ(msg.rfind("case.toml:4:", 0), 0u) << msg;
  const auto col = msg.substr(std::string("case.toml:4:").size());
  EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(col[0]))) << msg;
}

TEST(SpacecraftFile, UnknownKeyIsNamedWithTheNearestValidKey) {
  EXPECT_EQ(errorOf(replaced(kBase, "eccentricity", "eccentricty")),
            "case.toml: unknown key 'orbit.eccentricty' (did you mean 'orbit.eccentricity'?)");
  EXPECT_EQ(
      errorOf(replaced(kBase, "ei_x_nm2", "ei_x_nm")),
      "case.toml: unknown key 'appendage[1].ei_x_nm' (did you mean 'appendage[1].ei_x_nm2'?)");
  EXPECT_EQ(
      errorOf(replaced(kBase, "pitch_deg", "pitch_dge")).find("unknown key 'initial.pitch_dge'"),
      std::string("case.toml: ").size());
  EXPECT_NE(
      errorOf(replaced(kBase, "pitch_deg", "pich_deg")).find("did you mean 'initial.pitch_deg'?"),
      std::string::npos);
  EXPECT_EQ(errorOf("colour = 1\n" + kBase), "case.toml: unknown key 'colour'");  // nothing near
}

TEST(SpacecraftFile, MissingKeyWrongTypeAndChoices) {
  EXPECT_EQ(errorOf(replaced(kBase, "mass_kg = 1000\n", "")),
            "case.toml: central_body.mass_kg: missing (a number is required)");
  EXPECT_EQ(errorOf(replaced(kBase, "mass_kg = 1000", "mass_kg = \"heavy\"")),
            "case.toml: central_body.mass_kg: expected a number, got a string");
  EXPECT_EQ(errorOf(replaced(kBase, "modes_x = 1", "modes_x = 1.5")),
            "case.toml: appendage[1].modes_x: expected an integer, got a number");
  EXPECT_EQ(errorOf(replaced(kBase, "\"sinusoidal\"", "\"sinusoid\"")),
            "case.toml: appendage[1].slew_y.profile: \"sinusoid\" is not one of \"sinusoidal\", "
            "\"constant_rate\", \"rotation\", \"spin_up\" (did you mean \"sinusoidal\"?)");
  EXPECT_EQ(
      errorOf(replaced(kBase, "ei_y_nm2 = 100\n", "ei_y_nm2 = 100\nd_nm = 5\n")),
      "case.toml: appendage[1].d_nm: is a key of a plate (this appendage has type = \"beam\")");
}

TEST(SpacecraftFile, NonphysicalValueIsTheModelsErrorWithFileAndKey) {
  EXPECT_EQ(errorOf(replaced(kBase, "mass_kg = 10\n", "mass_kg = -10\n")),
            "case.toml: appendage[1].mass_kg: -10 kg is not allowed (must be > 0)");
  EXPECT_EQ(errorOf(replaced(kBase, "eccentricity = 0.1", "eccentricity = 1.2")),
            "case.toml: orbit.eccentricity: 1.2 is not allowed (must be in [0, 0.99]: closer to a "
            "parabola, Kepler's equation no longer gives the true anomaly of a time to 1e-10 "
            "rad)");
  EXPECT_NE(errorOf(replaced(kBase, "duration_min = 2.5", "duration_min = 0"))
                .find("case.toml: appendage[1].slew_y: "),
            std::string::npos);
  // A coordinate this spacecraft does not have; a unit of the wrong kind.
  EXPECT_NE(errorOf(replaced(kBase, "u1_x1_m", "u1_y1_m")).find("no coordinate 'u1_y1'"),
            std::string::npos);
  EXPECT_EQ(errorOf(replaced(kBase, "u1_x1_m", "u1_x1_deg")),
            "case.toml: initial.u1_x1_deg: 'u1_x1' is a modal coordinate: use _m (rates "
            "_rate_m_per_rad)");
}

TEST(SpacecraftFile, OverridesReplaceAndInsertBeforeInterpretation) {
  const auto f =
      parseSpacecraftFile(kBase, "c",
                          {"orbit.eccentricity=0", "appendage[1].slew_y.to_deg = 45",
                           "initial.roll_deg=2", "run.method=\"rkf78\"", "gravity_gradient=false"});
  EXPECT_EQ(f.description.orbit.eccentricity, 0.0);
  EXPECT_NEAR(f.description.appendages[0].slew[1].profile.value1, 45 * kDeg, kExact);
  EXPECT_NEAR(f.initial_q.at("roll"), 2 * kDeg, kExact);
  EXPECT_EQ(f.run.method, "rkf78");
  EXPECT_FALSE(f.description.gravity_gradient);
  // An inserted table (a free slew about x_i; one about the beam's own axis z_i carries no
  // inertia and is rejected, SpacecraftFileLimits.FreeSlewAboutTheBeamsOwnAxis).
  const auto g = parseSpacecraftFile(kBase, "c", {"appendage[1].slew_x.mode=\"free\""});
  EXPECT_EQ(g.description.appendages[0].slew[0].mode, dsdsa::model::AxisMode::Free);
}

TEST(SpacecraftFile, BadOverridesAreErrors) {
  EXPECT_EQ(errorOf(kBase, {"orbit.eccentricty=0"}),
            "case.toml: unknown key 'orbit.eccentricty' (did you mean 'orbit.eccentricity'?)");
  EXPECT_NE(
      errorOf(kBase, {"run.method=rkf78"}).find("--set run.method=rkf78: the value is not TOML"),
      std::string::npos);
  EXPECT_NE(errorOf(kBase, {"orbit.eccentricity"}).find("expected key.path=value"),
            std::string::npos);
  EXPECT_NE(errorOf(kBase, {"appendage[3].mass_kg=1"})
                .find("appendage[3] does not exist (the file has 1)"),
            std::string::npos);
  EXPECT_NE(errorOf(kBase, {"appendage.mass_kg=1"}).find("name the element"), std::string::npos);
}

// Issue 31: a newline in a --set value ended the value; what followed (an unknown key, a table)
// was parsed as more TOML and silently dropped.
TEST(SpacecraftFile, AnOverrideIsOneValue) {
  for (const char* set : {"run.rtol=1e-8\nbogus=1", "run.rtol=1e-8\n[orbit]\nperiod_min=1",
                          "run.rtol=1e-8\r\nrun.atol = 2"}) {
    SCOPED_TRACE(set);
    EXPECT_NE(errorOf(kBase, {set}).find("one TOML value"), std::string::npos)
        << errorOf(kBase, {set});
  }
  // A value may still span lines where TOML allows it, and carry a comment.
  const auto f = parseSpacecraftFile(
      kBase, "c", {"appendage[1].hinge_m=[1,\n 0, 0]", "run.rtol = 1e-8 # tighter"});
  EXPECT_EQ(f.run.rtol, 1e-8);
}

TEST(SpacecraftFile, HashIsFnv1a64OfTheText) {
  // Test vectors of FNV-1a 64 (Fowler, Noll, Vo): "" and "a".
  EXPECT_EQ(dsdsa::io::fnv1a64Hex(""), "cbf29ce484222325");
  EXPECT_EQ(dsdsa::io::fnv1a64Hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(parseSpacecraftFile(kBase, "c").content_hash, dsdsa::io::fnv1a64Hex(kBase));
  EXPECT_NE(parseSpacecraftFile(kBase, "c").content_hash,
            parseSpacecraftFile(kBase + "\n", "c").content_hash);
}

TEST(TextDistance, EditDistanceAndNearest) {
  EXPECT_EQ(dsdsa::io::editDistance("kitten", "sitting"), 3);
  EXPECT_EQ(dsdsa::io::editDistance("", "abc"), 3);
  EXPECT_EQ(dsdsa::io::nearestName("mas_kg", {"mass_kg", "length_m"}), "mass_kg");
  EXPECT_EQ(dsdsa::io::nearestName("zzzzzz", {"mass_kg", "length_m"}), "");
}

}  // namespace

namespace {

TEST(SpacecraftFileDoc, TheAnnotatedExampleParses) {
  std::ifstream in(DSDSA_SOURCE_DIR "/docs/spacecraft-file.md");
  const std::string doc{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const auto a = doc.find("```toml\n"), b = doc.find("```", a + 8);
  ASSERT_NE(a, std::string::npos);
  const auto f = dsdsa::io::parseSpacecraftFile(doc.substr(a + 8, b - a - 8), "docs example");
  EXPECT_EQ(f.description.appendages.size(), 1u);
  EXPECT_DOUBLE_EQ(f.run.step_deg, 0.25);
}

}  // namespace

// Validation at load (issue 12): each bad value is an InputError naming the file, the key
// and what was expected.
namespace {

const std::string kPlate = R"([orbit]
eccentricity = 0
period_min = 90
[central_body]
mass_kg = 1000
j1_kgm2 = 500
j2_kgm2 = 600
j3_kgm2 = 700
[[appendage]]
type = "plate"
mass_kg = 60
length_m = 10
width_m = 2.4
d_nm = 2738
hinge_m = [0, 1, 0]
z_axis = "+y0"
y_axis = "+x0"
plate_modes = [[1, 0], [2, 1]]
)";

void expectError(const std::string& text, const std::vector<std::string>& sets,
                 const std::string& expected) {
  const std::string e = errorOf(text, sets);
  EXPECT_EQ(e.rfind("case.toml: ", 0), 0u) << e;
  EXPECT_NE(e.find(expected), std::string::npos) << e;
}

// Issue 31: numbers in messages had 6 significant digits ("3 m is beyond ... <= 3 m" for
// 3.0000001); they have 12, as the table cells.
TEST(SpacecraftFileLimits, MessagesWriteTwelveDigits) {
  expectError(kBase + "[appendage.deployment]\nfrom_m = 1\nto_m = 5.0000001\nduration_min = 10\n",
              {},
              "deployed length 5.0000001 m is beyond the full length (allowed <= length_m = 5 m)");
  expectError(kBase, {"initial.pitch_deg=3600.0000001"}, "3600.0000001 deg is not allowed");
  expectError(kBase, {"orbit.eccentricity=1.0000000001"}, "1.0000000001 is not allowed");
  expectError(kBase, {"run.rtol=1.00000001"}, "run.rtol: 1.00000001 is not allowed");
}

// Issue 31: a start of 1e308 min was "not finite" (it overflowed on the way to seconds); an
// absurd mass named initial.roll_deg (the mass matrix overflowed). Each names its key and range.
TEST(SpacecraftFileLimits, HugeValuesNameTheirKey) {
  expectError(kBase, {"appendage[1].slew_y.start_min=1e308"},
              "appendage[1].slew_y.start_min: 1e+308 min is beyond the allowed range");
  expectError(kBase, {"appendage[1].slew_y.duration_min=1e308"},
              "appendage[1].slew_y.duration_min: 1e+308 min is beyond the allowed range");
  expectError(kBase, {"orbit.period_min=1e308"}, "orbit.period_min: 1e+308 min is beyond");
  expectError(kBase, {"appendage[1].mass_kg=1e300"},
              "appendage[1].mass_kg: 1e+300 kg is not allowed");
  expectError(kBase, {"central_body.mass_kg=1e300"},
              "central_body.mass_kg: 1e+300 kg is not allowed");
  expectError(
      kBase,
      {"central_body.j1_kgm2=1e300", "central_body.j2_kgm2=1e300", "central_body.j3_kgm2=1e300"},
      "central_body.j1_kgm2: 1e+300 kg m^2 is not allowed");
}

TEST(SpacecraftFileLimits, NonFiniteNumbersInAnyKey) {
  expectError(kBase, {"initial.pitch_deg=nan"},
              "initial.pitch_deg: nan is not allowed (a finite number is required)");
  expectError(kBase, {"central_body.j1_kgm2=inf"}, "central_body.j1_kgm2: inf is not allowed");
  expectError(kBase, {"appendage[1].hinge_m=[0, -inf, 0]"}, "appendage[1].hinge_m: -inf");
  expectError(kBase, {"appendage[1].slew_y.to_deg=nan"}, "appendage[1].slew_y.to_deg: nan");
  expectError(kBase, {"run.rtol=nan"}, "run.rtol: nan");
}

TEST(SpacecraftFileLimits, AbsurdAnglesAndLengths) {
  expectError(kBase, {"initial.pitch_deg=1e308"},
              "initial.pitch_deg: 1e+308 deg is not allowed (must be finite, within +-3600 deg)");
  expectError(kBase, {"orbit.true_anomaly_deg=1e308"},
              "orbit.true_anomaly_deg: 1e+308 deg is not allowed");
  expectError(kBase, {"appendage[1].length_m=1e-308", "appendage[1].deployed_m=1e-308"},
              "appendage[1].length_m: 1e-308 m is not allowed (must be in [0.001, 100000])");
  expectError(kBase, {"initial.u1_x1_m=1e308"}, "initial.u1_x1_m: 1e+308 m is not allowed");
}

TEST(SpacecraftFileLimits, UnusedPhysicalKeysAreRangeChecked) {
  expectError(kBase, {"appendage[1].ei_y_nm2=-1"},
              "appendage[1].ei_y_nm2: -1 N m^2 is not allowed (must be >= 0)");
  expectError(kPlate, {"appendage[1].plate_modes=[]", "appendage[1].d_nm=-5"},
              "appendage[1].d_nm: -5 N m is not allowed (must be >= 0)");
}

TEST(SpacecraftFileLimits, DeploymentFromAMicrometre) {
  expectError(kBase + "[appendage.deployment]\nfrom_m = 1e-6\nto_m = 5\nduration_min = 10\n", {},
              "appendage[1].deployment: deployed length 1e-06 m is too short (must be >= 1% of "
              "length_m, 0.05 m)");
  EXPECT_EQ(errorOf(kBase + "[appendage.deployment]\nfrom_m = 0.5\nto_m = 5\nduration_min = 10\n"),
            "(no error)");
}

TEST(SpacecraftFileLimits, DuplicateModes) {
  EXPECT_EQ(errorOf(kPlate), "(no error)");
  // A required key of the kind (model/kinds/plate_common.cpp), read from its ParameterKey.
  EXPECT_EQ(errorOf(replaced(kPlate, "width_m = 2.4\n", "")),
            "case.toml: appendage[1].width_m: missing (a number is required)");
  expectError(kPlate, {"appendage[1].plate_modes=[[1, 0], [2, 1], [1, 0]]"},
              "appendage[1].plate_modes: [1, 0] is listed twice (each mode once)");
}

TEST(SpacecraftFileLimits, RollAtTheBryantSingularity) {
  expectError(kBase, {"initial.roll_deg=90"},
              "initial.roll_deg: 90 deg is at the Bryant-angle singularity");
  expectError(kBase, {"initial.roll_deg=-90"}, "initial.roll_deg: -90 deg");
  EXPECT_EQ(errorOf(kBase, {"initial.roll_deg=80"}), "(no error)");
}

TEST(SpacecraftFileLimits, FreeSlewAboutTheBeamsOwnAxis) {
  expectError(kBase, {"appendage[1].slew_z.mode=\"free\""},
              "appendage[1].slew_z: a free slew about the beam's own axis z_i carries no inertia");
  // A plate has width across its z_i.
  EXPECT_EQ(errorOf(kPlate, {"appendage[1].slew_z.mode=\"free\""}), "(no error)");
}

// The documented limits leave every thesis case loadable (the shortest deployment starts
// at 1 m of 10 m).
TEST(SpacecraftFileLimits, EveryDataFileLoads) {
  int files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(DSDSA_SOURCE_DIR "/data")) {
    if (e.path().extension() != ".toml") continue;
    EXPECT_NO_THROW((void)dsdsa::io::loadSpacecraftFile(e.path().string())) << e.path();
    ++files;
  }
  EXPECT_GT(files, 50);
}

}  // namespace
