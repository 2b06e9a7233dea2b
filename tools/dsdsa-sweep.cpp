// dsdsa-sweep: a grid of dsdsa-sim runs over spacecraft-file keys, run through GNU parallel
// (or written as a Slurm job array), summarized in one table with a row per grid point.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "dsdsa/version.hpp"
#include "run/tool_cli.hpp"
#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"
#include "io/table.hpp"
#include "model/spacecraft.hpp"
#include "run/sweep.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using dsdsa::InputError;

struct Options {
  std::string file, folder = "sweep", sim;
  std::vector<std::string> grid, sim_args;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool slurm = false, collect = false;
};

/// dsdsa-sim beside this executable, else on PATH.
std::string simPath() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::exists(self.parent_path() / "dsdsa-sim")) return self.parent_path() / "dsdsa-sim";
  return "dsdsa-sim";
}

/// Runs argv (no shell), waits; the exit status, 128 + signal, or -1 if it could not start.
int spawnWait(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int st = 0;
  if (waitpid(pid, &st, 0) < 0) return -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/// The sweep's own description in its folder; a folder holding another sweep is refused.
void writeDescription(const Options& o) {
  std::string text = "file\t" + o.file + "\n";
  for (const auto& g : o.grid) text += "grid\t" + g + "\n";
  for (const auto& a : o.sim_args) text += "sim_arg\t" + a + "\n";
  const fs::path p = fs::path(o.folder) / "sweep.txt";
  if (fs::exists(p)) {
    std::ifstream in(p);
    const std::string old{std::istreambuf_iterator<char>(in), {}};
    if (old != text)
      throw InputError("--out " + o.folder +
                       ": the folder holds another sweep (its sweep.txt differs); use a new folder");
    return;
  }
  std::ofstream(p) << text;
}

Options readDescription(const std::string& folder) {
  std::ifstream in(fs::path(folder) / "sweep.txt");
  if (!in) throw InputError("--collect " + folder + ": no sweep.txt (not a dsdsa-sweep folder)");
  Options o;
  o.folder = folder;
  std::string line;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    const std::string k = line.substr(0, tab), v = line.substr(tab + 1);
    if (k == "file") o.file = v;
    if (k == "grid") o.grid.push_back(v);
    if (k == "sim_arg") o.sim_args.push_back(v);
  }
  return o;
}

/// Exit status per grid point: GNU parallel's job log, or the Slurm tasks' status files.
std::vector<int> statuses(const Options& o, std::size_t n) {
  std::vector<int> st = dsdsa::run::readJobLog(o.folder + "/joblog", n);
  for (std::size_t i = 0; i < n; ++i) {
    std::ifstream s(o.folder + "/logs/" + std::to_string(i) + ".status");
    if (st[i] < 0 && s) s >> st[i];
  }
  return st;
}

int collect(const Options& o, const dsdsa::run::SweepGrid& grid) {
  const std::size_t n = grid.size();
  const std::vector<int> st = statuses(o, n);
  std::vector<dsdsa::run::RunSummary> sums(n);
  int max_appendage = 0, failed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    failed += st[i] != 0;
    const fs::path t = fs::path(o.folder) / dsdsa::run::runTableName(i);
    if (!fs::exists(t)) continue;
    sums[i] = dsdsa::run::summarize(dsdsa::io::readTableFile(t));
    for (const auto& [app, u] : sums[i].max_abs_u_m) max_appendage = std::max(max_appendage, app);
  }
  std::vector<std::string> cols = {"run"};
  for (const auto& a : grid.axes) cols.push_back(a.key);
  cols.insert(cols.end(), {"exit_status", "max_abs_yaw_deg", "max_abs_roll_deg", "max_abs_pitch_deg"});
  for (int a = 1; a <= max_appendage; ++a) cols.push_back("max_abs_u" + std::to_string(a) + "_m");
  cols.push_back("jacobi_rel_final");
  std::vector<std::string> meta = {"dsdsa-sweep " + std::string(dsdsa::kVersion),
                                   "input: " + dsdsa::io::escapeText(o.file),
                                   "folder: " + dsdsa::io::escapeText(o.folder)};
  for (const auto& g : o.grid) meta.push_back("grid: " + dsdsa::io::escapeText(g));
  std::string args;
  for (const auto& a : o.sim_args) args += " " + dsdsa::run::shellQuote(a);
  meta.push_back("dsdsa-sim options:" + dsdsa::io::escapeText(args));
  meta.push_back("exit_status: dsdsa-sim's (0 ok, 2 bad input, 3 stopped; -1 not run); the summary "
                 "columns are empty for a run without a table");
  std::ofstream file(fs::path(o.folder) / "summary.tsv");
  for (std::ostream* os : {static_cast<std::ostream*>(&std::cout), static_cast<std::ostream*>(&file)}) {
    dsdsa::io::TableWriter w(*os, meta, cols);
    for (std::size_t i = 0; i < n; ++i) {
      const double nan = std::nan("");
      const bool have = fs::exists(fs::path(o.folder) / dsdsa::run::runTableName(i));
      std::vector<double> row = {static_cast<double>(i)};
      for (const auto& [k, v] : grid.point(i)) row.push_back(v);
      row.push_back(st[i]);
      const auto& s = sums[i];
      for (double v : {s.max_abs_yaw_deg, s.max_abs_roll_deg, s.max_abs_pitch_deg})
        row.push_back(have ? v : nan);
      for (int a = 1; a <= max_appendage; ++a) {
        double u = nan;
        for (const auto& [app, m] : s.max_abs_u_m)
          if (app == a) u = m;
        row.push_back(have ? u : nan);
      }
      row.push_back(have ? s.final_jacobi_rel : nan);
      w.row(row);
    }
  }
  if (failed) {
    std::cerr << "dsdsa-sweep: " << failed << " of " << n
              << " runs exited non-zero (column exit_status; their logs: joblog, logs/)\n";
    return 3;
  }
  return 0;
}

