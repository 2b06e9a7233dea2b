// dsdsa-sweep: a grid of dsdsa-sim runs over spacecraft-file keys, run through GNU parallel
// (or written as a Slurm job array), summarized in one table with a row per grid point.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "dsdsa/version.hpp"
#include "dsdsa_error.hpp"
#include "run/sweep.hpp"
#include "run/tool_cli.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using dsdsa::InputError;

struct Options : dsdsa::run::SweepSpec {
  std::string sim;
  unsigned jobs = std::clamp(std::thread::hardware_concurrency(), 1u, dsdsa::run::kMaxSweepJobs);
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

/// The summary on stdout; exit 3 when some run failed.
int collect(const dsdsa::run::SweepSpec& s, const dsdsa::run::SweepGrid& grid) {
  const int failed = dsdsa::run::writeSweepSummary(s, grid, std::cout);
  if (failed == 0) return dsdsa::run::kExitOk;
  std::cerr << "dsdsa-sweep: " << failed << " of " << grid.size()
            << " runs exited non-zero (column exit_status; their logs: joblog, logs/)\n";
  return dsdsa::run::kExitStopped;
}

int sweep(Options o) {
  if (o.collect) {
    const dsdsa::run::SweepSpec d = dsdsa::run::readSweepDescription(o.folder);
    return collect(d, dsdsa::run::parseSweepGrid(d.grid));
  }
  const dsdsa::run::SweepGrid grid = dsdsa::run::parseSweepGrid(o.grid);
  dsdsa::run::checkSweepKeys(o, grid);  // before anything is made or run
  // Absolute paths in the jobs: a cluster's tasks may start in another directory.
  o.file = fs::absolute(o.file).string();
  dsdsa::run::makeSweepFolder(o.folder);
  o.folder = fs::absolute(o.folder).lexically_normal().string();
  dsdsa::run::writeSweepDescription(o);
  const std::string jobs = o.folder + "/jobs.txt";
  std::string lines;
  for (std::size_t i = 0; i < grid.size(); ++i)
    lines += dsdsa::run::runCommand(o.sim, o.file, grid, i, o.sim_args, o.folder) + '\n';
  dsdsa::run::writeSweepFile(jobs, lines);
  const std::string again = "dsdsa-sweep --collect --out " + dsdsa::run::shellQuote(o.folder);
  if (o.slurm) {
    const std::string script = o.folder + "/sweep.slurm";
    dsdsa::run::writeSweepFile(script, dsdsa::run::slurmScript(jobs, grid.size(), o.folder));
    std::cerr << "dsdsa-sweep: wrote " << script << " (" << grid.size()
              << " array tasks); submit it with sbatch, then: " << again << '\n';
    return 0;
  }
  const std::size_t at_once = std::min<std::size_t>(o.jobs, grid.size());
  std::vector<std::string> par = {
      "parallel", "--will-cite",        "--jobs",   std::to_string(at_once),
      "--joblog", o.folder + "/joblog", "--resume", "--arg-file",
      jobs};
  if (isatty(STDERR_FILENO)) par.insert(par.begin() + 1, "--bar");
  const int rc = spawnWait(par);
  if (rc < 0) throw InputError("cannot run GNU parallel (install the Debian package parallel)");
  return collect(o, grid);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  o.folder = "sweep";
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
  app.add_option("FILE", o.file, "spacecraft file (TOML; not -: every run reads it)");
  app.add_option("--grid", o.grid, "KEY=FROM:TO:N, repeatable (cartesian product)");
  app.add_option("--out", o.folder, "sweep folder: runs/, logs/, jobs.txt, joblog, summary.tsv")
      ->capture_default_str();
  app.add_option("--jobs", o.jobs, "parallel runs (default: all cores; at most 256)");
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
      "The keys are checked with the first grid point before anything runs.\n"
      "Exit status (docs/dsdsa-tools.md): 0 every run ok, 2 bad input or options (nothing\n"
      "run), 3 some run exited non-zero, 70 an internal error, 74 the output could not be\n"
      "written.");
  return dsdsa::run::runTool("dsdsa-sweep", app, split, argv, [&]() -> int {
    if (!o.collect && o.file.empty()) throw InputError("FILE is required (or --collect)");
    if (o.jobs < 1 || o.jobs > dsdsa::run::kMaxSweepJobs)
      throw InputError("--jobs " + std::to_string(o.jobs) + ": must be in [1, " +
                       std::to_string(dsdsa::run::kMaxSweepJobs) + "] (runs at a time)");
    if (o.sim.empty()) o.sim = simPath();
    dsdsa::run::checkSweepWords(o, o.sim);
    if (!o.collect) dsdsa::run::checkInputPath(o.file);
    return sweep(o);
  });
}
