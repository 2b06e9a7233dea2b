// dsdsa-sweep against hostile input (issue 31): no word of the command line can make the jobs
// file or the Slurm script run a command of its own, the keys are checked before anything runs,
// and what cannot be done is exit 2 with one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run/sweep.hpp"
#include "support/tool_helpers.hpp"

namespace dsdsa::testing {
namespace {

namespace fs = std::filesystem;
using run::shellQuote;

const std::string kFile = DSDSA_SOURCE_DIR "/data/ch6/shuttle/reference.toml";
const std::string kKey = "central_body.j1_kgm2";

bool haveParallel() { return std::system("command -v parallel >/dev/null 2>&1") == 0; }

/// No file named PWNED... (what the injected commands would make) anywhere under `dir`.
void expectNothingPlanted(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().filename().string().rfind("PWNED", 0), 0u) << e.path();
}

// A newline in any word would end a line of jobs.txt (read line by line by GNU parallel and by
// the Slurm script) and start a command of its own: every such word is refused, naming it.
TEST(SweepSafety, ControlCharactersAreRefusedNamingTheOption) {
  const fs::path dir = scratchDir();
  const std::string evil = "x\ntouch PWNED\n";
  const fs::path file = dir / ("spacecraft" + evil + ".toml");
  fs::copy_file(kFile, file);
  const std::string out = "--out " + shellQuote((dir / "sweep").string());
  const std::string grid = "--grid " + kKey + "=1e6:1.1e6:2";
  const std::pair<std::string, std::string> cases[] = {
      {shellQuote(file.string()) + " " + grid + " " + out, "FILE"},
      {shellQuote(kFile) + " " + grid + " --out " + shellQuote((dir / ("o" + evil)).string()),
       "--out"},
      {shellQuote(kFile) + " --grid " + shellQuote(kKey + evil + "=1e6:1.1e6:2") + " " + out,
       "--grid"},
      {shellQuote(kFile) + " " + grid + " " + out + " --sim " + shellQuote("dsdsa-sim" + evil),
       "--sim"},
      {shellQuote(kFile) + " " + grid + " " + out + " -- --theta-end 1 " + shellQuote(evil),
       "after --"},
  };
  for (const auto& [args, option] : cases) {
    SCOPED_TRACE(option);
    const ToolResult r = runCommand(dir, "\"$B\"/dsdsa-sweep " + args);
    expectBadInput(r, "dsdsa-sweep");
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("control character"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "sweep" / "jobs.txt"));
  }
  expectNothingPlanted(dir);
}

/// A name with every kind of shell syntax in it: spaces, quotes, $(), backticks.
const std::string kHostile = "a b $(touch PWNED1) `touch PWNED2` 'q' \"dq\" ;touch PWNED3 {} %a";

/// A two-point sweep of a copy of kFile named kHostile, in a folder named kHostile, into the
/// folder "NAME kHostile" (returned), with `options` (--jobs 2, --slurm).
std::pair<ToolResult, fs::path> hostileSweep(const std::string& name, const std::string& options) {
  const fs::path dir = scratchDir() / kHostile;
  fs::create_directories(dir);
  const fs::path file = dir / (kHostile + ".toml");
  fs::copy_file(kFile, file, fs::copy_options::overwrite_existing);
  const fs::path folder = dir / (name + " " + kHostile);
  return {runCommand(dir, "\"$B\"/dsdsa-sweep " + shellQuote(file.string()) + " --grid " + kKey +
                              "=1e6:1.1e6:2 " + options + " --out " + shellQuote(folder.string()) +
                              " -- --theta-end 2 --step 1"),
          folder};
}

// The hostile words in the file name and the folder, run through GNU parallel: the runs work
// and nothing else runs.
TEST(SweepSafety, HostileNamesAreQuotedForGnuParallel) {
  if (!haveParallel()) GTEST_SKIP() << "GNU parallel is not installed";
  const auto [r, folder] = hostileSweep("out", "--jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const io::Table t = parseTable(r.out);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.values("exit_status"), (std::vector<double>{0, 0}));
  EXPECT_TRUE(fs::exists(folder / run::runTableName(1)));
  expectNothingPlanted(scratchDir());
}

/// The argument of each "#SBATCH" line of a script.
std::vector<std::string> sbatchArguments(const std::string& script) {
  std::vector<std::string> args;
  std::istringstream in(script);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("#SBATCH ", 0) == 0) args.push_back(line.substr(8));
  return args;
}

