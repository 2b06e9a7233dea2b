#pragma once
// The '#' lines and the cell formats shared by dsdsa-equilibria's tables (search, periodic
// solutions and both charts).
#include <Eigen/Dense>
#include <string>
#include <utility>
#include <vector>

#include "analysis/chart.hpp"
#include "analysis/equilibria.hpp"
#include "io/spacecraft_file.hpp"
#include "run/equilibria_table.hpp"

namespace dsdsa::run {

/// run::metadataHeader, the options line and what "frozen" means.
std::vector<std::string> equilibriaMetadata(const EquilibriaRun& r, const io::SpacecraftFile& f);

/// What the search table's columns hold.
std::vector<std::string> searchColumnNotes();

/// The wall time and the threads used: its own '#' line, the one line of the output that
/// changes from run to run (so a test may compare everything else).
std::string timeLine(double seconds, int threads);

/// A number as a cell: io::formatCell with a negative zero written "0" (never "-0").
std::string numberCell(double v);

/// An orientation as a cell, without spaces: analysis::orientationName with ',' between
/// the axes, e.g. "x0=+X,y0=+Z,z0=-Y" (the order of central_body.reference's list).
std::string orientationCell(const Eigen::Matrix3d& A);

/// The search of r (analysis::searchEquilibria with r's starts, seed and free start), or with
/// r.nominal the one equilibrium reached from q0 (EvaluationError if none).
analysis::EquilibriumSearch searchOrNominal(const EquilibriaRun& r,
                                            const model::SpacecraftDescription& frozen,
                                            const Eigen::VectorXd& q0);

/// The '#' line "equilibria: ..." of a search: its counts and time.
std::string countsLine(const EquilibriaRun& r, const analysis::EquilibriumSearch& search,
                       double secs);

/// The warnings of a search: the cap of rounds hit, an equilibrium reached by one random start.
std::vector<std::string> searchWarnings(const analysis::EquilibriumSearch& search);

// Shared by the two charts (defined in chart_table.cpp).

/// The two axes of --chart, KEY1=A:B:N KEY2=C:D:M: InputError unless there are two, each
/// well formed, over two different keys.
std::pair<analysis::ChartAxis, analysis::ChartAxis> parseChartAxes(
    const std::vector<std::string>& chart);

/// "key=value" with the value as TOML text that reads back as the same double (tomlNumber).
std::string tomlOverride(const std::string& key, double value);

/// The frozen description (at `at_minute`) and the initial coordinates of the document with
/// these overrides; `file_out` (optional) receives the interpreted file. Validates.
std::pair<model::SpacecraftDescription, Eigen::VectorXd> chartProblem(
    const io::SpacecraftDocument& doc, const std::vector<std::string>& sets, double at_minute,
    io::SpacecraftFile* file_out);

}  // namespace dsdsa::run
