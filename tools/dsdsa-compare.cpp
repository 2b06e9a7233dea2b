// dsdsa-compare: compare two dsdsa tables column by column over theta_deg.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "dsdsa_error.hpp"
#include "io/compare.hpp"
#include "io/table.hpp"
#include "run/compare_plot.hpp"
#include "run/output_file.hpp"
#include "run/tool_cli.hpp"

namespace {

using dsdsa::InputError;

/// Exit statuses of dsdsa-compare besides the common ones (docs/dsdsa-tools.md).
constexpr int kExitTolerance = 1;   ///< a column exceeds --tol
constexpr int kExitPlotFailed = 4;  ///< --plot: gnuplot failed or nothing to plot

std::vector<std::string> splitColumns(const std::string& list) {
  std::vector<std::string> names;
  std::istringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    name.erase(0, name.find_first_not_of(' '));
    name.erase(name.find_last_not_of(' ') + 1);
    if (name.empty()) throw InputError("--columns '" + list + "': empty column name");
    names.push_back(name);
  }
  if (names.empty()) throw InputError("--columns: no column named");
  return names;
}

/// "dsdsa-compare: max_abs_diff exceeds --tol X in: COL (D) ..." on stderr.
void reportFailing(const dsdsa::io::Comparison& cmp, double tol) {
  const auto failing = dsdsa::io::failingColumns(cmp, tol);
  std::string msg = "max_abs_diff exceeds --tol " + dsdsa::io::formatNumber(tol) + " in:";
  for (const auto& d : cmp.columns) {
    if (std::ranges::find(failing, d.column) == failing.end()) continue;
    msg += " " + d.column +
           (d.samples ? " (" + dsdsa::io::formatCell(d.max_abs_diff) + ")"
                      : std::string(" (nothing compared)"));
  }
  dsdsa::run::printError("dsdsa-compare", msg);
}

}  // namespace

int main(int argc, char** argv) {
  namespace run = dsdsa::run;
  CLI::App app{
      "Compare two dsdsa tables column by column: B is interpolated linearly onto A's\n"
      "theta_deg samples over the common theta_deg range. Prints one row per column:\n"
      "column, max_abs_diff, rms_diff, theta_at_max_deg, max_abs_A, rel_err."};
  std::string path_a, path_b, columns, plot_path;
  double tol = 0.0;
  bool quiet = false;
  app.add_option("A", path_a, "reference table (file, or - for stdin)")->required();
  app.add_option("B", path_b, "table to compare (file, or - for stdin; at most one -)")->required();
  app.add_option("--columns", columns,
                 "comma-separated columns (default: all in both but theta_deg, orbit, t_min)");
  const auto* tol_opt =
      app.add_option("--tol", tol,
                     "exit 1 if any max_abs_diff exceeds X (finite, >= 0) or a column has "
                     "nothing compared");
  app.add_option("--plot", plot_path,
                 "draw A (lines) and B (points) per column into OUT.png (not A or B)");
  app.add_flag("-q,--quiet", quiet, "print no table and no notes; errors and --tol failures only");
  app.footer(
      "Example:\n"
      "  dsdsa-sim data/ch5/case1.toml | dsdsa-compare - <(dsdsa-butenin data/ch5/case1.toml) \\\n"
      "      --columns pitch_deg,u1_x1_m --tol 0.05\n"
      "Exit status (docs/dsdsa-tools.md): 0 ok, 1 a column exceeds --tol, 2 bad input or\n"
      "options, 4 plot failed, 70 an internal error, 74 the output could not be written.");
  return run::runTool("dsdsa-compare", app, argc, argv, [&]() -> int {
    if (path_a == "-" && path_b == "-") throw InputError("at most one input may be '-' (stdin)");
    if (tol_opt->count() && !(std::isfinite(tol) && tol >= 0))
      throw InputError("--tol " + dsdsa::io::formatNumber(tol) +
                       ": not allowed (a finite number >= 0 is required)");
    const bool plotting = app.count("--plot") > 0;
    if (plotting) {
      run::checkOutputPath("--plot", plot_path);
      run::checkPlotTarget(plot_path);
      run::checkNotAnInput("--plot", plot_path, {path_a, path_b});
    }
    const auto a = dsdsa::io::readTableFile(path_a);
    const auto b = dsdsa::io::readTableFile(path_b);
    const auto names = columns.empty() ? dsdsa::io::defaultColumns(a, b) : splitColumns(columns);
    const auto cmp = dsdsa::io::compareTables(a, b, names);
    const std::optional<double> tolerance = tol_opt->count() ? std::optional(tol) : std::nullopt;
    if (!quiet) {
      dsdsa::io::writeComparison(std::cout, cmp, a, b, tolerance);
      std::cout.flush();
      if (cmp.outside_range > 0)
        run::printError("dsdsa-compare",
                        "note: " + std::to_string(cmp.outside_range) + " samples of " + a.source +
                            " outside the theta_deg range of " + b.source + " skipped");
    }
    if (plotting) {
      try {
        run::plotComparison(cmp, a, b, plot_path);
      } catch (const run::PlotError& e) {
        run::printError("dsdsa-compare", e.what());
        return kExitPlotFailed;
      }
    }
    if (tolerance && !dsdsa::io::failingColumns(cmp, *tolerance).empty()) {
      reportFailing(cmp, *tolerance);
      return kExitTolerance;
    }
    return run::kExitOk;
  });
}
