// Fuzzing the spacecraft-file reader (issue 12): generated files, random valid and random
// broken (mutations of every data file, and the hostile cases found by hand), must each either
// run or be rejected as bad input with a one-line message: never another exception (a crash
// or exit 70 in a tool), a NaN in a row, or a hang (ctest's timeout). Deterministic: a fixed
// seed and a fixed number of files; DSDSA_LONG_TESTS=1 runs ten times more.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"
#include "model/spacecraft.hpp"
#include "run/sim_run.hpp"

namespace dsdsa::io {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> dataFiles() {
  std::vector<std::string> texts;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(DSDSA_SOURCE_DIR) / "data"))
    if (e.path().extension() == ".toml") {
      std::ifstream in(e.path());
      texts.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
  std::sort(texts.begin(), texts.end());
  return texts;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string join(const std::vector<std::string>& ls) {
  std::string s;
  for (const auto& l : ls) s += l + "\n";
  return s;
}

/// Values a hostile user types where a number belongs.
const std::vector<std::string> kHostileValues = {
    "nan", "inf", "-inf", "0", "0.0", "-1", "-0.0", "1e308", "-1e308", "1e-308", "5e-324",
    "1e6", "1e-6", "3", "\"text\"", "true", "[1, 2]", "{}", "[]", "1e15", "-1e-300", "360.0"};

/// One random mutation of a valid file.
std::string mutate(const std::string& text, std::mt19937_64& rng) {
  std::vector<std::string> ls = lines(text);
  auto pick = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  std::vector<size_t> assignments;
  for (size_t i = 0; i < ls.size(); ++i)
    if (ls[i].find('=') != std::string::npos && ls[i][0] != '#') assignments.push_back(i);
  switch (pick(8)) {
    case 0:
    case 1:
    case 2: {  // a value replaced by a hostile one
      if (assignments.empty()) break;
      std::string& l = ls[assignments[pick(assignments.size())]];
      l = l.substr(0, l.find('=') + 1) + " " + kHostileValues[pick(kHostileValues.size())];
      break;
    }
    case 3:  // a line deleted
      if (!ls.empty()) ls.erase(ls.begin() + static_cast<long>(pick(ls.size())));
      break;
    case 4:  // a line duplicated (duplicate keys, duplicate tables)
      if (!ls.empty()) {
        const size_t i = pick(ls.size());
        ls.insert(ls.begin() + static_cast<long>(i), ls[i]);
      }
      break;
    case 5: {  // truncated at a random byte
      std::string t = join(ls);
      return t.substr(0, pick(t.size() + 1));
    }
    case 6: {  // control characters and bytes that are not UTF-8
      std::string t = join(ls);
      const char junk[] = {'\0', '\n', '\r', '\t', '\x01', '\x7f', '\xff', '"', '[', '='};
      t.insert(pick(t.size() + 1), 1, junk[pick(sizeof junk)]);
      return t;
    }
    default: {  // an unknown key in a random table
      ls.insert(ls.begin() + static_cast<long>(pick(ls.size() + 1)), "bogus_key_m = 1.0");
      break;
    }
  }
  return join(ls);
}

enum class Outcome { Ran, Stopped, Rejected };

/// Loads, validates and runs a file for a sliver of true anomaly, as dsdsa-sim does. A failed
/// expectation names the file text.
Outcome exercise(const std::string& text) {
  try {
    const SpacecraftFile f = parseSpacecraftFile(text, "fuzz.toml");
    const model::Spacecraft sc(f.description);
    const model::State s0 = initialState(sc, f);
    RunSettings run = f.run;
    run.theta_end_deg = 0.05;  // a sliver: the reader is under test, not the physics
    run.step_deg = 0.025;
    run.rtol = 1e-6;
    run.atol = 1e-9;
    const run::SimResult r = run::simulate(sc, s0, run);
    if (r.stopped) {
      EXPECT_FALSE(r.stop_reason.empty());
      return Outcome::Stopped;
    }
    for (const auto& row : r.rows)
      for (size_t c = 0; c < row.size(); ++c) {
        if (r.columns[c] == "jacobi_rel") continue;
        EXPECT_TRUE(std::isfinite(row[c])) << r.columns[c] << " in a run of\n" << text;
      }
    return Outcome::Ran;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_FALSE(m.empty());
    EXPECT_EQ(m.find('\n'), std::string::npos) << "a message of more than one line: " << m;
    return Outcome::Rejected;
  }
  // Any other exception escapes and fails the test with its message.
}

TEST(SpacecraftFileFuzz, EveryFileRunsOrIsRejectedWithOneLine) {
  const std::vector<std::string> base = dataFiles();
  ASSERT_GT(base.size(), 50u);
  const bool long_run = std::getenv("DSDSA_LONG_TESTS") != nullptr;
  const int count = long_run ? 20000 : 2000;
  std::mt19937_64 rng(20261215);
  int ran = 0, rejected = 0, stopped = 0;
  for (int k = 0; k < count; ++k) {
    std::string text = base[std::uniform_int_distribution<size_t>(0, base.size() - 1)(rng)];
    const int n = std::uniform_int_distribution<int>(0, 3)(rng);  // 0: a valid file as it is
    for (int m = 0; m < n; ++m) text = mutate(text, rng);
    SCOPED_TRACE(::testing::Message() << "file " << k << ":\n" << text);
    switch (exercise(text)) {
      case Outcome::Ran: ++ran; break;
      case Outcome::Stopped: ++stopped; break;
      case Outcome::Rejected: ++rejected; break;
    }
    if (::testing::Test::HasFailure()) break;
  }
  // Both kinds must occur, or the generator tests nothing.
  EXPECT_GT(ran, count / 10);
  EXPECT_GT(rejected, count / 10);
  RecordProperty("ran", ran);
  RecordProperty("rejected", rejected);
  RecordProperty("stopped", stopped);
}

/// The hostile inputs of issue 12, each bad input.
TEST(SpacecraftFileFuzz, TheIssuesHostileInputsAreBadInput) {
  const std::string rigid =
      "[orbit]\neccentricity = 0.0\nperiod_min = 90.0\n[central_body]\nmass_kg = 1000.0\n"
      "j1_kgm2 = 500.0\nj2_kgm2 = 600.0\nj3_kgm2 = 700.0\n";
  const std::string beam =
      rigid + "[[appendage]]\nname = \"b\"\ntype = \"beam\"\nmass_kg = 10.0\nlength_m = 5.0\n"
              "ei_x_nm2 = 1000.0\nhinge_m = [0.0, 0.0, 0.0]\nz_axis = \"+x0\"\ny_axis = \"+y0\"\n"
              "modes_x = 1\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"initial pitch nan", rigid + "[initial]\npitch_deg = nan\n"},
      {"initial pitch 1e308", rigid + "[initial]\npitch_deg = 1e308\n"},
      {"true anomaly 1e308", "[orbit]\neccentricity = 0.0\nperiod_min = 90.0\ntrue_anomaly_deg = "
                             "1e308\n[central_body]\nmass_kg = 1000.0\nj1_kgm2 = 500.0\nj2_kgm2 = "
                             "600.0\nj3_kgm2 = 700.0\n"},
      {"negative EI of an unused direction", beam + "ei_y_nm2 = -1.0\n"},
      {"free slew about the beam's own axis", beam + "[appendage.slew_z]\nmode = \"free\"\n"},
      {"a duplicate plate mode",
       rigid + "[[appendage]]\nname = \"p\"\ntype = \"plate\"\nmass_kg = 10.0\nlength_m = 5.0\n"
               "width_m = 1.0\nd_nm = 1000.0\nhinge_m = [0.0, 0.0, 0.0]\nz_axis = \"+x0\"\n"
               "y_axis = \"+y0\"\nplate_modes = [[1, 0], [1, 0]]\n"},
      {"roll at the Bryant singularity", rigid + "[initial]\nroll_deg = 90.0\n"},
      {"a length of 1e-308", rigid + "[[appendage]]\nname = \"b\"\ntype = \"beam\"\nmass_kg = "
                                     "10.0\nlength_m = 1e-308\nei_x_nm2 = 1000.0\nhinge_m = [0.0, "
                                     "0.0, 0.0]\nz_axis = \"+x0\"\ny_axis = \"+y0\"\nmodes_x = 1\n"},
  };
  for (const auto& [what, text] : cases) {
    SCOPED_TRACE(what);
    EXPECT_EQ(exercise(text), Outcome::Rejected) << text;
  }
}

}  // namespace
}  // namespace dsdsa::io
