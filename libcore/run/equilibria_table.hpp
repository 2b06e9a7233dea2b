#pragma once
// dsdsa-equilibria's two tables (thesis Chapter 4, docs/dsdsa-equilibria.md): the relative
// equilibria of a spacecraft file with their stiffness, verdicts and frequencies; and the
// stability chart of the nominal equilibrium over two file keys.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace dsdsa::run {

/// The most random starts a search may ask for.
inline constexpr int kMaxStarts = 1'000'000;

struct EquilibriaRun {
  std::string file;          ///< path, or "-" for stdin
  double at_minute = 0.0;    ///< every prescribed quantity frozen at this time [min]
  int starts = 200;          ///< random starts of the search
  bool stable_only = false;  ///< list only equilibria stable by K or linearly stable
  std::uint64_t seed = 1;
  bool random_free_angles = true;  ///< --free-start random (else nominal)
  std::vector<std::string> sets;   ///< --set overrides of file keys
  std::vector<std::string> chart;  ///< two sweeps KEY=FROM:TO:N, or none
  /// --nominal: only the equilibrium reached from the file's initial state (no search).
  bool nominal = false;
  /// --periodic: the periodic solutions of an elliptic orbit (run/periodic_table.hpp).
  bool periodic = false;
  /// --jobs: threads for the charts' grid points and the periodic continuations (0: all
  /// cores, std::thread::hardware_concurrency). The output does not depend on it.
  int jobs = 0;
};

/// The most threads --jobs may ask for (more than the cores only queue).
inline constexpr int kMaxJobs = 256;

/// InputError unless 1 <= starts <= kMaxStarts (dsdsa-equilibria's and dsdsa-linearize's).
void checkStarts(int starts);

/// InputError unless checkStarts passes, at_minute is finite and >= 0 and 0 <= jobs <= kMaxJobs.
void checkEquilibriaRun(const EquilibriaRun& r);

/// The search: run::metadataHeader, the options and the counts, then one row per equilibrium.
/// With r.nominal, one row: the equilibrium reached from the file's initial state by Newton
/// steps (analysis::refineEquilibrium), no random search (EvaluationError if none is reached).
/// `warnings` (optional) receives what the user should know of the search's completeness: an
/// equilibrium reached by one random start only, or the rounds' cap reached.
void writeEquilibriaTable(const EquilibriaRun& r, std::ostream& out,
                          std::vector<std::string>* warnings = nullptr);

/// The stability chart over r.chart (two sweeps): the file is read once; each grid point
/// applies the two values as overrides (an invalid combination is a row with valid = 0).
void writeStabilityChart(const EquilibriaRun& r, std::ostream& out);

}  // namespace dsdsa::run
