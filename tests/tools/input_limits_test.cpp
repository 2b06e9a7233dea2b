// What the tools read is bounded (issue 31): a device, an endless stdin, a huge table or
// /proc/self/mem is bad input (exit 2, one line), never a read until memory runs out.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run/sweep.hpp"
#include "support/tool_helpers.hpp"

namespace dsdsa::testing {
namespace {

namespace fs = std::filesystem;
using run::shellQuote;

const std::string kCase = DSDSA_SOURCE_DIR "/data/ch5/case1.toml";
const std::string kEquilibria = DSDSA_SOURCE_DIR "/data/ch4/orientation-a-stable.toml";

/// Every tool that reads a spacecraft file, with options that make a quick run of FILE.
const std::vector<std::pair<std::string, std::string>> kSpacecraftTools = {
    {"dsdsa-sim", "FILE --theta-end 1 -q"},
    {"dsdsa-butenin", "FILE --theta-end 1"},
    {"dsdsa-equilibria", "FILE --starts 2"},
    {"dsdsa-equilibria",
     "FILE --chart central_body.j2_kgm2=560:640:2 "
     "central_body.j3_kgm2=580:660:2"},
    {"dsdsa-linearize", "FILE"},
    {"dsdsa-sweep", "FILE --grid central_body.j1_kgm2=500:600:2 --out s -- --theta-end 1"},
};

std::string withFile(std::string args, const std::string& file) {
  return args.replace(args.find("FILE"), 4, file);
}

TEST(InputLimits, DevicesAreRefusedByEveryTool) {
  const fs::path dir = scratchDir();
  for (const char* device : {"/dev/zero", "/dev/urandom"}) {
    for (const auto& [tool, args] : kSpacecraftTools) {
      SCOPED_TRACE(tool + " " + device);
      const ToolResult r = runCommand(dir, "\"$B\"/" + tool + " " + withFile(args, device));
      expectBadInput(r, tool);
      EXPECT_NE(r.err.find(device), std::string::npos) << r.err;
    }
    const ToolResult t =
        runCommand(dir, "\"$B\"/dsdsa-sim " + shellQuote(kCase) + " --theta-end 1 -q > t.tsv && " +
                            "\"$B\"/dsdsa-compare t.tsv " + device);
    expectBadInput(t, "dsdsa-compare");
    EXPECT_NE(t.err.find(device), std::string::npos) << t.err;
  }
  EXPECT_FALSE(fs::exists(dir / "s"));
}

// stdin is read up to a stated cap: an endless stream is refused once past it.
TEST(InputLimits, StandardInputIsCapped) {
  const fs::path dir = scratchDir();
  for (const auto& [tool, args] : kSpacecraftTools) {
    if (tool == "dsdsa-sweep") continue;  // the sweep refuses stdin as FILE outright
    SCOPED_TRACE(tool);
    const ToolResult r =
        runCommand(dir, "\"$B\"/" + tool + " " + withFile(args, "-") + " < /dev/zero");
    expectBadInput(r, tool);
    EXPECT_NE(r.err.find("MiB"), std::string::npos) << r.err;
  }
  const ToolResult pipe = runCommand(dir, "cat /dev/zero | \"$B\"/dsdsa-sim - --theta-end 1 -q");
  expectBadInput(pipe, "dsdsa-sim");
  const ToolResult table =
      runCommand(dir, "\"$B\"/dsdsa-sim " + shellQuote(kCase) + " --theta-end 1 -q > t.tsv && " +
                          "cat /dev/zero | \"$B\"/dsdsa-compare - t.tsv");
  expectBadInput(table, "dsdsa-compare");
}

// A regular file beyond the cap is refused by its size, before it is read.
TEST(InputLimits, HugeFilesAreRefusedBySize) {
  const fs::path dir = scratchDir();
  std::ofstream(dir / "big.toml").close();
  std::ofstream(dir / "big.tsv").close();
  fs::resize_file(dir / "big.toml", 20u << 20);  // sparse: 20 MiB of NULs
  fs::resize_file(dir / "big.tsv", 1u << 30);    // 1 GiB
  const ToolResult sc = runCommand(dir, "\"$B\"/dsdsa-sim big.toml --theta-end 1 -q");
  expectBadInput(sc, "dsdsa-sim");
  EXPECT_NE(sc.err.find("MiB"), std::string::npos) << sc.err;
  const ToolResult t = runCommand(dir, "\"$B\"/dsdsa-compare big.tsv big.tsv");
  expectBadInput(t, "dsdsa-compare");
  EXPECT_NE(t.err.find("MiB"), std::string::npos) << t.err;
}

// /proc/self/mem is a "regular file" whose first page cannot be read: a read error, bad input.
TEST(InputLimits, AnUnreadableFileIsBadInput) {
  const fs::path dir = scratchDir();
  const ToolResult sc = runCommand(dir, "\"$B\"/dsdsa-sim /proc/self/mem --theta-end 1 -q");
  expectBadInput(sc, "dsdsa-sim");
  const ToolResult t = runCommand(dir, "\"$B\"/dsdsa-compare /proc/self/mem /proc/self/mem");
  expectBadInput(t, "dsdsa-compare");
}

// A FIFO (what <(...) gives) is still read: the cap bounds it.
TEST(InputLimits, AFifoIsRead) {
  const fs::path dir = scratchDir();
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);
  const ToolResult r = runCommand(
      dir, "cat " + shellQuote(kCase) + " > fifo & \"$B\"/dsdsa-sim fifo --theta-end 1 -q");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("theta_deg"), std::string::npos);
}

}  // namespace
}  // namespace dsdsa::testing
