#pragma once
// Parameter sweeps (dsdsa-sweep): every point of a grid over spacecraft-file keys is an
// independent dsdsa-sim run with --set KEY=VALUE; the runs go through GNU parallel locally or
// a Slurm job array on a cluster, each writes its own table under the sweep folder, and the
// result is one table with a row per grid point (the keys and summary columns).
#include <cstddef>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "analysis/chart.hpp"
#include "io/table.hpp"

namespace dsdsa::run {

/// The grid: the cartesian product of its axes, the last axis varying fastest.
struct SweepGrid {
  std::vector<analysis::ChartAxis> axes;

  std::size_t size() const;
  /// The (key, value) pairs of grid point `index` (0-based, < size()).
  std::vector<std::pair<std::string, double>> point(std::size_t index) const;
  /// Its --set overrides, "KEY=VALUE" with the value as tomlNumber writes it.
  std::vector<std::string> overrides(std::size_t index) const;
};

/// The most runs at a time (--jobs): each is a process; more than the cores only queue.
inline constexpr unsigned kMaxSweepJobs = 256;

/// Parses the --grid specs "KEY=FROM:TO:N"; InputError naming the spec. At most 10^6 points.
SweepGrid parseSweepGrid(const std::vector<std::string>& specs);

/// A word for a POSIX shell: single-quoted unless it is made of safe characters only.
std::string shellQuote(const std::string& word);

/// The value of a key as TOML text that reads back as the same double: an integral value as a
/// TOML integer (so that integer keys can be swept), any other as a 17-digit float.
std::string tomlNumber(double value);

/// File name of run `index` under the sweep folder: runs/000042.tsv.
std::string runTableName(std::size_t index);

/// The shell command of grid point `index`: dsdsa-sim FILE --set ... SIM_ARGS -q -o TABLE.
std::string runCommand(const std::string& sim, const std::string& file, const SweepGrid& grid,
                       std::size_t index, const std::vector<std::string>& sim_args,
                       const std::string& folder);

/// A Slurm job-array script running line SLURM_ARRAY_TASK_ID + 1 of `jobs_file` with bash,
/// recording its exit status in FOLDER/logs/ID.status. No user text in an #SBATCH line unless
/// sbatch reads it as one plain word (else the task's output goes to logs/ID.out by the script).
std::string slurmScript(const std::string& jobs_file, std::size_t count,
                        const std::string& folder);

/// Exit status per job from GNU parallel's --joblog (Seq is 1-based, in grid order);
/// -1 for a job the log does not list.
std::vector<int> readJobLog(const std::string& path, std::size_t count);

/// What a sweep keeps of one run's table.
struct RunSummary {
  double max_abs_yaw_deg = 0, max_abs_roll_deg = 0, max_abs_pitch_deg = 0;
  std::vector<std::pair<int, double>> max_abs_u_m;  ///< (appendage 1-based, max |u| over its modes)
  double final_jacobi_rel = 0;                      ///< NaN where H is not conserved
};

RunSummary summarize(const io::Table& t);

/// What a sweep is: the file, the grid specs, dsdsa-sim's options, and its folder.
struct SweepSpec {
  std::string file, folder;
  std::vector<std::string> grid, sim_args;
};

/// InputError naming the option unless no word of the sweep (FILE, --out, --grid, --sim, the
/// options after --) holds a control character: a newline would end a line of jobs.txt, the
/// rest a command of its own. FILE "-" is refused too (every run reads the file).
void checkSweepWords(const SweepSpec& s, const std::string& sim);
/// The file interpreted with grid point 0's overrides, as its run will (an unknown or mistyped
/// key is InputError before anything runs).
void checkSweepKeys(const SweepSpec& s, const SweepGrid& grid);
/// FOLDER, FOLDER/runs and FOLDER/logs; InputError naming --out if they cannot be made.
void makeSweepFolder(const std::string& folder);
/// Writes `text` to `path`; OutputError if it cannot.
void writeSweepFile(const std::string& path, const std::string& text);

/// Records the sweep in FOLDER/sweep.txt; InputError if the folder holds another sweep.
void writeSweepDescription(const SweepSpec& s);
/// The sweep recorded in `folder` (for --collect); InputError if there is none.
SweepSpec readSweepDescription(const std::string& folder);
/// Exit status per grid point: GNU parallel's job log, or the Slurm tasks' status files.
std::vector<int> sweepStatuses(const SweepSpec& s, std::size_t count);
/// The summary table, a row per grid point, to `out` and FOLDER/summary.tsv; returns how many
/// runs exited non-zero.
int writeSweepSummary(const SweepSpec& s, const SweepGrid& grid, std::ostream& out);

}  // namespace dsdsa::run
