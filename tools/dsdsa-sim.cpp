// dsdsa-sim: integrate a spacecraft file over the true anomaly and print the table.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "dsdsa/version.hpp"
#include "dsdsa_error.hpp"
#include "io/sim_run.hpp"
#include "io/table.hpp"

namespace {

namespace fs = std::filesystem;
using dsdsa::InputError;

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

/// Progress on stderr: a bar on a terminal, a line every 10% otherwise.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(double f) {
    if (quiet_) return;
    const int pct = static_cast<int>(std::floor(f * 100.0 + 1e-9));
    if (tty_) {
      if (pct == last_) return;
      last_ = pct;
      const int w = 40, fill = pct * w / 100;
      std::cerr << "\rdsdsa-sim [" << std::string(static_cast<size_t>(fill), '#')
                << std::string(static_cast<size_t>(w - fill), ' ') << "] " << pct << "%"
                << std::flush;
    } else {
      const int tenth = pct / 10;
      if (tenth == last_) return;
      last_ = tenth;
      std::cerr << "dsdsa-sim: " << tenth * 10 << "%\n";
    }
  }
  void done() {
    if (!quiet_ && tty_ && last_ >= 0) std::cerr << '\n';
  }

 private:
  bool quiet_, tty_;
  int last_ = -1;
};

