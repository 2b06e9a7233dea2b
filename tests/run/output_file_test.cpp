// run::writeOutputFile: whole or nothing, and no temporary file left by an interrupt.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>

#include "run/output_file.hpp"
#include "support/tool_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using dsdsa::testing::slurp;

bool anyTemporary(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
  return false;
}

TEST(OutputFile, AnExceptionWhileWritingLeavesTheOldFile) {
  const fs::path dir = dsdsa::testing::scratchDir();
  const fs::path out = dir / "t.tsv";
  std::ofstream(out) << "old\n";
  EXPECT_THROW(dsdsa::run::writeOutputFile(out.string(),
                                           [](std::ostream& os) {
                                             os << "half a table";
                                             throw std::runtime_error("stop");
                                           }),
               std::runtime_error);
  EXPECT_EQ(slurp(out), "old\n");
  EXPECT_FALSE(anyTemporary(dir));
}

// Issue 12: SIGINT in the write phase left OUT.tmpPID behind. A child process interrupts
// itself halfway through a write: it dies of the signal, the temporary file is gone and the
// old file is untouched.
TEST(OutputFile, SigintDuringTheWriteRemovesTheTemporaryFile) {
  const fs::path dir = dsdsa::testing::scratchDir();
  const fs::path out = dir / "t.tsv";
  std::ofstream(out) << "old\n";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dsdsa::run::writeOutputFile(out.string(), [](std::ostream& os) {
      for (int i = 0; i < 100000; ++i) os << "row " << i << "\n";
      os.flush();
      std::raise(SIGINT);
    });
    _exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;
  EXPECT_EQ(slurp(out), "old\n");
  EXPECT_FALSE(anyTemporary(dir));
}

}  // namespace