// The Slurm script: each task's line of jobs.txt run by bash, its status recorded; the
// #SBATCH lines (which sbatch splits at blanks, outside the shell) hold no user text; and the
// command its header gives for the summary works.
TEST(SweepSafety, HostileNamesAreQuotedInTheSlurmScript) {
  const auto [r, folder] = hostileSweep("slurm", "--slurm");
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path dir = folder.parent_path();
  const std::string script = slurp(folder / "sweep.slurm");
  for (const std::string& a : sbatchArguments(script)) {
    EXPECT_EQ(a.find_first_of(" \t\"'$`#"), std::string::npos) << a;
  }
  for (int task = 0; task < 2; ++task) {  // what Slurm does for each array task
    const ToolResult t = runCommand(dir, "SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash " +
                                             shellQuote((folder / "sweep.slurm").string()));
    EXPECT_EQ(t.status, 0) << t.err;
    EXPECT_EQ(slurp(folder / "logs" / (std::to_string(task) + ".status")), "0\n");
    EXPECT_TRUE(fs::exists(folder / run::runTableName(static_cast<std::size_t>(task))));
  }
  // "# Submit: sbatch ...; when every task has ended: COMMAND"
  const std::string marker = "when every task has ended: ";
  const auto at = script.find(marker);
  ASSERT_NE(at, std::string::npos) << script;
  const std::string collect =
      script.substr(at + marker.size(), script.find('\n', at) - at - marker.size());
  const ToolResult c = runCommand(dir, "PATH=\"$B:$PATH\" " + collect);
  ASSERT_EQ(c.status, 0) << collect << "\n" << c.err;
  EXPECT_EQ(parseTable(c.out).values("exit_status"), (std::vector<double>{0, 0}));
  expectNothingPlanted(scratchDir());
}

// Issue 31: an uncreatable folder was an internal error (exit 70).
TEST(SweepSafety, AnUncreatableFolderIsBadInput) {
  const fs::path dir = scratchDir();
  std::ofstream(dir / "a-file") << "x\n";
  const ToolResult r =
      runCommand(dir, "\"$B\"/dsdsa-sweep " + shellQuote(kFile) + " --grid " + kKey +
                          "=1e6:1.1e6:2 --out a-file/sweep -- --theta-end 1");
  expectBadInput(r, "dsdsa-sweep");
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

// Issue 31: an unknown key, or stdin as FILE, ran every grid point before failing (exit 3).
TEST(SweepSafety, KeysAreCheckedBeforeAnyRun) {
  const fs::path dir = scratchDir();
  for (const std::string& args :
       {shellQuote(kFile) + " --grid central_body.j1_kgm=1e6:1.1e6:2",
        shellQuote(kFile) + " --grid appendage[3].modes_x=1:2:2",
        std::string("- --grid ") + kKey + "=1e6:1.1e6:2 < " + shellQuote(kFile)}) {
    SCOPED_TRACE(args);
    const ToolResult r = runCommand(dir, "\"$B\"/dsdsa-sweep " + args + " --out s");
    expectBadInput(r, "dsdsa-sweep");
    EXPECT_FALSE(fs::exists(dir / "s")) << "nothing is made before the keys are checked";
  }
  const ToolResult unknown = runCommand(
      dir, "\"$B\"/dsdsa-sweep " + shellQuote(kFile) + " --grid central_body.j1_kgm=1e6:2e6:2");
  EXPECT_NE(unknown.err.find("central_body.j1_kgm"), std::string::npos) << unknown.err;
}

// An integer key is swept as integers (a TOML float is refused by an integer key).
TEST(SweepSafety, IntegerKeysAreSweptAsIntegers) {
  if (!haveParallel()) GTEST_SKIP() << "GNU parallel is not installed";
  const fs::path dir = scratchDir();
  const ToolResult r =
      runCommand(dir, "\"$B\"/dsdsa-sweep " + shellQuote(kFile) +
                          " --grid appendage[1].modes_x=1:2:2 --out s -- --theta-end 2 --step 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(parseTable(r.out).values("exit_status"), (std::vector<double>{0, 0}));
  const std::string jobs = slurp(dir / "s" / "jobs.txt");
  EXPECT_NE(jobs.find("appendage[1].modes_x=2 "), std::string::npos) << jobs;
  const io::Table second = io::readTableFile((dir / "s" / run::runTableName(1)).string());
  EXPECT_GE(second.column("u1_x2_m"), 0) << "the second run has two modes";
}

// Issue 31: --jobs 100000 stalled GNU parallel and left its processes behind.
TEST(SweepSafety, JobsAreBounded) {
  const fs::path dir = scratchDir();
  const ToolResult r =
      runCommand(dir, "\"$B\"/dsdsa-sweep " + shellQuote(kFile) + " --grid " + kKey +
                          "=1e6:1.1e6:2 --jobs 100000 --out s -- --theta-end 1");
  expectBadInput(r, "dsdsa-sweep");
  EXPECT_NE(r.err.find("--jobs"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "s"));
}

// The help and the script's header name the command that --collect really takes.
TEST(SweepSafety, TheHelpSaysHowToCollect) {
  const ToolResult h = runCommand(scratchDir(), "\"$B\"/dsdsa-sweep --help");
  ASSERT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("--collect --out"), std::string::npos) << h.out;
}

}  // namespace
}  // namespace dsdsa::testing
