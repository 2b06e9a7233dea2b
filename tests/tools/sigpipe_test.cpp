// A closed pipe on stdout (dsdsa-sim f.toml | head -1), for every tool (docs/dsdsa-tools.md,
// "A closed pipe"): the tool dies of SIGPIPE, quietly, as Unix filters do; where SIGPIPE is
// ignored (inherited so), the failed write is exit 74 with one line.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "run/sweep.hpp"
#include "support/tool_helpers.hpp"

namespace dsdsa::testing {
namespace {

namespace fs = std::filesystem;

const std::string kData = DSDSA_SOURCE_DIR "/data/";

struct PipeRun {
  int wait_status = 0;
  std::string err;
};

/// Runs argv in `cwd` with stdout a pipe whose reading end is already closed (every write
/// fails), SIGPIPE as given, stderr captured.
PipeRun runIntoClosedPipe(const std::vector<std::string>& argv, const fs::path& cwd,
                          bool ignore_sigpipe) {
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  close(fds[0]);
  const fs::path err = scratchDir() / "pipe-err";
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGPIPE, ignore_sigpipe ? SIG_IGN : SIG_DFL);
    dup2(fds[1], STDOUT_FILENO);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    dup2(e, STDERR_FILENO);
    if (chdir(cwd.c_str()) != 0) _exit(99);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execv(a[0], a.data());
    _exit(98);
  }
  close(fds[1]);
  PipeRun r;
  waitpid(pid, &r.wait_status, 0);
  r.err = slurp(err);
  return r;
}

std::vector<std::vector<std::string>> everyTool(const fs::path& dir) {
  const std::string b = DSDSA_BINARY_DIR "/";
  return {
      {b + "dsdsa-sim", kData + "ch5/case1.toml", "--theta-end", "2", "-q"},
      {b + "dsdsa-butenin", kData + "ch5/case1.toml", "--theta-end", "2"},
      {b + "dsdsa-equilibria", kData + "ch4/orientation-b.toml", "--starts", "2"},
      {b + "dsdsa-linearize", kData + "ch4/orientation-a-stable.toml"},
      {b + "dsdsa-compare", (dir / "a.tsv").string(), (dir / "a.tsv").string()},
      {b + "dsdsa-sweep", "--collect", "--out", (dir / "sweep").string()},
  };
}

/// The inputs of dsdsa-compare and dsdsa-sweep --collect: a table and a finished sweep (a
/// sweep over one point, run by its Slurm script so that GNU parallel is not needed).
void prepare(const fs::path& dir) {
  ASSERT_EQ(runCommand(dir, "\"$B\"/dsdsa-sim " + kData + "ch5/case1.toml --theta-end 2 -q > a.tsv")
                .status,
            0);
  const ToolResult s =
      runCommand(dir, "\"$B\"/dsdsa-sweep " + kData +
                          "ch5/case1.toml --grid orbit.period_min=90:90:1 --slurm --out sweep -- "
                          "--theta-end 1 && SLURM_ARRAY_TASK_ID=0 bash sweep/sweep.slurm");
  ASSERT_EQ(s.status, 0) << s.err;
}

TEST(ClosedPipe, EveryToolDiesQuietlyOfSigpipeOrExits74WithOneLineWhereItIsIgnored) {
  const fs::path dir = scratchDir();
  prepare(dir);
  for (const bool ignored : {false, true}) {
    for (const auto& argv : everyTool(dir)) {
      SCOPED_TRACE(argv[0] + (ignored ? " (SIGPIPE ignored)" : ""));
      const PipeRun r = runIntoClosedPipe(argv, dir, ignored);
      if (!ignored) {
        EXPECT_TRUE(WIFSIGNALED(r.wait_status) && WTERMSIG(r.wait_status) == SIGPIPE)
            << "wait status " << r.wait_status;
        EXPECT_EQ(r.err, "");
        continue;
      }
      ASSERT_TRUE(WIFEXITED(r.wait_status)) << "wait status " << r.wait_status;
      EXPECT_EQ(WEXITSTATUS(r.wait_status), 74) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
    }
  }
}

}  // namespace
}  // namespace dsdsa::testing
