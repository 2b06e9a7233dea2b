// dsdsa-sweep end to end: a 3-point grid run locally through GNU parallel, its summary against
// the runs' own tables and against a direct dsdsa-sim run, and the Slurm script it writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "run/sweep.hpp"
#include "support/tool_helpers.hpp"

namespace dsdsa::testing {
namespace {

namespace fs = std::filesystem;

ToolResult runSweep(const std::string& args) {
  const auto dir = scratchDir();
  const std::string cmd = "cd " DSDSA_SOURCE_DIR " && " DSDSA_BINARY_DIR "/dsdsa-sweep " + args +
                          " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

constexpr const char* kFile = "data/ch6/shuttle/reference.toml";
constexpr const char* kKey = "central_body.j1_kgm2";

TEST(SweepTool, ThreePointGridLocally) {
  const fs::path folder = scratchDir() / "sweep";
  fs::remove_all(folder);
  const ToolResult r = runSweep(std::string(kFile) + " --grid " + kKey +
                                "=1.0e6:1.2e6:3 --jobs 2 --out " + folder.string() +
                                " -- --theta-end 20 --step 5");
  ASSERT_EQ(r.status, 0) << r.err;
  const io::Table t = parseTable(r.out);
  ASSERT_EQ(t.rows.size(), 3u);
  const std::vector<double> keys = t.values(kKey);
  EXPECT_DOUBLE_EQ(keys[0], 1.0e6);
  EXPECT_DOUBLE_EQ(keys[1], 1.1e6);
  EXPECT_DOUBLE_EQ(keys[2], 1.2e6);
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(t.values("exit_status")[i], 0.0);
    // The summary is the run's own table reduced: max |pitch| and max |u| of appendage 1.
    const io::Table run = io::readTableFile(folder / run::runTableName(i));
    EXPECT_EQ(t.values("max_abs_pitch_deg")[i], maxAbs(run, "pitch_deg"));
    EXPECT_EQ(t.values("max_abs_yaw_deg")[i], maxAbs(run, "yaw_deg"));
    double u = 0;
    for (const auto& c : run.columns)
      if (c.rfind("u1_", 0) == 0) u = std::max(u, maxAbs(run, c));
    EXPECT_EQ(t.values("max_abs_u1_m")[i], u);
  }
  // Grid point 1 is the same run as dsdsa-sim with the key set by hand.
  const ToolResult direct = runSim(std::string(kFile) + " --set " + kKey +
                                   "=1.1e6 --theta-end 20 --step 5 -q");
  ASSERT_EQ(direct.status, 0) << direct.err;
  EXPECT_EQ(t.values("max_abs_pitch_deg")[1], maxAbs(parseTable(direct.out), "pitch_deg"));
  // Different inertia, different motion: the grid really varied the key.
  EXPECT_NE(t.values("max_abs_pitch_deg")[0], t.values("max_abs_pitch_deg")[2]);
  EXPECT_TRUE(fs::exists(folder / "joblog"));
  EXPECT_TRUE(fs::exists(folder / "summary.tsv"));
  // Running again resumes: nothing is re-run, the same table comes out.
  const auto stamp = fs::last_write_time(folder / run::runTableName(0));
  const ToolResult again = runSweep(std::string(kFile) + " --grid " + kKey +
                                    "=1.0e6:1.2e6:3 --jobs 2 --out " + folder.string() +
                                    " -- --theta-end 20 --step 5");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(fs::last_write_time(folder / run::runTableName(0)), stamp);
  auto rows = [](const std::string& text) {  // the table without its '#' lines
    std::string out, line;
    std::istringstream in(text);
    while (std::getline(in, line))
      if (line.rfind('#', 0) != 0) out += line + '\n';
    return out;
  };
  EXPECT_EQ(rows(again.out), rows(r.out));
}

TEST(SweepTool, SlurmScriptIsAJobArrayOverTheJobsFile) {
  const fs::path folder = scratchDir() / "slurm";
  fs::remove_all(folder);
  const ToolResult r = runSweep(std::string(kFile) + " --grid " + kKey + "=1e6:2e6:3 --grid " +
                                "orbit.period_min=90:100:2 --slurm --out " + folder.string() +
                                " -- --theta-end 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const std::string script = slurp(folder / "sweep.slurm");
  EXPECT_NE(script.find("#SBATCH --array=0-5\n"), std::string::npos) << script;
  EXPECT_NE(script.find("SLURM_ARRAY_TASK_ID + 1"), std::string::npos);
  const std::string jobs = slurp(folder / "jobs.txt");
  EXPECT_EQ(std::count(jobs.begin(), jobs.end(), '\n'), 6);
  // Last axis fastest: job 2 (0-based 1) is the first inertia with the second period.
  std::istringstream lines(jobs);
  std::string line;
  std::getline(lines, line);
  std::getline(lines, line);
  // Integral values as TOML integers (an integer key takes them, a number key reads them as
  // the same double).
  EXPECT_NE(line.find("--set " + std::string(kKey) + "=1000000 "), std::string::npos) << line;
  EXPECT_NE(line.find("--set orbit.period_min=100 "), std::string::npos) << line;
  EXPECT_NE(line.find("--theta-end 1 -q -o"), std::string::npos) << line;
}

TEST(SweepTool, BadInputIsExit2WithOneLine) {
  for (const std::string& args :
       {std::string(kFile) + " --grid nonsense", std::string("data --grid a=1:2:2"),
        std::string(kFile) + " --grid a=1:2:2 --grid a=3:4:2", std::string(kFile)}) {
    SCOPED_TRACE(args);
    const ToolResult r = runSweep(args);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("dsdsa-sweep: ", 0), 0u) << r.err;
  }
}

TEST(SweepShellQuote, RoundTripsThroughTheShell) {
  for (const char* w : {"plain", "a b", "it's", "$HOME", "x\ny", "appendage[1].k=2.0"}) {
    const std::string cmd = "printf %s " + run::shellQuote(w);
    FILE* p = popen(cmd.c_str(), "r");
    std::string got;
    for (int c; (c = fgetc(p)) != EOF;) got += static_cast<char>(c);
    pclose(p);
    EXPECT_EQ(got, std::string(w));
  }
}

}  // namespace
}  // namespace dsdsa::testing
