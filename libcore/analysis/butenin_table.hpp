#pragma once
// The output of dsdsa-butenin: the Butenin solution sampled as a dsdsa table with the
// same first columns as dsdsa-sim (theta_deg, orbit, t_min, pitch_deg, u1_x1_m), so that
// dsdsa-compare compares the two directly; or the solution term by term (--coefficients).
#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/butenin.hpp"

namespace dsdsa::analysis {

struct ButeninRun {
  double theta_end_deg = 360.0;  ///< sample theta0 .. theta0 + this
  double step_deg = 1.0;
  ButeninOptions method;
};

/// Column names of the table.
std::vector<std::string> buteninColumns(const PlanarSlew& p);

/// Writes the '#' metadata lines `meta`, the method, the header and the rows. Throws
/// InputError for a non-positive step or a negative span.
void writeButeninTable(const ButeninSolution& s, const model::State& initial,
                       const ButeninRun& run, const std::vector<std::string>& meta,
                       std::ostream& out);

}  // namespace dsdsa::analysis
