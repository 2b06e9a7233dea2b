// dsdsa-butenin: Butenin's approximate analytical solution of the planar single-beam
// slew (thesis Chapter 5) for a spacecraft file; docs/butenin.md.
#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/butenin.hpp"
#include "io/spacecraft_file.hpp"
#include "run/butenin_table.hpp"
#include "run/interrupt.hpp"
#include "run/tool_cli.hpp"

int main(int argc, char** argv) {
  namespace run = dsdsa::run;
  CLI::App app{
      "Butenin's approximate analytical solution (thesis Chapter 5) of a central body with one\n"
      "beam slewing in the orbit plane (circular orbit, one in-plane mode): pitch and vibration\n"
      "during and after the slew, as a table with dsdsa-sim's first columns, or term by term."};
  std::string path;
  double theta_end = 0, step = 0;
  bool coefficients = false, modal = false, exact = false, refined = false, literal = false;
  int order = 1;
  std::vector<std::string> sets;
  app.add_option("FILE", path, "spacecraft file (TOML), or - for stdin")->required();
  const auto* end_opt =
      app.add_option("--theta-end", theta_end, "span of true anomaly [deg] (default: the file's)");
  const auto* step_opt = app.add_option("--step", step, "output step [deg] (default: the file's)");
  app.add_flag(
      "--coefficients", coefficients,
      "print the solution term by term (frequencies, phases, amplitudes) instead of the table");
  const auto* order_opt =
      app.add_option("--alpha-order", order,
                     "Jacobi-Anger order of sin/cos(alpha) about alpha0 + s theta (default 1; 0: "
                     "thesis eq. 5.13)")
          ->check(CLI::Range(0, 8));
  app.add_flag("--literal", literal,
               "the thesis' Sections 5.2-5.3 read literally: --alpha-order 0, the physical-state "
               "hand-off, rates A w cos(tau) (its printed terms during the slew, not after it)");
  app.add_flag("--modal-handoff", modal,
               "with --literal: carry the free modes' amplitudes over the end of the slew");
  app.add_flag("--exact-rates", exact,
               "with --literal: match and hand over states with the closed form's own derivative");
  app.add_flag("--refined", refined,
               "the default (--alpha-order 1, modal hand-off, exact rates; docs/butenin.md)")
      ->excludes("--literal");
  app.add_option("--set", sets, "override a file key, key=value (TOML value syntax); repeatable");
  app.footer(
      "Example:\n"
      "  dsdsa-butenin data/ch5/case1.toml --theta-end 30 --step 0.1 > butenin.tsv\n"
      "  dsdsa-sim data/ch5/case1.toml --theta-end 30 --step 0.1 | dsdsa-compare - butenin.tsv\n"
      "  dsdsa-butenin data/ch5/case2.toml --coefficients\n"
      "Exit status (docs/dsdsa-tools.md): 0 ok, 2 bad input (not a planar single-beam slew, bad\n"
      "option), 3 the method does not apply (resonance, unstable standard form), 70 an internal\n"
      "error, 74 the output could not be written, 130 Ctrl-C (nothing on stdout).");
  return run::runTool("dsdsa-butenin", app, argc, argv, [&]() -> int {
    const run::InterruptScope on_ctrl_c(/*graceful=*/false,
                                        "dsdsa-butenin");  // Ctrl-C: exit 130 at once
    run::checkInputPath(path);
    const dsdsa::io::SpacecraftFile file = dsdsa::io::loadSpacecraftFile(path, sets);
    const dsdsa::model::Spacecraft sc(file.description);
    const dsdsa::model::State s0 = dsdsa::io::initialState(sc, file);
    run::ButeninRun r;
    r.theta_end_deg = end_opt->count() ? theta_end : file.run.theta_end_deg;
    r.step_deg = step_opt->count() ? step : file.run.step_deg;
    r.method = literal ? dsdsa::analysis::literalButeninOptions()
                       : dsdsa::analysis::refinedButeninOptions();
    if (order_opt->count()) r.method.alpha_expansion_order = order;
    if (modal) r.method.modal_handoff = true;
    if (exact) r.method.exact_rates = true;
    const dsdsa::analysis::ButeninSolution sol(sc, s0, r.method);
    const std::vector<std::string> meta = run::buteninMetadata(file, r, coefficients, sets);
    std::ostringstream out;  // nothing reaches stdout unless the whole table is made
    if (coefficients) {
      for (const auto& m : meta) out << "# " << m << '\n';
      out << run::describeSolution(sol);
    } else {
      run::writeButeninTable(sol, s0, r, meta, out);
    }
    std::cout << out.str();
    return run::kExitOk;
  });
}
