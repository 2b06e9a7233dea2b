// The one contract of the four tools (docs/dsdsa-tools.md), end to end: every exit status of
// every tool, one line on stderr naming the tool, nothing on stdout for bad input, --version,
// a directory as FILE, a failed write, and the -o / --plot rules of issue 12.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dsdsa/version.hpp"
#include "support/tool_helpers.hpp"

namespace fs = std::filesystem;

namespace {

using dsdsa::testing::expectOneLine;
using dsdsa::testing::slurp;
using Result = dsdsa::testing::ToolResult;

const std::string kData = DSDSA_SOURCE_DIR "/data/";

/// Runs TOOL ARGS (shell words) in the scratch directory; stdout to `out_redirect` (a file in
/// the scratch directory unless given, e.g. "/dev/full").
Result runTool(const std::string& tool, const std::string& args,
               const std::string& out_redirect = "") {
  const fs::path dir = dsdsa::testing::scratchDir();
  const fs::path out = dir / (tool + ".out"), err = dir / (tool + ".err");
  const std::string cmd = "cd '" + dir.string() + "' && TMPDIR='" + dir.string() + "' " +
                          DSDSA_BINARY_DIR "/" + tool + " " + args + " >" +
                          (out_redirect.empty() ? "'" + out.string() + "'" : out_redirect) +
                          " 2>'" + err.string() + "'";
  const int rc = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = out_redirect.empty() ? slurp(out) : std::string();
  r.err = slurp(err);
  return r;
}

/// A small dsdsa-sim table in the scratch directory (for dsdsa-compare).
std::string smallTable(const std::string& name) {
  const fs::path p = dsdsa::testing::scratchDir() / name;
  const std::string cmd = std::string(DSDSA_BINARY_DIR "/dsdsa-sim ") + kData +
                          "ch5/case1.toml --theta-end 2 --step 1 -q >'" + p.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  return p.string();
}

struct ToolCase {
  std::string tool;
  std::string good_args;  ///< a quick run that succeeds
};

std::vector<ToolCase> allTools() {
  return {{"dsdsa-sim", kData + "ch5/case1.toml --theta-end 1 --step 1 -q"},
          {"dsdsa-butenin", kData + "ch5/case1.toml --theta-end 1 --step 1"},
          {"dsdsa-equilibria", kData + "ch4/orientation-b.toml --starts 2"},
          {"dsdsa-compare", ""}};  // filled in by goodArgs
}

std::string goodArgs(const ToolCase& c) {
  if (c.tool != "dsdsa-compare") return c.good_args;
  return smallTable("a.tsv") + " " + smallTable("b.tsv");
}

TEST(ToolContract, VersionOnEveryTool) {
  for (const ToolCase& c : allTools()) {
    const Result r = runTool(c.tool, "--version");
    EXPECT_EQ(r.status, 0) << c.tool << r.err;
    EXPECT_NE(r.out.find(dsdsa::kVersion), std::string::npos) << c.tool << r.out;
  }
}

TEST(ToolContract, EveryToolSucceedsWithExitZero) {
  for (const ToolCase& c : allTools()) {
    const Result r = runTool(c.tool, goodArgs(c));
    EXPECT_EQ(r.status, 0) << c.tool << r.err;
    EXPECT_FALSE(r.out.empty()) << c.tool;
  }
}

TEST(ToolContract, AnUnknownOptionIsOneLineNamingTheToolExitTwo) {
  for (const ToolCase& c : allTools()) {
    const Result r = runTool(c.tool, goodArgs(c) + " --bogus");
    EXPECT_EQ(r.status, 2) << c.tool;
    EXPECT_TRUE(r.out.empty()) << c.tool << r.out;
    expectOneLine(r, c.tool);
    EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
  }
  // A missing FILE, the same way.
  for (const ToolCase& c : allTools()) {
    const Result r = runTool(c.tool, "");
    EXPECT_EQ(r.status, 2) << c.tool;
    EXPECT_TRUE(r.out.empty()) << c.tool;
    expectOneLine(r, c.tool);
  }
}

TEST(ToolContract, ADirectoryAsFileIsBadInputNamingIt) {
  const fs::path d = dsdsa::testing::scratchDir() / "a-directory";
  fs::create_directories(d);
  for (const ToolCase& c : allTools()) {
    const std::string args =
        c.tool == "dsdsa-compare" ? d.string() + " " + smallTable("b.tsv") : d.string();
    const Result r = runTool(c.tool, args);
    EXPECT_EQ(r.status, 2) << c.tool << r.err;
    EXPECT_TRUE(r.out.empty()) << c.tool;
    expectOneLine(r, c.tool);
    EXPECT_NE(r.err.find(d.string()), std::string::npos) << r.err;
  }
}

TEST(ToolContract, AFailedWriteToStdoutIsExit74) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  for (const ToolCase& c : allTools()) {
    const Result r = runTool(c.tool, goodArgs(c), "/dev/full");
    EXPECT_EQ(r.status, 74) << c.tool << r.err;
    const size_t first = r.err.find("cannot write");
    EXPECT_NE(first, std::string::npos) << c.tool << r.err;
    EXPECT_EQ(r.err.find("cannot write", first + 1), std::string::npos)  // said once
        << c.tool << r.err;
  }
}

