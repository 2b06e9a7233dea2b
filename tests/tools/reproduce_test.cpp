// The reduced reproduction (scripts/reproduce.py --set quick: one figure per chapter, short
// spans) into a scratch directory: every figure a real PNG, index.html referencing each, every
// run having gone to its end.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/tool_helpers.hpp"

namespace fs = std::filesystem;

namespace {

using dsdsa::testing::slurp;

// The eight bytes every PNG file starts with (PNG specification, section 5.2).
const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);
// A 900 px wide plot with axes and a curve is tens of kB; an empty canvas from pngcairo is
// ~2-5 kB. Below this the plot has no content.
constexpr std::uintmax_t kMinPlotBytes = 8000;

/// The quick set's run and its scratch directory, removed when the test process ends (set
/// DSDSA_KEEP_TEST_DIRS=1 to keep it for a look).
struct Quick {
  int status = -1;
  fs::path dir;
  Quick() = default;
  Quick(Quick&& o) noexcept : status(o.status), dir(std::move(o.dir)) { o.dir.clear(); }
  Quick(const Quick&) = delete;
  ~Quick() {
    if (dir.empty() || std::getenv("DSDSA_KEEP_TEST_DIRS")) return;
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const Quick& runQuick() {
  static Quick q = [] {
    Quick r;
    // ctest runs each test in its own process, possibly at once: one directory each.
    r.dir =
        fs::path(::testing::TempDir()) / ("dsdsa-reproduce-quick-" + std::to_string(::getpid()));
    fs::remove_all(r.dir);
    fs::create_directories(r.dir);
    const std::string cmd = std::string("cd '") + DSDSA_SOURCE_DIR +
                            "' && python3 scripts/reproduce.py --set quick --build '" +
                            DSDSA_BINARY_DIR + "' --out '" + (r.dir / "out").string() +
                            "' --figures '" + (r.dir / "figures").string() + "' --jobs 2 2>'" +
                            (r.dir / "stderr").string() + "'";
    const int s = std::system(cmd.c_str());
    r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
    return r;
  }();
  return q;
}

const std::vector<std::string> kQuickFigures = {"ch4/fig4-02.png", "ch5/fig5-02.png",
                                                "ch6/fig6-26.png"};

}  // namespace

TEST(Reproduce, QuickSetExitsZero) {
  const auto& q = runQuick();
  EXPECT_EQ(q.status, 0) << slurp(q.dir / "stderr");
}

TEST(Reproduce, QuickSetWritesOnePngPerChapter) {
  const auto& q = runQuick();
  for (const auto& f : kQuickFigures) {
    const fs::path p = q.dir / "figures" / f;
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_GE(fs::file_size(p), kMinPlotBytes) << p;
    EXPECT_EQ(slurp(p).substr(0, 8), kPngSignature) << p;
  }
}

TEST(Reproduce, IndexReferencesEveryFigureAndRunsWentToTheEnd) {
  const auto& q = runQuick();
  const std::string index = slurp(q.dir / "figures" / "index.html");
  ASSERT_FALSE(index.empty());
  for (const auto& f : kQuickFigures)
    EXPECT_NE(index.find("src='" + f + "'"), std::string::npos) << f;
  // one "ran to theta" per quick figure; no failure, divergence or budget overrun
  std::size_t n = 0;
  for (auto k = index.find("ran to theta"); k != std::string::npos;
       k = index.find("ran to theta", k + 1))
    ++n;
  EXPECT_EQ(n, kQuickFigures.size());
  EXPECT_EQ(index.find("not finished within"), std::string::npos);
  EXPECT_EQ(index.find("failed, exit"), std::string::npos);
  // the measured numbers are there beside the thesis' statement (figures.tsv has one for 6-26)
  EXPECT_NE(index.find("max |pitch|"), std::string::npos);
  EXPECT_NE(index.find("around 12 deg in five orbits"), std::string::npos);
}
