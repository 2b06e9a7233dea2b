// dsdsa-sim: integrate a spacecraft file over the true anomaly and print the table.
#include <string>
#include <vector>

#include "run/output_file.hpp"
#include "run/settings.hpp"
#include "run/sim_tool.hpp"
#include "run/tool_cli.hpp"

int main(int argc, char** argv) {
  namespace run = dsdsa::run;
  CLI::App app{
      "Integrate the attitude, slew, deployment and vibration of a spacecraft file over the\n"
      "true anomaly (SUNDIALS CVODE Adams or Odeint rkf78 by default, chosen by --method auto;\n"
      "CVODE BDF, ARKODE erk8 and the other Odeint methods by name) and print a tab-separated\n"
      "table to stdout, its rows as they come."};
  std::string input, out_path, method;
  std::vector<std::string> sets;
  double theta_end = 0, orbits = 0, step = 0, rtol = 0, atol = 0, angle_limit = 0;
  double minutes = 0, step_min = 0;
  bool quiet = false;
  app.add_option("FILE", input, "spacecraft file (TOML, docs/spacecraft-file.md), or - for stdin")
      ->required();
  auto* o_end =
      app.add_option("--theta-end", theta_end,
                     "integrate DEG of true anomaly from the start (default 360; 1e-9 to 3.6e7)");
  auto* o_orb =
      app.add_option("--orbits", orbits, "integrate N orbits (360 deg each)")->excludes(o_end);
  auto* o_step = app.add_option("--step", step, "output spacing in true anomaly [deg] (default 1)");
  // A span in time (maneuvers of seconds): rows at equal time steps.
  auto* o_min = app.add_option("--minutes", minutes, "integrate M minutes from the start")
                    ->excludes(o_end)
                    ->excludes(o_orb);
  auto* o_step_min =
      app.add_option("--step-min", step_min, "output spacing in time [min]")->excludes(o_step);
  auto* o_rtol =
      app.add_option("--rtol", rtol, "relative tolerance of the integrator (default 1e-10)");
  auto* o_atol =
      app.add_option("--atol", atol,
                     "absolute tolerance of the integrator (default 1e-12), for every kind of "
                     "coordinate unless the file gives run.atol_angle or run.atol_modal_m");
  auto* o_meth =
      app.add_option(
             "--method", method,
             "auto (default: Adams or rkf78 by stiffness and initial vibration, each column as "
             "accurate as a one-step method; the choice in '# method_used'), bdf "
             "(CVODE), adams (CVODE), erk8 (ARKODE Fehlberg 7(8)), dopri5, rkf78, rosenbrock4")
          ->check(CLI::IsMember(run::methodNames()));
  auto* o_lim = app.add_option("--angle-limit", angle_limit,
                               "stop when |yaw|, |roll| or |pitch| exceeds DEG (0: no limit)");
  app.add_option("--set", sets, "override a file key before interpretation: key.path=TOML value")
      ->take_all();
  app.add_option("-o,--output", out_path,
                 "write the table to OUT (whole or not at all: a new temporary file beside it, "
                 "renamed at the end; not FILE itself)");
  app.add_flag("-q,--quiet", quiet, "no progress on stderr; the aliasing notes in one line");
  app.footer(
      "Example:\n"
      "  dsdsa-sim data/ch5/case1.toml --theta-end 30 --step 0.1 --set run.rtol=1e-8 -o case1.tsv\n"
      "  sed 's/5.7/3.0/' data/ch5/case2.toml | dsdsa-sim - --orbits 1 | awk '{print $1, $6}'\n"
      "Options override the file's [run] table; file overrides the defaults.\n"
      "Exit status (docs/dsdsa-tools.md): 0 ok, 2 bad input or options (nothing on stdout),\n"
      "3 the run stopped (angle limit, Bryant singularity, non-finite values): the rows so far\n"
      "are kept; 70 an internal error; 74 the output could not be written; 130 Ctrl-C: the\n"
      "rows so far are kept on stdout (with -o: OUT untouched, no temporary file left).");
  return run::runTool("dsdsa-sim", app, argc, argv, [&]() -> int {
    const bool to_file = app.count("--output") > 0;
    if (to_file) run::checkOutputPath("-o", out_path);
    run::checkInputPath(input);
    const dsdsa::io::SpacecraftFile f = dsdsa::io::loadSpacecraftFile(input, sets);
    dsdsa::io::RunSettings r = f.run;
    if (o_end->count()) r.theta_end_deg = theta_end;
    if (o_orb->count()) r.theta_end_deg = 360.0 * orbits;
    if (o_step->count()) r.step_deg = step;
    if (o_end->count() || o_orb->count()) r.minutes = 0;  // the span in true anomaly
    if (o_step->count()) r.step_min = 0;
    if (o_min->count()) r.minutes = minutes;
    if (o_step_min->count()) r.step_min = step_min;
    if (o_rtol->count()) r.rtol = rtol;
    if (o_atol->count()) r.atol = atol;
    if (o_meth->count()) r.method = method;
    if (o_lim->count()) r.angle_limit_deg = angle_limit;
    run::checkRunSettings(r);  // before any output
    if (to_file) {
      run::checkOutputTarget(out_path);
      run::checkNotAnInput("-o", out_path, {input});
    }
    return run::runSimTool(f, r, {sets, to_file ? out_path : std::string(), quiet});
  });
}