TEST(ToolContract, ARunThatStoppedIsExitThree) {
  const Result sim =
      runTool("dsdsa-sim", kData + "ch4/orientation-b.toml --orbits 2 --angle-limit 10 -q");
  EXPECT_EQ(sim.status, 3) << sim.err;
  EXPECT_NE(sim.out.find("# stopped: "), std::string::npos);  // the rows so far are kept
  expectOneLine(sim, "dsdsa-sim");
  // A beam without stiffness: the linear standard form has no oscillatory vibration.
  const Result but =
      runTool("dsdsa-butenin", kData + "ch5/case1.toml --set appendage[1].ei_x_nm2=1e-9");
  EXPECT_EQ(but.status, 3) << but.err;
  EXPECT_TRUE(but.out.empty());
  expectOneLine(but, "dsdsa-butenin");
  EXPECT_NE(but.err.find("stopped: "), std::string::npos) << but.err;
}

// Issue 12: --step 1e-300 and --theta-end 1e308 crashed dsdsa-butenin (exit 139); every
// tool that takes a span refuses absurd ones with one readable line.
TEST(ToolContract, AbsurdSpansAndStepsAreBadInputWithReadableNumbers) {
  for (const std::string tool : {"dsdsa-sim", "dsdsa-butenin"}) {
    for (const std::string& args :
         {std::string("--step 1e-300"), std::string("--theta-end 1e308"),
          std::string("--theta-end 1e308 --step 1e307"), std::string("--step 1e-10")}) {
      const Result r = runTool(tool, kData + "ch5/case1.toml -q " + args);
      if (tool == "dsdsa-butenin" && r.status == 2 && r.err.find("-q") != std::string::npos)
        continue;  // dsdsa-butenin has no -q
      EXPECT_EQ(r.status, 2) << tool << " " << args << r.err;
      EXPECT_TRUE(r.out.empty()) << tool << " " << args;
      expectOneLine(r, tool);
      EXPECT_LT(r.err.size(), 300u) << r.err;  // no 300-digit number
      EXPECT_EQ(r.err.find("0.000000"), std::string::npos) << r.err;
    }
    const Result r = runTool(tool, kData + "ch5/case1.toml --step 1e-10");
    EXPECT_NE(r.err.find("1e-10"), std::string::npos) << r.err;
    const Result e = runTool(tool, kData + "ch5/case1.toml --theta-end 1e308");
    EXPECT_NE(e.err.find("1e+308"), std::string::npos) << e.err;
  }
}

TEST(ToolContract, EquilibriaStartsAreBounded) {
  const Result r =
      runTool("dsdsa-equilibria", kData + "ch4/orientation-b.toml --starts 2000000000");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty());
  expectOneLine(r, "dsdsa-equilibria");
}

// A title with a newline, a tab and a NUL cannot break the table: the metadata writer escapes.
TEST(ToolContract, MetadataEscapesWhatItPrints) {
  const fs::path in = dsdsa::testing::scratchDir() / "title.toml";
  std::string text = slurp(kData + "ch5/case1.toml");
  const auto k = text.find("title = ");
  ASSERT_NE(k, std::string::npos);
  text.replace(k, text.find('\n', k) - k, "title = \"one\\ntwo\\tthree\\u0000four\"");
  std::ofstream(in) << text;
  for (const std::string tool : {"dsdsa-sim", "dsdsa-butenin"}) {
    const Result r = runTool(tool, in.string() + " --theta-end 1 --step 1");
    ASSERT_EQ(r.status, 0) << tool << r.err;
    const dsdsa::io::Table t = dsdsa::testing::parseTable(r.out);
    EXPECT_NE(std::ranges::find(t.meta, "title: one\\ntwo\\tthree\\x00four"), t.meta.end())
        << tool << "\n"
        << r.out;
    EXPECT_EQ(t.meta[1].rfind("input: " + in.string() + " fnv1a64:", 0), 0u) << t.meta[1];
  }
}

