#pragma once
// dsdsa-equilibria --periodic (issue 17; beyond the thesis): the 2 pi-periodic solutions of
// a spacecraft in an elliptic orbit, each continued in e from a circular-orbit equilibrium,
// with their Floquet stability (analysis/periodic.hpp); and their chart over two keys
// (e.g. orbit.eccentricity against an inertia ratio). docs/dsdsa-equilibria.md.
#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/periodic.hpp"
#include "run/equilibria_table.hpp"

namespace dsdsa::run {

/// The periodic solutions: run::metadataHeader, the options, the search's counts and the
/// tolerances, then one row per equilibrium of the circular copy of the file (r.nominal:
/// the nominal one only), continued from e = 0 to the file's e: the equilibrium it grows
/// from, the initial state at the file's true anomaly under dsdsa-sim's [initial] key names,
/// the largest Floquet multiplier and the verdict. `warnings` (optional) receives the search's
/// warnings and one per continuation that stopped short of the file's e.
void writePeriodicTable(const EquilibriaRun& r, std::ostream& out,
                        std::vector<std::string>* warnings = nullptr);

/// The Floquet chart over r.chart (two sweeps). When one key is orbit.eccentricity (its
/// values ascending), each value of the other key is one continuation through the chart's
/// eccentricities; otherwise every grid point is continued from e = 0 to the file's e.
/// The nominal equilibrium (the file's initial state refined) is continued. One row per
/// grid point, KEY1 outer.
void writePeriodicChart(const EquilibriaRun& r, std::ostream& out);

/// What `count` continuations cost in all (`work` summed over them): one '#' line.
std::string periodicWorkLine(const analysis::PeriodicWork& work, int count);

/// How the periodic solutions are found and judged: the '#' lines of both tables.
std::vector<std::string> periodicNotes(const analysis::PeriodicOptions& o);

}  // namespace dsdsa::run
