#pragma once
// The output of dsdsa-butenin: the Butenin solution sampled as a dsdsa table with the
// same first columns as dsdsa-sim (theta_deg, orbit, t_min, pitch_deg, u1_x1_m), so that
// dsdsa-compare compares the two directly; or the solution term by term (--coefficients).
#include <iosfwd>
#include <string>
#include <vector>

#include "analysis/butenin.hpp"
#include "io/spacecraft_file.hpp"

namespace dsdsa::run {

struct ButeninRun {
  double theta_end_deg = 360.0;  ///< sample theta0 .. theta0 + this
  double step_deg = 1.0;
  analysis::ButeninOptions method;
};

/// Column names of the table.
std::vector<std::string> buteninColumns(const analysis::PlanarSlew& p);

/// The '#' lines: run::metadataHeader and the options.
std::vector<std::string> buteninMetadata(const io::SpacecraftFile& f, const ButeninRun& run,
                                         bool coefficients, const std::vector<std::string>& sets);

/// Writes the '#' metadata lines `meta`, the method, the header and the rows. Throws
/// InputError (run::checkRunSettings) for a bad span or step, before writing anything.
void writeButeninTable(const analysis::ButeninSolution& s, const model::State& initial,
                       const ButeninRun& run, const std::vector<std::string>& meta,
                       std::ostream& out);

/// The solution term by term as the thesis writes it (Figure 5-2 ff.): per phase, psi and
/// U = 2 u1_x1 / l (the thesis' printed U) and the standard form's constants. Fixed-point
/// numbers of 3 to 6 decimals: text for a reader, not a table (run/butenin_coefficients.cpp).
std::string describeSolution(const analysis::ButeninSolution& s);

}  // namespace dsdsa::run
