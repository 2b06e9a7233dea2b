// [appendage.translation] (docs/spacecraft-file.md; docs/model.md section 1.9): the keys in SI,
// and every bad input an error of one line with the file, the line and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"

namespace {

using dsdsa::InputError;
using dsdsa::io::parseSpacecraftFile;

const std::string kHead = R"(title = "carried beam"
gravity_gradient = false
[orbit]
eccentricity = 0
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
hinge_m = [1, 2, 0]
z_axis = "+x0"
y_axis = "+z0"
modes_x = 1
)";

/// The file with a translation table of `body` (lines "key = value").
std::string withTranslation(const std::string& body) {
  return kHead + "[appendage.translation]\n" + body;
}

const std::string kTable =
    "axis = \"-y0\"\nfrom_m = -1\nto_m = 3\nstart_min = 2\nduration_min = 5\n";

/// The 1-based line of the first line of `text` that starts with `start`.
int lineOf(const std::string& text, const std::string& start) {
  int line = 1;
  for (size_t p = 0; p < text.size(); p = text.find('\n', p) + 1, ++line) {
    if (text.compare(p, start.size(), start) == 0) return line;
    if (text.find('\n', p) == std::string::npos) break;
  }
  ADD_FAILURE() << "no line starts with " << start;
  return -1;
}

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

TEST(TranslationReader, ReadsTheTableInSI) {
  const auto f = parseSpacecraftFile(withTranslation(kTable), "case.toml");
  const auto& a = f.description.appendages.at(0);
  ASSERT_TRUE(a.translation.has_value());
  EXPECT_EQ(a.translation->axis_body, Eigen::Vector3d(0, -1, 0));
  const dsdsa::model::Profile& s = a.translation->offset;
  EXPECT_EQ(s.kind, dsdsa::model::ProfileKind::ConstantRate);  // as a deployment
  EXPECT_EQ(s.value0, -1.0);
  EXPECT_EQ(s.value1, 3.0);
  EXPECT_EQ(s.start_s, 120.0);
  EXPECT_EQ(s.duration_s, 300.0);
  EXPECT_EQ(a.hinge_body_m, Eigen::Vector3d(1, 2, 0));  // the track's origin
  EXPECT_EQ(f.spacecraft->breakPoints(), (std::vector<double>{120.0, 420.0}));
  EXPECT_TRUE(f.spacecraft->hasPrescribedMotion());
}

TEST(TranslationReader, SinusoidalProfileAndDefaults) {
  const auto f =
      parseSpacecraftFile(withTranslation("axis = \"+z0\"\nfrom_m = 0\nto_m = 2\nduration_min = 1\n"
                                          "profile = \"sinusoidal\"\n"),
                          "case.toml");
  const auto& s = f.description.appendages.at(0).translation->offset;
  EXPECT_EQ(s.kind, dsdsa::model::ProfileKind::Sinusoidal);
  EXPECT_EQ(s.start_s, 0.0);  // start_min defaults to 0
  EXPECT_EQ(f.description.appendages[0].translation->axis_body, Eigen::Vector3d(0, 0, 1));
}

TEST(TranslationReader, FailedTranslationKeepsTheHingeAtFromM) {
  const auto f = parseSpacecraftFile(withTranslation(kTable + "failed = true\n"), "case.toml");
  const auto& t = *f.description.appendages.at(0).translation;
  EXPECT_TRUE(t.offset.isConstant());
  EXPECT_EQ(t.offset.value0, -1.0);
  EXPECT_FALSE(f.spacecraft->hasPrescribedMotion());
  EXPECT_TRUE(f.spacecraft->breakPoints().empty());
  // The keys are still checked (as a failed slew's).
  const std::string bad =
      withTranslation(replaced(kTable, "duration_min = 5", "duration_min = 0") + "failed = true\n");
  EXPECT_EQ(errorOf(bad), "case.toml:" + std::to_string(lineOf(bad, "duration_min")) +
                              ": appendage[1].translation.duration_min: 0 min is not allowed "
                              "(must be > 0)");
}

TEST(TranslationReader, NoTableNoTranslation) {
  const auto f = parseSpacecraftFile(kHead, "case.toml");
  EXPECT_FALSE(f.description.appendages.at(0).translation.has_value());
  EXPECT_FALSE(f.spacecraft->hasPrescribedMotion());
}

struct BadCase {
  std::string table;     ///< the translation table's lines
  std::string line_key;  ///< the line the message names starts with this ("" : the table's)
  std::string message;   ///< after "case.toml:LINE: "
};

