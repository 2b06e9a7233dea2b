// Every spacecraft file under data/: it loads, runs, names its figure and is indexed; and the
// physical checks of the thesis cases (docs/model.md section 5, the Chapter 4 and 6 prose).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/linearize.hpp"
#include "io/spacecraft_file.hpp"
#include "support/tool_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using dsdsa::testing::maxAbs;
using dsdsa::testing::parseTable;
using dsdsa::testing::runSim;

constexpr double kK1 = 1.87510407;  // first cantilever root

std::vector<std::string> dataFiles() {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(DSDSA_SOURCE_DIR "/data"))
    if (e.path().extension() == ".toml")
      files.push_back(fs::relative(e.path(), DSDSA_SOURCE_DIR).string());
  std::ranges::sort(files);
  return files;
}

/// Largest first-mode frequency over the orbital rate at the start (plates: EI = D width).
/// It sets how far a smoke run can go cheaply: an explicit integrator needs ~30 steps a
/// period, and a 1 m SFU paddle vibrates at ~1e5 rad per rad of true anomaly.
double stiffestRatio(const dsdsa::io::SpacecraftFile& f) {
  const dsdsa::model::Spacecraft sc(f.description);
  double r = 0;
  for (const auto& a : sc.appendages()) {
    const bool plate = a.kind == dsdsa::model::AppendageKind::Plate;
    if (plate ? a.plate_modes.empty() : a.modes_x + a.modes_y == 0) continue;
    const double ei = plate ? a.d_nm * a.width_m : std::max(a.ei_x_nm2, a.ei_y_nm2);
    const double rho = a.mass_kg / a.length_m, l = a.length.value(0.0);
    r = std::max(r, kK1 * kK1 * std::sqrt(ei / (rho * std::pow(l, 4))) / sc.meanMotion());
  }
  return r;
}

class DataFile : public ::testing::TestWithParam<std::string> {};

TEST_P(DataFile, LoadsNamesItsFigureAndRuns) {
  const std::string path = GetParam();
  const auto f = dsdsa::io::loadSpacecraftFile(DSDSA_SOURCE_DIR "/" + path);
  EXPECT_TRUE(std::regex_search(
      f.title, std::regex("^(Figure [4-6]-[0-9]+|Test Configuration [12]|Beyond the thesis: )")))
      << path << ": title '" << f.title << "'";
  // Two degrees, or half a period of the fastest mode when that is shorter (smoke run).
  const double step_deg = std::min(1.0, 90.0 / std::max(stiffestRatio(f), 1.0));
  std::ostringstream args;
  args << std::setprecision(17) << path << " --quiet --rtol 1e-6 --theta-end " << 2 * step_deg
       << " --step " << step_deg;
  const auto r = runSim(args.str());
  ASSERT_EQ(r.status, 0) << path << ": " << r.err;
  const auto t = parseTable(r.out);
  EXPECT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.columns.front(), "theta_deg");
  EXPECT_EQ(t.columns.back(), "jacobi_rel");
}

