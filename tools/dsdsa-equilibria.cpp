// dsdsa-equilibria: relative equilibria of a spacecraft file, their stiffness matrices,
// both stability verdicts and natural frequencies; or a stability chart over two keys
// (thesis Chapter 4); with --periodic, the periodic solutions of an elliptic orbit and their
// Floquet stability (beyond the thesis). See docs/dsdsa-equilibria.md.
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "run/equilibria_table.hpp"
#include "run/interrupt.hpp"
#include "run/periodic_table.hpp"
#include "run/tool_cli.hpp"

namespace {

const char* const kDescription =
    "dsdsa-equilibria: relative equilibria of a spacecraft in a circular orbit (stationary "
    "points of the\n"
    "equivalent potential V_e = V - T0 with all rates zero and every maneuver frozen at "
    "--at-minute),\n"
    "each with the eigenvalues of its stiffness matrix K, the Liapunov verdict (K positive "
    "definite),\n"
    "the verdict of the linearized gyroscopic system, the coordinates of K's negative "
    "eigenvalues and the\n"
    "natural frequencies in cycles per orbit. With --chart, a stability chart over two file "
    "keys instead.\n"
    "With --periodic (an elliptic orbit, beyond the thesis), the 2 pi-periodic solutions "
    "continued in e\n"
    "from the circular-orbit equilibria and their Floquet stability.\n\n"
    "Examples:\n"
    "  dsdsa-equilibria data/ch4/orientation-a-stable.toml --free-start nominal --starts 300\n"
    "  dsdsa-equilibria data/ch4/orientation-a-stable.toml --nominal\n"
    "  dsdsa-equilibria data/ch4/orientation-a-stable.toml --chart "
    "central_body.j2_kgm2=400:900:26 \\\n"
    "      central_body.j3_kgm2=400:900:26 --jobs 2 > chart.tsv && gnuplot -e \"in='chart.tsv'; "
    "out='chart.png'\" scripts/stability-chart.gp\n"
    "  dsdsa-equilibria data/ch6/shuttle/reference.toml --periodic --nominal\n"
    "  dsdsa-equilibria data/beyond/rigid-pitch.toml --periodic --chart "
    "central_body.j1_kgm2=20:980:25 \\\n"
    "      orbit.eccentricity=0:0.3:31 --jobs 2 > floquet.tsv";

}  // namespace

int main(int argc, char** argv) {
  namespace run = dsdsa::run;
  run::EquilibriaRun o;
  bool all = false;
  std::string free_start = "random";
  CLI::App app{kDescription};
  app.add_option("FILE", o.file, "spacecraft file, or - for standard input")->required();
  app.add_option("--at-minute", o.at_minute,
                 "freeze every prescribed quantity at this time [min] (default 0)");
  app.add_option(
      "--starts", o.starts,
      "random starts of the search (default 200, at most " + std::to_string(run::kMaxStarts) + ")");
  auto* all_opt = app.add_flag("--all", all, "list every equilibrium found (default)");
  app.add_flag("--stable-only", o.stable_only,
               "list only equilibria stable by K or linearly stable (--periodic: by Floquet)")
      ->excludes(all_opt);
  app.add_option("--set", o.sets,
                 "override a file key, TOML syntax (repeatable): --set orbit.period_min=100");
  app.add_option("--seed", o.seed, "seed of the random starts (default 1)");
  app.add_option("--free-start", free_start,
                 "free appendage rotations start random (default) or nominal")
      ->check(CLI::IsMember({"random", "nominal"}));
  auto* nominal_opt = app.add_flag(
      "--nominal", o.nominal,
      "only the equilibrium reached from the file's initial state (no search): one full row");
  app.add_flag("--periodic", o.periodic,
               "periodic solutions of the file's elliptic orbit, continued in e from the "
               "circular-orbit equilibria, with their Floquet multipliers and verdict");
  auto* chart_opt =
      app.add_option("--chart", o.chart,
                     "stability chart: KEY1=FROM:TO:N KEY2=FROM:TO:M (two different keys)")
          ->expected(2);
  nominal_opt->excludes(chart_opt);
  app.add_option("--jobs", o.jobs,
                 "threads for the chart's grid points and the periodic continuations (default "
                 "0: all cores; at most 256); the output does not depend on it");
  app.footer(
      "Exit status (docs/dsdsa-tools.md): 0 ok, 2 bad input or options (nothing on stdout),\n"
      "3 an evaluation stopped, 70 an internal error, 74 the output could not be written,\n"
      "130 Ctrl-C (nothing on stdout).");
  return run::runTool("dsdsa-equilibria", app, argc, argv, [&]() -> int {
    const run::InterruptScope on_ctrl_c(/*graceful=*/false,
                                        "dsdsa-equilibria");  // Ctrl-C: exit 130 at once
    o.random_free_angles = free_start == "random";
    run::checkInputPath(o.file);
    std::ostringstream out;  // nothing reaches stdout unless the whole run succeeds
    std::vector<std::string> warnings;
    if (o.periodic && o.chart.empty())
      run::writePeriodicTable(o, out, &warnings);
    else if (o.periodic)
      run::writePeriodicChart(o, out);
    else if (o.chart.empty())
      run::writeEquilibriaTable(o, out, &warnings);
    else
      run::writeStabilityChart(o, out);
    std::cout << out.str();
    for (const std::string& w : warnings) run::printError("dsdsa-equilibria", "warning: " + w);
    return run::kExitOk;
  });
}
