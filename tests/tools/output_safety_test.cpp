// The tools' output files against a hostile directory (issues 31, 32): a symlink planted at the
// temporary name is not followed, a long name works, and the output is never the input.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "run/sweep.hpp"
#include "support/tool_helpers.hpp"

namespace dsdsa::testing {
namespace {

namespace fs = std::filesystem;
using run::shellQuote;

const std::string kCase = DSDSA_SOURCE_DIR "/data/ch5/case1.toml";

bool haveGnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

/// A file another user owns, in effect: its text and mode must survive the run.
struct Victim {
  fs::path path;
  explicit Victim(const fs::path& dir) : path(dir / "victim") {
    std::ofstream(path) << "precious\n";
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
  }
  void expectUntouched() const {
    EXPECT_EQ(slurp(path), "precious\n");
    EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write);
  }
};

/// Runs argv with stdout and stderr to /dev/null, having planted, as the process that becomes
/// the tool (same PID), a symlink `plant(pid)` -> `target`; the exit status.
int runWithPlantedLink(const std::vector<std::string>& argv,
                       const std::function<fs::path(pid_t)>& plant, const fs::path& target) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::error_code ec;
    fs::create_symlink(target, plant(getpid()), ec);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    if (freopen("/dev/null", "w", stdout) == nullptr) _exit(99);
    if (freopen("/dev/null", "w", stderr) == nullptr) _exit(99);
    execv(a[0], a.data());
    _exit(98);
  }
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// Issue 31: -o OUT wrote OUT.tmpPID with a plain ofstream and chmod'ed it: a symlink planted
// there had its target overwritten (and given OUT's mode).
TEST(OutputSafety, APlantedSymlinkAtTheTemporaryNameOfOutIsNotFollowed) {
  const fs::path dir = scratchDir();
  const Victim victim(dir);
  const fs::path out = dir / "out.tsv";
  std::ofstream(out) << "old\n";
  fs::permissions(out, fs::perms::all);  // 0777: a chmod through the link would show
  const int rc = runWithPlantedLink(
      {DSDSA_BINARY_DIR "/dsdsa-sim", kCase, "--theta-end", "1", "-q", "-o", out.string()},
      [&](pid_t pid) { return fs::path(out.string() + ".tmp" + std::to_string(pid)); },
      victim.path);
  EXPECT_EQ(rc, 0);
  victim.expectUntouched();
  EXPECT_FALSE(fs::is_symlink(out));
  EXPECT_NE(slurp(out).find("theta_deg"), std::string::npos);
}

// Issue 31: --plot PLOT let gnuplot write PLOT.tmp, through a symlink planted there.
TEST(OutputSafety, APlantedSymlinkAtTheTemporaryNameOfThePlotIsNotFollowed) {
  if (!haveGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path dir = scratchDir();
  const Victim victim(dir);
  const ToolResult t =
      runCommand(dir, "\"$B\"/dsdsa-sim " + shellQuote(kCase) + " --theta-end 2 -q > a.tsv");
  ASSERT_EQ(t.status, 0) << t.err;
  fs::create_symlink(victim.path, dir / "plot.png.tmp");
  const ToolResult r = runCommand(dir, "\"$B\"/dsdsa-compare a.tsv a.tsv -q --plot plot.png");
  EXPECT_EQ(r.status, 0) << r.err;
  victim.expectUntouched();
  EXPECT_FALSE(fs::is_symlink(dir / "plot.png"));
  EXPECT_EQ(slurp(dir / "plot.png").substr(1, 3), "PNG");
}

// The temporary names fit NAME_MAX (255) whatever the target's name.
TEST(OutputSafety, A250CharacterNameWorks) {
  const fs::path dir = scratchDir();
  const std::string name(250, 'n');
  const ToolResult r =
      runCommand(dir, "\"$B\"/dsdsa-sim " + shellQuote(kCase) + " --theta-end 1 -q -o " + name);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(dir / name).find("theta_deg"), std::string::npos);
  if (haveGnuplot()) {
    const ToolResult p = runCommand(
        dir, "\"$B\"/dsdsa-compare " + name + " " + name + " -q --plot p" + name.substr(1));
    EXPECT_EQ(p.status, 0) << p.err;
    EXPECT_TRUE(fs::exists(dir / ("p" + name.substr(1))));
  }
  for (const auto& e : fs::directory_iterator(dir))  // no temporary left behind
    EXPECT_TRUE(e.path().filename() == name || e.path().filename() == "p" + name.substr(1) ||
                e.path().filename() == "capture")
        << e.path();
}

// A new OUT gets the mode a plain new file gets (0666 less the umask), an existing one keeps
// its own.
TEST(OutputSafety, OutGetsTheModeOfANewFileOrKeepsItsOwn) {
  const fs::path dir = scratchDir();
  const ToolResult r = runCommand(
      dir, "umask 027 && \"$B\"/dsdsa-sim " + shellQuote(kCase) + " --theta-end 1 -q -o new.tsv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(fs::status(dir / "new.tsv").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  fs::permissions(dir / "new.tsv",
                  fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read);
  const ToolResult again =
      runCommand(dir, "\"$B\"/dsdsa-sim " + shellQuote(kCase) + " --theta-end 2 -q -o new.tsv");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(fs::status(dir / "new.tsv").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read);
}

// Issue 32: dsdsa-sim case.toml -o case.toml replaced the spacecraft file with the table.
TEST(OutputSafety, TheOutputIsNeverAnInput) {
  const fs::path dir = scratchDir();
  fs::copy_file(kCase, dir / "case.toml");
  fs::create_symlink(dir / "case.toml", dir / "link.toml");
  fs::create_hard_link(dir / "case.toml", dir / "hard.toml");
  const std::string text = slurp(dir / "case.toml");
  for (const char* out : {"case.toml", "./case.toml", "link.toml", "hard.toml"}) {
    SCOPED_TRACE(out);
    const ToolResult r =
        runCommand(dir, std::string("\"$B\"/dsdsa-sim case.toml --theta-end 1 -q -o ") + out);
    expectBadInput(r, "dsdsa-sim");
    EXPECT_NE(r.err.find("input"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(dir / "case.toml"), text);
  }
  ASSERT_EQ(runCommand(dir, "\"$B\"/dsdsa-sim case.toml --theta-end 1 -q > a.tsv").status, 0);
  fs::create_hard_link(dir / "a.tsv", dir / "a-hard.tsv");
  const std::string table = slurp(dir / "a.tsv");
  for (const char* args : {"a.tsv b.tsv --plot a.tsv", "b.tsv a.tsv --plot a-hard.tsv",
                           "a.tsv - --plot a.tsv < b.tsv"}) {
    SCOPED_TRACE(args);
    fs::copy_file(dir / "a.tsv", dir / "b.tsv", fs::copy_options::overwrite_existing);
    const ToolResult r = runCommand(dir, std::string("\"$B\"/dsdsa-compare -q ") + args);
    expectBadInput(r, "dsdsa-compare");
    EXPECT_EQ(slurp(dir / "a.tsv"), table);
  }
}

}  // namespace
}  // namespace dsdsa::testing