INSTANTIATE_TEST_SUITE_P(All, DataFile, ::testing::ValuesIn(dataFiles()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param.substr(5);  // without "data/"
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(DataIndex, MapsEveryFigureAndEveryFile) {
  const std::string index = dsdsa::testing::slurp(DSDSA_SOURCE_DIR "/data/INDEX.md");
  ASSERT_FALSE(index.empty());
  std::vector<std::string> figures;
  for (int k = 2; k <= 10; ++k) figures.push_back("4-" + std::to_string(k));
  for (int k = 2; k <= 9; ++k) figures.push_back("5-" + std::to_string(k));
  figures.push_back("6-3");
  for (int k = 6; k <= 45; ++k) figures.push_back("6-" + std::to_string(k));
  for (const auto& fig : figures)
    EXPECT_NE(index.find("| " + fig + " "), std::string::npos)
        << "Figure " << fig << " not in data/INDEX.md";
  for (const auto& file : dataFiles())
    EXPECT_NE(index.find(file.substr(5)), std::string::npos) << file << " not in data/INDEX.md";
}

/// Chapter 4: the stable files have a positive definite stiffness K at the equilibrium (and so
/// bounded linear motion); the unstable ones an eigenvalue with a positive real part.
TEST(Chapter4, StableAndUnstableFilesAreWhatTheirNamesSay) {
  constexpr double kGrowthFloor = 1e-3;   // rad per rad of theta: clearly unstable
  constexpr double kNeutralRound = 1e-9;  // Re(lambda) of a stable system: round-off of M^-1 K
  for (const auto& file : dataFiles()) {
    if (file.find("data/ch4/") != 0) continue;
    const auto f = dsdsa::io::loadSpacecraftFile(DSDSA_SOURCE_DIR "/" + file);
    const dsdsa::model::Spacecraft sc(f.description);
    dsdsa::model::State eq;
    eq.q = Eigen::VectorXd::Zero(sc.dof());
    eq.qd = eq.q;
    const auto lin = dsdsa::analysis::linearize(sc, eq);
    const Eigen::MatrixXd K = 0.5 * (lin.K + lin.K.transpose());
    const double kmin = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues().minCoeff();
    const auto ev = dsdsa::analysis::linearEigenvalues(lin);
    double growth = 0;
    for (int i = 0; i < ev.size(); ++i) growth = std::max(growth, ev[i].real());
    if (file.find("-stable") != std::string::npos) {
      EXPECT_GT(kmin, 0.0) << file;
      EXPECT_LT(growth, kNeutralRound) << file;
    } else {
      EXPECT_LT(kmin, 0.0) << file;
      EXPECT_GT(growth, kGrowthFloor) << file;
    }
  }
}

// ---- Physical checks through the tool (docs/model.md section 5, thesis Chapter 6 prose).

constexpr double kZero = 1e-12;  // "unexcited": exactly zero up to round-off of the sums

TEST(SfuOrientationA, InPlaneDeploymentLeavesRollYawAndVibrationAtZero) {
  // Figure 6-6(a) over 90 deg: the deployment (60 deg) and the pitch swing after it.
  const auto r = runSim("data/ch6/sfu/fig6-06a.toml --theta-end 90 --step 2 --rtol 1e-8 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = parseTable(r.out);
  for (const char* c : {"yaw_deg", "roll_deg", "u1_x1_m", "u2_x1_m"})
    EXPECT_LT(maxAbs(t, c), kZero) << c;
  // Pitch is excited (Coriolis): the thesis reads about 13 deg (Figure 6-6, Section 6.3.3).
  constexpr double kThesisReadingDeg = 2.0;  // read off a plot
  EXPECT_NEAR(maxAbs(t, "pitch_deg"), 13.0, kThesisReadingDeg);
}

/// Rigid paddles (plate_modes = []): the libration stability of the orientation is the
/// question, and a 10 m flexible paddle costs ~300 steps per degree.
const std::string kRigidPaddles =
    " --set 'appendage[1].plate_modes=[]' --set 'appendage[2].plate_modes=[]'";

TEST(SfuOrientationA, StableForASmallRollDisturbance) {
  // Figure 6-8(a)'s disturbance (roll 1 deg), paddles fully deployed and held, flexible:
  // the roll couples into the out-of-plane paddle vibration (~1000 rad per rad of theta;
  // ~8e5 right-hand sides, under a minute).
  const auto r = runSim(
      "data/ch6/sfu/fig6-08a.toml --orbits 2 --step 5 --rtol 1e-7 --quiet"
      " --set appendage[1].deployment.from_m=10 --set appendage[2].deployment.from_m=10"
      " --set appendage[1].deployment.failed=true --set appendage[2].deployment.failed=true");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = parseTable(r.out);
  EXPECT_DOUBLE_EQ(t.values("theta_deg").back(), 720.0);
  // Bounded: the roll energy moves into yaw and back, no growth (linear theory: both stay
  // ~1 deg; twice that would mean a growing mode).
  EXPECT_LT(maxAbs(t, "roll_deg"), 2.0);
  EXPECT_LT(maxAbs(t, "yaw_deg"), 2.0);
  EXPECT_LT(maxAbs(t, "jacobi_rel"), 1e-6);  // a conservative run
}

TEST(SfuOrientationC, DivergesUnderAThreeDegreeYawDisturbance) {
  // Figure 6-12(b): C is an unstable equilibrium; the retrieval alone (6-12a) leaves it at rest.
  const auto b =
      runSim("data/ch6/sfu/fig6-12b.toml --orbits 2 --step 5 --rtol 1e-7 --angle-limit 45 --quiet" +
             kRigidPaddles);
  EXPECT_EQ(b.status, 3) << b.err;
  EXPECT_NE(b.err.find("exceeds the angle limit 45 deg"), std::string::npos) << b.err;
  const auto a = runSim("data/ch6/sfu/fig6-12a.toml --theta-end 180 --step 5 --rtol 1e-7 --quiet" +
                        kRigidPaddles);
  ASSERT_EQ(a.status, 0) << a.err;
  const auto t = parseTable(a.out);
  for (const char* c : {"yaw_deg", "roll_deg", "pitch_deg"}) EXPECT_LT(maxAbs(t, c), kZero) << c;
}

TEST(Shuttle, ReferenceExcitesOnlyPitchAboutTwelveDegreesInFiveOrbits) {
  const auto r = runSim("data/ch6/shuttle/reference.toml --step 2 --rtol 1e-8 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = parseTable(r.out);
  EXPECT_DOUBLE_EQ(t.values("theta_deg").back(), 1800.0);  // the file's five orbits
  for (const char* c : {"yaw_deg", "roll_deg", "u1_x1_m", "u1_y1_m", "u1_x2_m", "u1_y2_m"})
    EXPECT_LT(maxAbs(t, c), kZero) << c;
  constexpr double kThesisReadingDeg = 1.5;  // "around 12 deg", read off Figure 6-26
  EXPECT_NEAR(maxAbs(t, "pitch_deg"), 12.0, kThesisReadingDeg);
}

TEST(Chapter5, CaseOneKeepsRollAndYawAtZero) {
  const auto r = runSim("data/ch5/case1.toml --theta-end 30 --step 1 --rtol 1e-8 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = parseTable(r.out);
  EXPECT_LT(maxAbs(t, "yaw_deg"), kZero);
  EXPECT_LT(maxAbs(t, "roll_deg"), kZero);
  EXPECT_GT(maxAbs(t, "pitch_deg"), 1.0);  // the in-plane slew drives pitch (degrees)
}

}  // namespace

namespace {

/// Chapter 5, Case 1 against the thesis' Butenin solution after the slew (Section 5.3):
/// psi = -0.0798 + 0.0190 sin(1.4431 theta + 1.0589), u = -0.0005 + 0.0213 sin(66.0603 theta
/// - 7.3535). The mean pitch and the vibration frequency are compared; the approximate
/// solution "agrees quite well" with the thesis' numerical one, hence the tolerances.
TEST(Chapter5, CaseOneAfterTheSlewMatchesButenin) {
  const auto r = runSim("data/ch5/case1.toml --theta-end 360 --step 0.02 --rtol 1e-9 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = parseTable(r.out);
  const auto th = t.values("theta_deg"), psi = t.values("pitch_deg"), u = t.values("u1_x1_m");
  constexpr double kSlewEndDeg = 10, kSettleDeg = 2;  // skip the slew and a little after it
  double sum = 0, usum = 0;
  int n = 0;
  for (size_t i = 0; i < th.size(); ++i)
    if (th[i] >= kSlewEndDeg + kSettleDeg) {
      sum += psi[i];
      usum += u[i];
      ++n;
    }
  constexpr double kButeninPitchDeg = -0.0798 * 180 / M_PI;  // -4.57 deg
  constexpr double kApproximateDeg = 0.5;  // first-order solution vs. the full equations
  EXPECT_NEAR(sum / n, kButeninPitchDeg, kApproximateDeg);
  // Frequency from the zero crossings of u about its mean over 60 deg after the slew.
  const double umean = usum / n;
  std::vector<double> crossings;
  for (size_t i = 1; i < th.size(); ++i)
    if (th[i - 1] >= kSlewEndDeg + kSettleDeg && th[i] <= 72 &&
        (u[i - 1] - umean) * (u[i] - umean) < 0)
      crossings.push_back(th[i]);
  ASSERT_GT(crossings.size(), 10u);
  const double span_rad = (crossings.back() - crossings.front()) * M_PI / 180;
  const double freq = (static_cast<double>(crossings.size()) - 1) / 2 * 2 * M_PI / span_rad;
  constexpr double kButeninFreq = 66.0603;  // rad per rad of theta (r_s = 60 plus coupling)
  // 1.5%: the approximate solution vs. the full equations; sampling 0.02 deg over 60 deg
  // adds < 0.1%.
  constexpr double kFreqTol = 1.0;
  EXPECT_NEAR(freq, kButeninFreq, kFreqTol);
}

}  // namespace
