#pragma once
// One dsdsa-sim run: a spacecraft and run settings in, a table out (columns as in
// docs/dsdsa-sim.md). The tool's main only parses the command line and writes the result.
#include <csignal>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "io/spacecraft_file.hpp"
#include "model/spacecraft.hpp"
#include "model/state.hpp"

namespace dsdsa::run {

struct SimResult {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  ///< every row (simulate); empty when streamed
  std::vector<double> last_row;           ///< the last row (empty: none)
  long row_count = 0;
  bool stopped = false;
  bool interrupted = false;  ///< stopped by SimStreaming::interrupt (SIGINT)
  std::string stop_reason;
  long rhs_evaluations = 0;
  std::string method_report;      ///< the method used and why (auto's choice), for the metadata
  std::string fast_modes_report;  ///< empty, or the quasi-static modes and what they neglect
  /// The quasi-static modes' names (u1_x1, ...): their columns follow the static deflection.
  std::vector<std::string> quasi_static_modes;
  bool jacobi_conserved = false;  ///< jacobi_rel is filled (circular, nothing prescribed, Q = 0)
  /// Empty, or the first sample at which a modal coordinate passed 10% of its appendage's
  /// deployed length (a twist 0.5 rad): the linear modal model no longer holds.
  std::string warning;
};

/// Column names for a spacecraft: theta_deg, orbit, t_min, yaw_deg, roll_deg, pitch_deg,
/// alpha<i>_<axis>_deg (free slews), u<i>_<dir><j>_m (modes), l<i>_m (every appendage's
/// deployed length), with a [control] table torque_<x|y|z>_nm and impulse_<x|y|z>_nms, then
/// jacobi_rel.
std::vector<std::string> simColumns(const model::Spacecraft& sc);

/// Whether the Jacobi integral is a constant of the motion for this spacecraft (docs/model.md
/// section 3): circular orbit, nothing prescribed, no generalized force (hook, modal or hinge
/// damping, control).
bool jacobiConserved(const model::Spacecraft& sc);

/// Where a streamed run's rows go, and what may end it early.
struct SimStreaming {
  std::function<void(const std::vector<double>& row)> row;  ///< each row as it is produced
  std::function<void(double fraction)> progress;            ///< optional: the fraction done
  /// Optional: ends the run (interrupted = true) once non-zero (run::interruptFlag()).
  const volatile std::sig_atomic_t* interrupt = nullptr;
};

/// Integrates `sc` from `initial` with `run` (checked by checkRunSettings: InputError), handing
/// each row to `stream.row` and keeping none (SimResult::rows empty, last_row the last): memory
/// independent of the number of rows. A diverging run comes back with stopped = true.
SimResult simulateStreaming(const model::Spacecraft& sc, const model::State& initial,
                            const io::RunSettings& run, const SimStreaming& stream);

/// simulateStreaming keeping every row in SimResult::rows; `progress` (optional) sees the
/// fraction done; `interrupt` (optional) ends the run once non-zero (SimStreaming::interrupt).
SimResult simulate(const model::Spacecraft& sc, const model::State& initial,
                   const io::RunSettings& run,
                   const std::function<void(double fraction)>& progress = {},
                   const volatile std::sig_atomic_t* interrupt = nullptr);

/// The same for a file: builds its spacecraft (once) and initial state.
SimResult simulate(const io::SpacecraftFile& f, const io::RunSettings& run,
                   const std::function<void(double fraction)>& progress = {},
                   const volatile std::sig_atomic_t* interrupt = nullptr);

/// Warnings on the output sampling of a finished run: for each mode whose period in true
/// anomaly at the appendage's final deployed length (dynamics::clampedModalFrequencies, and
/// clampedTwistFrequencies for the torsion modes) is
/// shorter than twice the output step, the modal column is aliased; the note names the mode,
/// its period and a step of an eighth of it. Quasi-static modes (SimResult::quasi_static_modes)
/// are not aliased: they have no vibration, their column follows the static deflection.
std::vector<std::string> samplingNotes(const model::Spacecraft& sc, const io::RunSettings& run,
                                       const SimResult& res);

/// The notes as one line (for --quiet): how many columns are aliased and the step that
/// resolves them all; empty when there are none.
std::string samplingSummary(const model::Spacecraft& sc, const io::RunSettings& run,
                            const SimResult& res);

/// The '#' lines of the table: run::metadataHeader, each --set, the options, the tolerances
/// and what jacobi_rel holds.
std::vector<std::string> simMetadata(const io::SpacecraftFile& f, const io::RunSettings& run,
                                     const std::vector<std::string>& sets, bool jacobi_conserved);

/// The '#' lines after the rows (docs/dsdsa-sim.md): "rhs_evaluations: N", "method_used: ...",
/// "fast_modes: ..." with quasi-static modes, "warning: ..." for a run that left the linear modal
/// model, and, for a run that stopped, "stopped: WHY".
std::vector<std::string> simTrailer(const SimResult& res);

/// The table: `meta`, the header, the rows, then simTrailer.
void writeSimTable(std::ostream& out, const std::vector<std::string>& meta, const SimResult& res);

}  // namespace dsdsa::run
