// dsdsa-equilibria --nominal, --periodic, --jobs and the cell format (issue 17): the built
// binary on small spacecraft files and on data/ch4.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dynamics/integrate.hpp"
#include "io/spacecraft_file.hpp"
#include "model/spacecraft.hpp"
#include "support/tool_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using dsdsa::testing::slurp;
using Result = dsdsa::testing::ToolResult;

const std::string kData = DSDSA_SOURCE_DIR "/data/";

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) cells.push_back(cell);
  if (!line.empty() && line.back() == sep) cells.push_back("");
  return cells;
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> meta;
  std::string cell(size_t row, const std::string& col) const {
    for (size_t j = 0; j < header.size(); ++j)
      if (header[j] == col) return rows.at(row).at(j);
    ADD_FAILURE() << "no column " << col;
    return "";
  }
};

Table parse(const std::string& text) {
  Table t;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      t.meta.push_back(line);
      continue;
    }
    const std::vector<std::string> cells = split(line, '\t');
    if (t.header.empty())
      t.header = cells;
    else
      t.rows.push_back(cells);
  }
  return t;
}

/// The output without its one run-dependent line (the wall time).
std::string withoutTime(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("# time: ", 0) != 0) out += line + "\n";
  return out;
}

class EquilibriaPeriodic : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("dsdsa-equilibria-periodic-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));  // two test runs at once never share it
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }
  /// A rigid body in an orbit of eccentricity e (J1 < J2 < J3: Lagrange at the identity).
  std::string rigid(double e, const std::string& extra = "") const {
    std::ostringstream s;
    s << "title = \"rigid\"\n[orbit]\neccentricity = " << e << "\nperiod_min = 90.0\n"
      << extra
      << "[central_body]\nmass_kg = 1000.0\nj1_kgm2 = 100.0\nj2_kgm2 = 500.0\n"
         "j3_kgm2 = 580.0\n";
    write("rigid.toml", s.str());
    return path("rigid.toml");
  }

  Result run(const std::string& args) const {
    const std::string cmd = std::string(DSDSA_BINARY_DIR "/dsdsa-equilibria ") + args + " >" +
                            path("out") + " 2>" + path("err");
    const int rc = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    r.out = slurp(path("out"));
    r.err = slurp(path("err"));
    return r;
  }

  fs::path dir_;
};

TEST_F(EquilibriaPeriodic, HelpHasAnExampleOfEachNewFlag) {
  const Result r = run("--help");
  ASSERT_EQ(r.status, 0);
  for (const char* flag : {"--nominal", "--periodic", "--jobs"}) {
    const std::string example = std::string(" ") + flag;
    // in the "Examples:" part, not only in the options' list
    const size_t ex = r.out.find("Examples:"), opts = r.out.find("OPTIONS");
    ASSERT_NE(ex, std::string::npos);
    const size_t at = r.out.find(example, ex);
    EXPECT_TRUE(at != std::string::npos && (opts == std::string::npos || at < opts)) << flag;
  }
}

// The nominal row is the search's row of the same equilibrium: every text cell equal, every
// number equal to 1e-9 (the two Newton solves start from different points, so the zeros
// may differ at round-off, ~1e-16); only index and hits differ by construction.
TEST_F(EquilibriaPeriodic, NominalRowIsTheMatchingSearchRow) {
  for (const char* f : {"ch4/orientation-a-stable.toml", "ch4/orientation-c-unstable.toml",
                        "ch4/orientation-e-stable.toml"}) {
    SCOPED_TRACE(f);
    const Result n = run(kData + f + " --nominal"), s = run(kData + f);
    ASSERT_EQ(n.status, 0) << n.err;
    ASSERT_EQ(s.status, 0) << s.err;
    const Table tn = parse(n.out), ts = parse(s.out);
    ASSERT_EQ(tn.rows.size(), 1u);
    ASSERT_EQ(tn.header, ts.header);
    EXPECT_EQ(tn.cell(0, "hits"), "1");
    size_t match = ts.rows.size();
    for (size_t i = 0; i < ts.rows.size(); ++i) {
      bool same = true;
      for (size_t j = 0; j < ts.header.size() && same; ++j) {
        const std::string& h = ts.header[j];
        if (h == "index" || h == "hits") continue;
        const std::string &a = tn.rows[0][j], &b = ts.rows[i][j];
        char* end = nullptr;
        const double va = std::strtod(a.c_str(), &end);
        const bool numeric = !a.empty() && *end == '\0';
        if (!numeric) {
          same = a == b;
        } else {
          const double vb = std::strtod(b.c_str(), &end);
          same =
              !b.empty() && *end == '\0' && std::abs(va - vb) <= 1e-9 * std::max(1.0, std::abs(vb));
        }
      }
      if (same) {
        EXPECT_EQ(match, ts.rows.size()) << "two search rows match";
        match = i;
      }
    }
    EXPECT_LT(match, ts.rows.size()) << "no search row matches the nominal one:\n" << n.out;
  }
}