int sweep(Options o) {
  if (o.collect) {
    Options d = readDescription(o.folder);
    return collect(d, dsdsa::run::parseSweepGrid(d.grid));
  }
  const dsdsa::run::SweepGrid grid = dsdsa::run::parseSweepGrid(o.grid);
  {  // the nominal file must load and be a valid spacecraft before anything runs
    const dsdsa::io::SpacecraftFile f = dsdsa::io::loadSpacecraftFile(o.file);
    (void)dsdsa::model::Spacecraft(f.description);
  }
  // Absolute paths in the jobs: a cluster's tasks may start in another directory.
  o.file = fs::absolute(o.file).string();
  fs::create_directories(fs::path(o.folder) / "runs");
  fs::create_directories(fs::path(o.folder) / "logs");
  o.folder = fs::absolute(o.folder).lexically_normal().string();
  writeDescription(o);
  const std::string jobs = o.folder + "/jobs.txt";
  {
    std::ofstream j(jobs);
    const std::string sim = o.sim.empty() ? simPath() : o.sim;
    for (std::size_t i = 0; i < grid.size(); ++i)
      j << dsdsa::run::runCommand(sim, o.file, grid, i, o.sim_args, o.folder) << '\n';
    if (!j) throw std::runtime_error("cannot write " + jobs);
  }
  if (o.slurm) {
    const std::string script = o.folder + "/sweep.slurm";
    std::ofstream(script) << dsdsa::run::slurmScript(jobs, grid.size(), o.folder);
    std::cerr << "dsdsa-sweep: wrote " << script << " (" << grid.size()
              << " array tasks); submit it with sbatch, then: dsdsa-sweep --collect " << o.folder
              << '\n';
    return 0;
  }
  std::vector<std::string> par = {"parallel", "--will-cite", "--jobs", std::to_string(o.jobs),
                                  "--joblog", o.folder + "/joblog", "--resume", "--arg-file", jobs};
  if (isatty(STDERR_FILENO)) par.insert(par.begin() + 1, "--bar");
  const int rc = spawnWait(par);
  if (rc < 0) throw InputError("cannot run GNU parallel (install the Debian package parallel)");
  return collect(o, grid);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  // Everything after "--" goes to dsdsa-sim unchanged.
  int split = argc;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--") split = i;
  for (int i = split + 1; i < argc; ++i) o.sim_args.emplace_back(argv[i]);
  CLI::App app{
      "Run a grid of dsdsa-sim runs over spacecraft-file keys (each point is dsdsa-sim FILE --set\n"
      "KEY=VALUE ...), locally through GNU parallel or on a cluster as a Slurm job array, and\n"
      "print one table: a row per grid point with its keys, dsdsa-sim's exit status, max |yaw|,\n"
      "|roll|, |pitch|, max |u| per appendage and the final Jacobi drift."};
  app.add_option("FILE", o.file, "spacecraft file (TOML)");
  app.add_option("--grid", o.grid, "KEY=FROM:TO:N, repeatable (cartesian product)");
  app.add_option("--out", o.folder, "sweep folder: runs/, logs/, jobs.txt, joblog, summary.tsv")
      ->capture_default_str();
  app.add_option("--jobs", o.jobs, "parallel runs (default: all cores)");
  app.add_flag("--slurm", o.slurm, "write FOLDER/sweep.slurm (sbatch it) instead of running");
  app.add_flag("--collect", o.collect, "summarize the finished runs of --out FOLDER (after Slurm)");
  app.add_option("--sim", o.sim, "the dsdsa-sim to run (default: beside this tool, else PATH)");
  app.footer(
      "Options after -- go to every dsdsa-sim run. A sweep interrupted or partly failed resumes\n"
      "where it stopped when run again with the same arguments (GNU parallel's --resume).\n"
      "Examples:\n"
      "  dsdsa-sweep data/ch6/shuttle/reference.toml --grid appendage[1].ei_x_nm2=1e5:4e5:4 \\\n"
      "      --out shuttle-ei -- --orbits 1 --step 2 > shuttle-ei.tsv\n"
      "  dsdsa-sweep data/ch5/case1.toml --grid orbit.period_min=90:120:7 --slurm --out p -- "
      "--theta-end 30\n"
      "  sbatch p/sweep.slurm; dsdsa-sweep --collect --out p > p.tsv\n"
      "Exit status (docs/dsdsa-tools.md): 0 every run ok, 2 bad input or options, 3 some run\n"
      "exited non-zero, 70 an internal error, 74 the output could not be written.");
  return dsdsa::run::runTool("dsdsa-sweep", app, split, argv, [&]() -> int {
    if (!o.collect && o.file.empty()) throw InputError("FILE is required (or --collect)");
    if (o.jobs < 1) throw InputError("--jobs must be at least 1");
    if (!o.collect) dsdsa::run::checkInputPath(o.file);
    return sweep(o);
  });
}
