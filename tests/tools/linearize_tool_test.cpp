// dsdsa-linearize end to end: the eigenvalues of its A are dsdsa-equilibria's gyroscopic
// frequencies of the same equilibrium; bad input is exit 2 with one line.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <sstream>

#include "support/tool_helpers.hpp"

namespace dsdsa::testing {
namespace {

ToolResult runTool(const std::string& tool, const std::string& args) {
  const auto dir = scratchDir();
  const std::string cmd = "cd " DSDSA_SOURCE_DIR " && " DSDSA_BINARY_DIR "/" + tool + " " + args +
                          " >" + (dir / "out").string() + " 2>" + (dir / "err").string();
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

/// The [A B] rows of the tsv form.
Eigen::MatrixXd numbers(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    rows.emplace_back();
    for (double v; ls >> v;) rows.back().push_back(v);
  }
  Eigen::MatrixXd M(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[r].size(); ++c) M(r, c) = rows[r][c];
  return M;
}

TEST(LinearizeTool, EigenvaluesAreTheEquilibriaToolsFrequencies) {
  for (const char* file : {"data/ch4/orientation-a-stable.toml", "data/ch4/orientation-e-stable.toml"}) {
    SCOPED_TRACE(file);
    const ToolResult lin = runTool("dsdsa-linearize", file);
    ASSERT_EQ(lin.status, 0) << lin.err;
    const Eigen::MatrixXd M = numbers(lin.out);
    const Eigen::MatrixXd A = M.leftCols(M.rows());
    EXPECT_EQ(M.cols() - M.rows(), 3);  // three body torques
    std::vector<double> f;
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
    for (const auto& l : lambda)
      if (l.imag() > 0) f.push_back(l.imag());
    std::sort(f.begin(), f.end());
    // The same equilibrium from dsdsa-equilibria (the file's nominal orientation).
    const ToolResult eq = runTool("dsdsa-equilibria", std::string(file) + " --free-start nominal");
    ASSERT_EQ(eq.status, 0) << eq.err;
    std::istringstream in(eq.out);
    std::string line, header;
    std::vector<std::string> cols, cells;
    std::string about = lin.out.substr(lin.out.find("# about: equilibrium ") + 21);
    about = about.substr(0, about.find(" (chart"));
    std::replace(about.begin(), about.end(), ' ', ',');  // a cell has ',' between the axes
    bool found = false;
    while (std::getline(in, line)) {
      if (line[0] == '#') continue;
      std::istringstream ls(line);
      std::vector<std::string> c;
      for (std::string s; std::getline(ls, s, '\t');) c.push_back(s);
      if (cols.empty()) {
        cols = c;
        continue;
      }
      if (c[1] != about) continue;
      found = true;
      std::vector<double> ref;
      for (size_t k = 0; k < cols.size(); ++k)
        if (cols[k].rfind("freq", 0) == 0 && !c[k].empty()) ref.push_back(std::stod(c[k]));
      ASSERT_EQ(ref.size(), f.size());
      for (size_t k = 0; k < f.size(); ++k) EXPECT_NEAR(f[k], ref[k], 1e-9 * std::max(1.0, ref[k]));
      break;
    }
    EXPECT_TRUE(found) << about;
  }
}

TEST(LinearizeTool, BadInputIsExit2WithOneLine) {
  for (const std::string& args :
       {std::string("data/ch4/orientation-a-stable.toml --format xml"),
        std::string("data/ch6/sfu/fig6-06a.toml --set orbit.eccentricity=0.1"),
        std::string("nonexistent.toml"),
        // issue 31: --starts was unbounded
        std::string("data/ch4/orientation-a-stable.toml --equilibrium 1 "
                    "--starts 2000000000")}) {
    SCOPED_TRACE(args);
    const ToolResult r = runTool("dsdsa-linearize", args);
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace dsdsa::testing
