// Issue 12: Ctrl-C during a run. dsdsa-sim streams its rows: a SIGINT keeps those written (whole
// lines, a table that parses), exits 130 with one line naming the tool, and with -o leaves OUT
// untouched and no temporary file. dsdsa-equilibria and dsdsa-butenin exit 130.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "support/tool_helpers.hpp"

namespace fs = std::filesystem;

namespace {

using dsdsa::testing::slurp;

const std::string kData = DSDSA_SOURCE_DIR "/data/";

/// A run far longer than the tests wait: 20 orbits at 0.01 deg, 720000 rows (a minute or more).
const std::string kLongSim = kData + "ch3/config1.toml --orbits 20 --step 0.01 -q";

struct Outcome {
  int status = -1;  ///< raw waitpid status
  std::string out, err;
};

/// Starts `tool args` (shell words, exec'd: the child is the tool) in `dir` with stdout into
/// a pipe we read and stderr into a file; calls `ready(stdout so far)` as output arrives (and
/// every 50 ms) and sends SIGINT once it holds, then reads to the end. Gives up (SIGKILL)
/// after 120 s.
Outcome interruptWhen(const std::string& tool, const std::string& args, const fs::path& dir,
                      const std::function<bool(const std::string&)>& ready) {
  const fs::path err = dir / (tool + ".err");
  const std::string cmd = "cd '" + dir.string() + "' && exec " DSDSA_BINARY_DIR "/" + tool + " " +
                          args + " 2>'" + err.string() + "'";
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    close(fds[1]);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  Outcome o;
  bool sent = false, eof = false;
  const auto start = std::chrono::steady_clock::now();
  while (!eof) {
    char buf[65536];
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n > 0) o.out.append(buf, static_cast<size_t>(n));
    if (n == 0) eof = true;
    if (n < 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!sent && ready(o.out)) {
      kill(pid, SIGINT);
      sent = true;
    }
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(120)) {
      kill(pid, SIGKILL);
      ADD_FAILURE() << tool << " " << args << ": not interrupted within 120 s";
      break;
    }
  }
  close(fds[0]);
  waitpid(pid, &o.status, 0);
  EXPECT_TRUE(sent) << tool << " ended before the SIGINT";
  o.err = slurp(err);
  return o;
}

void expectExit130OneLine(const Outcome& o, const std::string& tool) {
  EXPECT_TRUE(WIFEXITED(o.status) && WEXITSTATUS(o.status) == 130) << o.status << o.err;
  EXPECT_EQ(std::ranges::count(o.err, '\n'), 1) << o.err;
  EXPECT_EQ(o.err.rfind(tool + ": ", 0), 0u) << o.err;
}

bool anyTemporary(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
  return false;
}

long countRows(const std::string& text) {
  long rows = 0;
  size_t begin = 0;
  for (size_t nl; (nl = text.find('\n', begin)) != std::string::npos; begin = nl + 1)
    if (text[begin] != '#') ++rows;
  return rows - 1;  // the header
}

TEST(Interrupt, SimKeepsTheRowsSoFarOnStdoutAndExits130) {
  const fs::path dir = dsdsa::testing::scratchDir();
  // The rows stream: SIGINT once 2000 have arrived (the run has 720000).
  const Outcome o = interruptWhen("dsdsa-sim", kLongSim, dir,
                                  [](const std::string& out) { return countRows(out) >= 2000; });
  expectExit130OneLine(o, "dsdsa-sim");
  EXPECT_NE(o.err.find("interrupted"), std::string::npos) << o.err;
  ASSERT_FALSE(o.out.empty());
  EXPECT_EQ(o.out.back(), '\n');  // whole lines only
  const dsdsa::io::Table t = dsdsa::testing::parseTable(o.out);
  EXPECT_GE(t.rows.size(), 2000u);
  EXPECT_LT(t.rows.size(), 720001u);
  // Consecutive samples, none lost: theta_deg is k * 0.01.
  const std::vector<double> th = t.values("theta_deg");
  for (size_t k = 0; k < th.size(); ++k) ASSERT_NEAR(th[k], 0.01 * static_cast<double>(k), 1e-9);
  // The end-of-run lines after the rows say why it ended.
  EXPECT_NE(o.out.find("\n# stopped: interrupted"), std::string::npos);
  EXPECT_NE(o.out.find("\n# rhs_evaluations: "), std::string::npos);
}

TEST(Interrupt, SimWithOutputLeavesOutUntouchedAndNoTemporaryFile) {
  const fs::path dir = dsdsa::testing::scratchDir();
  const fs::path out = dir / "run.tsv";
  std::ofstream(out) << "old\n";
  // SIGINT once the temporary file beside OUT holds rows.
  auto temporaryHasRows = [&](const std::string&) {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().rfind("run.tsv.tmp", 0) == 0 &&
          fs::file_size(e.path()) > 100000)
        return true;
    return false;
  };
  const Outcome o = interruptWhen("dsdsa-sim", kLongSim + " -o run.tsv", dir, temporaryHasRows);
  expectExit130OneLine(o, "dsdsa-sim");
  EXPECT_TRUE(o.out.empty()) << o.out.substr(0, 200);
  EXPECT_EQ(slurp(out), "old\n");
  EXPECT_FALSE(anyTemporary(dir));
}

TEST(Interrupt, SimWithOutputAndNoOldFileLeavesNothing) {
  const fs::path dir = dsdsa::testing::scratchDir();
  fs::remove(dir / "new.tsv");
  auto temporaryExists = [&](const std::string&) {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().rfind("new.tsv.tmp", 0) == 0) return true;
    return false;
  };
  const Outcome o = interruptWhen("dsdsa-sim", kLongSim + " -o new.tsv", dir, temporaryExists);
  expectExit130OneLine(o, "dsdsa-sim");
  EXPECT_FALSE(fs::exists(dir / "new.tsv"));
  EXPECT_FALSE(anyTemporary(dir));
}

/// Ready after `seconds` (for tools that print nothing until they finish).
std::function<bool(const std::string&)> after(double seconds) {
  const auto start = std::chrono::steady_clock::now();
  return [=](const std::string&) {
    return std::chrono::steady_clock::now() - start > std::chrono::duration<double>(seconds);
  };
}

TEST(Interrupt, EquilibriaAndButeninExit130WithNothingOnStdout) {
  const fs::path dir = dsdsa::testing::scratchDir();
  // Runs of minutes (butenin: 9 million rows, more than 2.6 s of CPU before its first output);
  // SIGINT after 1 s, well past the command-line parsing.
  const Outcome e = interruptWhen("dsdsa-equilibria",
                                  kData + "ch4/orientation-b.toml --starts 1000000", dir, after(1));
  expectExit130OneLine(e, "dsdsa-equilibria");
  EXPECT_TRUE(e.out.empty());
  const Outcome b = interruptWhen(
      "dsdsa-butenin", kData + "ch5/case1.toml --theta-end 36000 --step 0.004", dir, after(1));
  expectExit130OneLine(b, "dsdsa-butenin");
  EXPECT_TRUE(b.out.empty());
  EXPECT_FALSE(anyTemporary(dir));
}

}  // namespace