TEST(ToolContract, OutputRefusesOptionLookingValuesAndNonRegularTargets) {
  const fs::path dir = dsdsa::testing::scratchDir();
  const std::string f = kData + "ch5/case1.toml --theta-end 1 --step 1 -q";
  const Result q = runTool("dsdsa-sim", f + " -o -q");
  EXPECT_EQ(q.status, 2) << q.err;
  EXPECT_FALSE(fs::exists(dir / "-q"));
  expectOneLine(q, "dsdsa-sim");
  // A FIFO is refused and left as it is.
  const fs::path fifo = dir / "fifo";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const Result r = runTool("dsdsa-sim", f + " -o " + fifo.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(fs::is_fifo(fifo));
  expectOneLine(r, "dsdsa-sim");
}

TEST(ToolContract, OutputWritesThroughASymlinkAndKeepsTheMode) {
  const fs::path dir = dsdsa::testing::scratchDir();
  const std::string f = kData + "ch5/case1.toml --theta-end 1 --step 1 -q";
  const fs::path target = dir / "target.tsv", link = dir / "link.tsv";
  fs::remove(target);
  fs::remove(link);
  std::ofstream(target) << "old\n";
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write);
  fs::create_symlink(target, link);
  const Result r = runTool("dsdsa-sim", f + " -o " + link.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_NE(slurp(target).find("theta_deg"), std::string::npos);
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// Issue 12: a user string never reaches gnuplot's code unescaped.
TEST(ToolContract, PlotNamesCannotInjectGnuplotCode) {
  const fs::path dir = dsdsa::testing::scratchDir();
  const std::string a = smallTable("a.tsv"), b = smallTable("b.tsv");
  const Result r =
      runTool("dsdsa-compare", a + " " + b + " --plot 'x\nsystem(\"touch PWNED\")\n#.png'");
  EXPECT_EQ(r.status, 2) << r.err;
  expectOneLine(r, "dsdsa-compare");
  EXPECT_NE(r.err.find("control character"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "PWNED"));
}

// The chart scripts read the header through awk in the shell: a table name with a single
// quote (which would end the shell's quoting and run the rest) is refused, nothing is run.
TEST(ToolContract, ChartScriptsRefuseAQuoteInTheTableName) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const fs::path dir = dsdsa::testing::scratchDir();
  const std::string evil = "x'; touch PWNED2; echo '.tsv";
  std::ofstream(dir / evil) << "a\tb\n1\t2\n";
  for (const char* script : {"stability.gp", "stability-chart.gp", "floquet-chart.gp"}) {
    const std::string cmd = "cd '" + dir.string() + "' && gnuplot -e \"in=\\\"" + evil +
                            "\\\"; out='c.png'\" '" DSDSA_SOURCE_DIR "/scripts/" + script +
                            "' >/dev/null 2>&1";
    const int s = std::system(cmd.c_str());
    EXPECT_EQ(WIFEXITED(s) ? WEXITSTATUS(s) : -1, 2) << script;
    EXPECT_FALSE(fs::exists(dir / "PWNED2")) << script;
  }
}

TEST(ToolContract, PlotLeavesNoTemporaryFiles) {
  const fs::path dir = dsdsa::testing::scratchDir();
  const std::string a = smallTable("a.tsv"), b = smallTable("b.tsv");
  const fs::path d = dir / "plotdir";
  fs::create_directories(d);
  const Result r = runTool("dsdsa-compare", a + " " + b + " --plot " + d.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir / "plotdir.tmp"));
  // jacobi_rel is empty in both (H not conserved): nothing to plot, exit 4, no script left.
  const Result n = runTool(
      "dsdsa-compare", a + " " + b + " --columns jacobi_rel -q --plot " + (dir / "n.png").string());
  EXPECT_EQ(n.status, 4) << n.err;
  expectOneLine(n, "dsdsa-compare");
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_NE(e.path().extension(), ".gp") << e.path();
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

}  // namespace

namespace {

/// The data rows (no '#' lines) of a table.
std::string dataRows(const std::string& table) {
  std::string rows;
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);)
    if (line.rfind('#', 0) != 0) rows += line + "\n";
  return rows;
}

// The stability chart reads its file once: from stdin it is the same chart as from the file
// (it used to read stdin again at every grid point, leaving all but the first invalid).
TEST(ToolContract, TheChartReadsItsFileOnceSoStdinWorks) {
  const std::string f = kData + "ch4/orientation-a-stable.toml";
  const std::string chart =
      " --chart central_body.j2_kgm2=560:640:2 central_body.j3_kgm2=580:660:2";
  const Result file = runTool("dsdsa-equilibria", f + chart);
  const Result in = runTool("dsdsa-equilibria", "-" + chart + " < " + f);
  ASSERT_EQ(file.status, 0) << file.err;
  ASSERT_EQ(in.status, 0) << in.err;
  EXPECT_EQ(dataRows(in.out), dataRows(file.out));
  EXPECT_EQ(dsdsa::testing::parseTable(in.out).values("valid"), (std::vector<double>(4, 1.0)));
}

}  // namespace