TEST(TranslationReader, EveryBadInputNamesFileLineAndKey) {
  const std::string k = "appendage[1].translation.";
  const std::vector<BadCase> cases = {
      {replaced(kTable, "\"-y0\"", "\"+w0\""), "axis",
       k + "axis: \"+w0\" is not an axis (expected \"+x0\", \"-x0\", \"+y0\", \"-y0\", \"+z0\" "
           "or \"-z0\")"},
      {replaced(kTable, "\"-y0\"", "\"y\""), "axis",
       k + "axis: \"y\" is not an axis (expected \"+x0\", \"-x0\", \"+y0\", \"-y0\", \"+z0\" or "
           "\"-z0\")"},
      {replaced(kTable, "\"-y0\"", "3"), "axis", k + "axis: expected a string, got an integer"},
      {replaced(kTable, "axis = \"-y0\"\n", ""), "", k + "axis: missing (a string is required)"},
      {replaced(kTable, "from_m = -1\n", ""), "", k + "from_m: missing (a number is required)"},
      {replaced(kTable, "to_m = 3\n", ""), "", k + "to_m: missing (a number is required)"},
      {replaced(kTable, "duration_min = 5\n", ""), "",
       k + "duration_min: missing (a number is required)"},
      {replaced(kTable, "from_m = -1", "from_m = nan"), "from_m",
       k + "from_m: nan is not allowed (a finite number is required)"},
      {replaced(kTable, "to_m = 3", "to_m = -inf"), "to_m",
       k + "to_m: -inf is not allowed (a finite number is required)"},
      {replaced(kTable, "to_m = 3", "to_m = \"3\""), "to_m",
       k + "to_m: expected a number, got a string"},
      {replaced(kTable, "start_min = 2", "start_min = inf"), "start_min",
       k + "start_min: inf is not allowed (a finite number is required)"},
      {replaced(kTable, "duration_min = 5", "duration_min = 0"), "duration_min",
       k + "duration_min: 0 min is not allowed (must be > 0)"},
      {replaced(kTable, "duration_min = 5", "duration_min = -2"), "duration_min",
       k + "duration_min: -2 min is not allowed (must be > 0)"},
      {replaced(kTable, "start_min = 2", "start_min = -1"), "start_min",
       k + "start_min: -1 min is before the run starts (allowed: >= 0)"},
      {kTable + "profile = \"rotation\"\n", "profile",
       k + "profile: \"rotation\" is not one of \"constant_rate\", \"sinusoidal\""},
      {kTable + "failed = 1\n", "failed", k + "failed: expected true or false, got an integer"},
      // The hinge stays within the limits of hinge_m (100 km on each body axis) at both ends.
      {replaced(kTable, "to_m = 3", "to_m = -2e5"), "to_m",
       k + "to_m: -200000 m puts the hinge at (1, 200002, 0) m, beyond 100000 m on a body axis "
           "(the limit of hinge_m)"},
      {replaced(kTable, "from_m = -1", "from_m = 100003"), "from_m",
       k + "from_m: 100003 m puts the hinge at (1, -100001, 0) m, beyond 100000 m on a body axis "
           "(the limit of hinge_m)"},
  };
  for (const BadCase& c : cases) {
    const std::string text = withTranslation(c.table);
    const int line = lineOf(text, c.line_key.empty() ? "[appendage.translation]" : c.line_key);
    const std::string err = errorOf(text);
    SCOPED_TRACE(c.table);
    EXPECT_EQ(err.find('\n'), std::string::npos) << "one line: " << err;
    EXPECT_EQ(err, "case.toml:" + std::to_string(line) + ": " + c.message);
  }
}

TEST(TranslationReader, UnknownKeysAndAWrongType) {
  EXPECT_EQ(errorOf(withTranslation(kTable + "speed_m_per_min = 1\n")),
            "case.toml: unknown key 'appendage[1].translation.speed_m_per_min'");
  EXPECT_EQ(errorOf(withTranslation(kTable + "strat_min = 1\n")),
            "case.toml: unknown key 'appendage[1].translation.strat_min' (did you mean "
            "'appendage[1].translation.start_min'?)");
  EXPECT_EQ(
      errorOf(kHead + "translation = 3\n"),
      "case.toml: appendage[1].translation: expected a table ([appendage[1].translation]), got "
      "an integer");
}

// With --set overrides the parsed copy has no lines: the message keeps the file and the key.
TEST(TranslationReader, OverridesKeepFileAndKey) {
  EXPECT_EQ(errorOf(withTranslation(kTable), {"appendage[1].translation.duration_min=-1"}),
            "case.toml: appendage[1].translation.duration_min: -1 min is not allowed (must be "
            "> 0)");
  const auto f = parseSpacecraftFile(withTranslation(kTable), "case.toml",
                                     {"appendage[1].translation.to_m=7"});
  EXPECT_EQ(f.description.appendages[0].translation->offset.value1, 7.0);
}

}  // namespace