TEST_F(EquilibriaPeriodic, CellsHaveNoSpaceAndNoNegativeZero) {
  std::vector<std::string> outputs;
  for (const auto& e : fs::directory_iterator(kData + "ch4")) {
    const std::string f = e.path().string();
    const Result s = run(f);
    ASSERT_EQ(s.status, 0) << f << ": " << s.err;
    outputs.push_back(s.out);
    const Result c =
        run(f + " --chart central_body.j1_kgm2=-0.0:600:2 central_body.j2_kgm2=500:700:2");
    ASSERT_EQ(c.status, 0) << f << ": " << c.err;
    outputs.push_back(c.out);
  }
  const Result p = run(rigid(0.02) + " --periodic --nominal");
  ASSERT_EQ(p.status, 0) << p.err;
  outputs.push_back(p.out);
  const Result pc =
      run(rigid(0.02) +
          " --periodic --chart central_body.j1_kgm2=100:200:2 orbit.eccentricity=0:0.02:2");
  ASSERT_EQ(pc.status, 0) << pc.err;
  outputs.push_back(pc.out);
  int cells = 0, negative_zero_candidates = 0;
  for (const std::string& out : outputs) {
    const Table t = parse(out);
    ASSERT_FALSE(t.rows.empty());
    for (const auto& row : t.rows) {
      ASSERT_EQ(row.size(), t.header.size());
      for (const std::string& c : row) {
        ++cells;
        EXPECT_EQ(c.find(' '), std::string::npos) << "'" << c << "'";
        EXPECT_NE(c, "-0");
        negative_zero_candidates += c == "0";
      }
    }
  }
  EXPECT_GT(cells, 10000);
  EXPECT_GT(negative_zero_candidates, 100);  // zeros are written, and as "0"
}

TEST_F(EquilibriaPeriodic, ChartsWithOneOrTwoJobsAreIdentical) {
  for (const std::string& args :
       {kData + "ch4/orientation-a-stable.toml --chart central_body.j2_kgm2=560:640:3 "
                "central_body.j3_kgm2=580:660:3",
        rigid(0.02) +
            " --periodic --chart central_body.j1_kgm2=100:550:3 orbit.eccentricity=0:0.02:2"}) {
    const Result one = run(args + " --jobs 1"), two = run(args + " --jobs 2");
    ASSERT_EQ(one.status, 0) << one.err;
    ASSERT_EQ(two.status, 0) << two.err;
    EXPECT_EQ(withoutTime(one.out), withoutTime(two.out));
    EXPECT_NE(one.out.find("# time: "), std::string::npos);
    EXPECT_NE(two.out.find("on 2 threads"), std::string::npos);
  }
  EXPECT_EQ(run(rigid(0.0) + " --chart central_body.j1_kgm2=100:200:2 "
                             "central_body.j2_kgm2=500:600:2 --jobs -1")
                .status,
            2);
}

// The periodic chart's rows follow the existing chart syntax (KEY1 outer) whichever key is
// the eccentricity; at e = 0 the verdict is the equilibrium's linear one (J1 = 550 > J2:
// pitch unstable); the multipliers' product is 1.
TEST_F(EquilibriaPeriodic, PeriodicChartEitherKeyOrder) {
  const std::string f = rigid(0.1);
  const Result a =
      run(f + " --periodic --chart central_body.j1_kgm2=100:550:2 orbit.eccentricity=0:0.03:2");
  const Result b =
      run(f + " --periodic --chart orbit.eccentricity=0:0.03:2 central_body.j1_kgm2=100:550:2");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const Table ta = parse(a.out), tb = parse(b.out);
  ASSERT_EQ(ta.rows.size(), 4u);
  ASSERT_EQ(tb.rows.size(), 4u);
  EXPECT_EQ(ta.header[0], "central_body.j1_kgm2");
  EXPECT_EQ(tb.header[0], "orbit.eccentricity");
  for (size_t i = 0; i < 2; ++i)
    for (size_t j = 0; j < 2; ++j) {
      const std::vector<std::string>&ra = ta.rows[i * 2 + j], &rb = tb.rows[j * 2 + i];
      EXPECT_EQ(ra[0], rb[1]);
      EXPECT_EQ(ra[1], rb[0]);
      for (size_t k = 2; k < ra.size(); ++k) EXPECT_EQ(ra[k], rb[k]) << ta.header[k];
    }
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(ta.cell(i, "converged"), "1");
    EXPECT_NEAR(std::stod(ta.cell(i, "multiplier_product")), 1.0, 1e-8);
  }
  EXPECT_EQ(ta.cell(0, "floquet_stable"), "1");  // J1 = 100, e = 0
  EXPECT_EQ(ta.cell(2, "floquet_stable"), "0");  // J1 = 550, e = 0
  EXPECT_EQ(run(f + " --periodic --chart orbit.eccentricity=0.1:0:2 central_body.j1_kgm2=100:550:2")
                .status,
            2);
}

