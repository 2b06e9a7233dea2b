#pragma once
// One dsdsa-sim run: a spacecraft file and run settings in, a table out (columns as in
// docs/dsdsa-sim.md). The tool's main only parses the command line and writes the result.
#include <functional>
#include <string>
#include <vector>

#include "dynamics/integrate.hpp"
#include "io/spacecraft_file.hpp"

namespace dsdsa::io {

struct SimResult {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  bool stopped = false;
  std::string stop_reason;
  long rhs_evaluations = 0;
  std::string method_report;  ///< dynamics::IntegrationResult::method_report
  bool jacobi_conserved = false;  ///< jacobi_rel is filled (circular, nothing prescribed, Q = 0)
};

/// Column names for a spacecraft: theta_deg, orbit, t_min, yaw_deg, roll_deg, pitch_deg,
/// alpha<i>_<axis>_deg (free slews), u<i>_<dir><j>_m (modes), l<i>_m (every appendage's
/// deployed length), jacobi_rel.
std::vector<std::string> simColumns(const model::Spacecraft& sc);

/// The true anomalies [rad] sampled: theta0, theta0 + step, ..., theta0 + theta_end (the
/// end included even when it is not a multiple of the step). InputError beyond 10^7 rows.
std::vector<double> sampleAnomalies(double theta0_rad, const RunSettings& run);

/// Whether the Jacobi integral is a constant of the motion for this spacecraft (docs/model.md
/// section 3): circular orbit, nothing prescribed, no generalized force.
bool jacobiConserved(const model::Spacecraft& sc);

/// Integrates the file's spacecraft with `run`; `progress` (optional) sees the fraction done.
/// InputError for a bad file or settings; a diverging run comes back with stopped = true.
SimResult simulate(const SpacecraftFile& f, const RunSettings& run,
                   const std::function<void(double fraction)>& progress = {});

/// Warnings on the output sampling of a finished run: for each mode whose period in true
/// anomaly at the appendage's final deployed length (dynamics::clampedModalFrequencies) is
/// shorter than twice the output step, the modal column is aliased; the note names the mode,
/// its period and a step of an eighth of it.
std::vector<std::string> samplingNotes(const SpacecraftFile& f, const RunSettings& run,
                                       const SimResult& res);

dynamics::Method parseMethod(const std::string& name);

}  // namespace dsdsa::io