int run(int argc, char** argv) {
  CLI::App app{
      "Integrate the attitude, slew, deployment and vibration of a spacecraft file over the\n"
      "true anomaly (Boost.Odeint) and print a tab-separated table to stdout."};
  std::string input, out_path, method;
  std::vector<std::string> sets;
  double theta_end = 0, orbits = 0, step = 0, rtol = 0, atol = 0, angle_limit = 0;
  bool quiet = false;
  app.add_option("FILE", input, "spacecraft file (TOML, docs/spacecraft-file.md), or - for stdin")
      ->required();
  auto* o_end =
      app.add_option("--theta-end", theta_end, "integrate DEG of true anomaly from the start");
  auto* o_orb =
      app.add_option("--orbits", orbits, "integrate N orbits (360 deg each)")->excludes(o_end);
  auto* o_step = app.add_option("--step", step, "output spacing in true anomaly [deg]");
  auto* o_rtol = app.add_option("--rtol", rtol, "relative tolerance of the integrator");
  auto* o_atol = app.add_option("--atol", atol, "absolute tolerance of the integrator");
  auto* o_meth =
      app.add_option("--method", method,
                     "auto (default: bdf when stiff, else erk8), bdf (CVODE), erk8 (ARKODE "
                     "Fehlberg 7(8), dense output), dopri5, rkf78, rosenbrock4")
          ->check(CLI::IsMember({"auto", "bdf", "erk8", "dopri5", "rkf78", "rosenbrock4"}));
  auto* o_lim = app.add_option("--angle-limit", angle_limit,
                               "stop when |yaw|, |roll| or |pitch| exceeds DEG (0: no limit)");
  app.add_option("--set", sets, "override a file key before interpretation: key.path=TOML value")
      ->take_all();
  app.add_option("-o,--output", out_path, "write the table to OUT (whole or not at all)");
  app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  app.set_version_flag("--version", std::string(dsdsa::kVersion));
  app.footer(
      "Example:\n"
      "  dsdsa-sim data/ch5/case1.toml --theta-end 30 --step 0.1 --set run.rtol=1e-8 -o case1.tsv\n"
      "  sed 's/5.7/3.0/' data/ch5/case2.toml | dsdsa-sim - --orbits 1 | awk '{print $1, $6}'\n"
      "Options override the file's [run] table; file overrides the defaults.\n"
      "Exit status: 0 ok, 2 bad input or options (nothing on stdout), 3 the run stopped\n"
      "(angle limit, Bryant singularity, non-finite values): the rows so far are kept.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "dsdsa-sim: " << e.what() << " (see --help)\n";
    return 2;
  }

  Progress progress(quiet);
  std::string tmp_path;
  try {
    const dsdsa::io::SpacecraftFile f = dsdsa::io::loadSpacecraftFile(input, sets);
    dsdsa::io::RunSettings r = f.run;
    if (o_end->count()) r.theta_end_deg = theta_end;
    if (o_orb->count()) r.theta_end_deg = 360.0 * orbits;
    if (o_step->count()) r.step_deg = step;
    if (o_rtol->count()) r.rtol = rtol;
    if (o_atol->count()) r.atol = atol;
    if (o_meth->count()) r.method = method;
    if (o_lim->count()) r.angle_limit_deg = angle_limit;
    if (!(r.theta_end_deg > 0) || !std::isfinite(r.theta_end_deg))
      throw InputError("--theta-end/--orbits: " + fmt(r.theta_end_deg) +
                       " deg is not allowed (must be > 0)");
    if (!(r.step_deg > 0) || !std::isfinite(r.step_deg))
      throw InputError("--step: " + fmt(r.step_deg) + " is not allowed (must be > 0)");
    if (!(r.rtol > 0 && r.rtol < 1))
      throw InputError("--rtol: " + fmt(r.rtol) + " is not allowed (must be in (0, 1))");
    if (!(r.atol > 0) || !std::isfinite(r.atol))
      throw InputError("--atol: " + fmt(r.atol) + " is not allowed (must be > 0)");
    if (!(r.angle_limit_deg >= 0) || !std::isfinite(r.angle_limit_deg))
      throw InputError("--angle-limit: " + fmt(r.angle_limit_deg) +
                       " is not allowed (must be >= 0)");
    (void)dsdsa::io::sampleAnomalies(0.0, r);  // row-count check before any output

    if (!out_path.empty()) {
      const auto dir = fs::absolute(out_path).parent_path();
      if (!fs::is_directory(dir))
        throw InputError("-o " + out_path + ": no directory " + dir.string());
    }

    std::vector<std::string> meta = {
        "dsdsa-sim " + std::string(dsdsa::kVersion),
        "input: " + f.source + " fnv1a64:" + f.content_hash,
    };
    if (!f.title.empty()) meta.push_back("title: " + f.title);
    for (const auto& s : sets) meta.push_back("set: " + s);
    meta.push_back("options: theta_end_deg=" + fmt(r.theta_end_deg) +
                   " step_deg=" + fmt(r.step_deg) + " method=" + r.method +
                   " angle_limit_deg=" + fmt(r.angle_limit_deg));
    meta.push_back("tolerances: rtol=" + fmt(r.rtol) + " atol=" + fmt(r.atol));

    const dsdsa::io::SimResult res =
        dsdsa::io::simulate(f, r, [&](double frac) { progress(frac); });
    progress.done();
    meta.push_back("method_used: " + res.method_report);
    meta.push_back(res.jacobi_conserved
                       ? "jacobi_rel: (H - H0)/|H0|, Jacobi integral H = T2 - T0 + V"
                       : "jacobi_rel: empty (H is not conserved: elliptic orbit, prescribed motion "
                         "or a force)");

    auto write = [&](std::ostream& os) {
      dsdsa::io::TableWriter w(os, meta, res.columns);
      for (const auto& row : res.rows) w.row(row);
      w.comment("rhs_evaluations: " + std::to_string(res.rhs_evaluations));
      if (res.stopped) w.comment("stopped: " + res.stop_reason);
    };
    if (out_path.empty()) {
      write(std::cout);
      std::cout.flush();
    } else {
      tmp_path = out_path + ".tmp" + std::to_string(getpid());
      {
        std::ofstream os(tmp_path, std::ios::binary);
        if (!os) throw std::runtime_error("cannot write " + tmp_path);
        write(os);
        os.flush();
        if (!os) throw std::runtime_error("cannot write " + tmp_path);
      }
      fs::rename(tmp_path, out_path);
      tmp_path.clear();
    }
    for (const std::string& note : dsdsa::io::samplingNotes(f, r, res))
      std::cerr << "dsdsa-sim: note: " << note << '\n';
    if (res.stopped) {
      std::cerr << "dsdsa-sim: stopped: " << res.stop_reason << '\n';
      return 3;
    }
    return 0;
  } catch (const InputError& e) {
    progress.done();
    std::cerr << "dsdsa-sim: " << e.what() << '\n';
    if (!tmp_path.empty()) fs::remove(tmp_path);
    return 2;
  } catch (const std::exception& e) {
    progress.done();
    std::cerr << "dsdsa-sim: error: " << e.what() << '\n';
    std::error_code ec;
    if (!tmp_path.empty()) fs::remove(tmp_path, ec);
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // e.g. out of memory while reporting
    std::cerr << "dsdsa-sim: error: " << e.what() << '\n';
    return 1;
  }
}