// The initial state of a periodic solution, given to the spacecraft reader under its own
// column names (dsdsa-sim's [initial] keys) with central_body.reference = its chart,
// returns to itself after one orbit of the project's integrator; the multipliers' product
// is 1. The file starts at true anomaly 30 deg near pitch 180 deg, so the solution is the
// one grown from the equilibrium x0 = -X, y0 = -Y in the chart centred on it.
TEST_F(EquilibriaPeriodic, InitialStateClosesAfterOneOrbitInTheSimulator) {
  const std::string f = rigid(0.05, "true_anomaly_deg = 30.0\n");
  write("rigid-init.toml", slurp(f) + "[initial]\npitch_deg = 175.0\n");
  const Result r = run(path("rigid-init.toml") + " --periodic --nominal");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = parse(r.out);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.cell(0, "verdict_floquet") == "not_converged", false);
  EXPECT_EQ(t.cell(0, "eccentricity"), "0.05");
  EXPECT_EQ(t.cell(0, "true_anomaly_deg"), "30");
  EXPECT_EQ(t.cell(0, "orientation"), "x0=-X,y0=-Y,z0=+Z");
  const std::string chart = t.cell(0, "chart");
  EXPECT_EQ(chart, "x0=-X,y0=-Y,z0=+Z");
  EXPECT_NEAR(std::stod(t.cell(0, "multiplier_product")), 1.0, 1e-8);
  // The state under the reader's keys: every column from yaw_deg to the last rate.
  std::vector<std::string> sets = {"central_body.reference=[\"" + chart.substr(3, 2) + "\", \"" +
                                   chart.substr(9, 2) + "\", \"" + chart.substr(15, 2) + "\"]"};
  int named = 0;
  for (size_t j = 0; j < t.header.size(); ++j) {
    const std::string& h = t.header[j];
    const bool state =
        (h.size() > 4 && h.compare(h.size() - 4, 4, "_deg") == 0 && h != "true_anomaly_deg") ||
        h.find("_rate_") != std::string::npos;
    if (!state) continue;
    sets.push_back("initial." + h + "=" + t.rows[0][j]);
    ++named;
  }
  EXPECT_EQ(named, 6);
  const dsdsa::io::SpacecraftFile file = dsdsa::io::loadSpacecraftFile(f, sets);
  const dsdsa::model::Spacecraft sc(file.description);
  const dsdsa::model::State s0 = dsdsa::io::initialState(sc, file);
  EXPECT_GT(std::abs(s0.qd[2]), 1e-3);  // the forced pitch rate is there
  dsdsa::dynamics::IntegratorOptions o;
  o.rtol = 1e-13;
  o.atol = 1e-14;
  o.method = dsdsa::dynamics::Method::Rkf78;
  const double th0 = 30.0 * M_PI / 180.0;
  const dsdsa::dynamics::IntegrationResult res =
      dsdsa::dynamics::integrate(sc, s0, {th0, th0 + 2 * M_PI}, o);
  ASSERT_FALSE(res.stopped) << res.stop_reason;
  const dsdsa::model::State& end = res.samples.back();
  EXPECT_LT((end.q - s0.q).cwiseAbs().maxCoeff(), 1e-9) << (end.q - s0.q).transpose();
  EXPECT_LT((end.qd - s0.qd).cwiseAbs().maxCoeff(), 1e-9) << (end.qd - s0.qd).transpose();
}

TEST_F(EquilibriaPeriodic, PeriodicTableOfEveryEquilibrium) {
  const Result r = run(rigid(0.02) + " --periodic --starts 20 --jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = parse(r.out);
  ASSERT_EQ(t.rows.size(), 24u);
  int stable = 0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t.cell(i, "equilibrium"), std::to_string(i + 1));
    EXPECT_EQ(t.cell(i, "eccentricity"), "0.02") << t.cell(i, "orientation");
    EXPECT_NEAR(std::stod(t.cell(i, "multiplier_product")), 1.0, 1e-6);
    const std::string v = t.cell(i, "verdict_floquet");
    // an unstable equilibrium of the circular orbit stays unstable at small e
    if (t.cell(i, "linear_verdict_e0") == "unstable") {
      EXPECT_EQ(v, "unstable");
    }
    stable += v == "stable";
  }
  EXPECT_LE(stable, 4);  // at most the four Lagrange orientations
  bool noted = false;
  for (const std::string& m : t.meta) noted |= m.find("modulus <= 1 + 1e-06") != std::string::npos;
  EXPECT_TRUE(noted) << "the Floquet tolerance is stated";
  EXPECT_EQ(run(rigid(0.02)).status, 2);  // no --periodic: an eccentric orbit is bad input
}

}  // namespace
