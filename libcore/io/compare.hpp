#pragma once
#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "io/table.hpp"

namespace dsdsa::io {

/// Differences B - A of one column over the compared samples (NaN on either side skipped).
struct ColumnDiff {
  std::string column;
  double max_abs_diff = 0.0;      ///< NaN if nothing was compared
  double rms_diff = 0.0;          ///< NaN if nothing was compared
  double theta_at_max_deg = 0.0;  ///< A's theta_deg of the first maximum
  double max_abs_a = 0.0;         ///< max |A| over the compared samples
  double rel_err = 0.0;           ///< max_abs_diff / max_abs_a, NaN if max_abs_a == 0
  std::size_t samples = 0;        ///< cells compared in this column
};

struct Comparison {
  std::vector<ColumnDiff> columns;
  std::size_t samples = 0;        ///< rows of A inside B's theta_deg range
  std::size_t outside_range = 0;  ///< rows of A outside it
  double theta_min_deg = 0.0;     ///< B's theta_deg range
  double theta_max_deg = 0.0;
};

/// Columns present in both tables except theta_deg, orbit and t_min, in A's order.
std::vector<std::string> defaultColumns(const Table& a, const Table& b);

/// Value of the B column at `theta_deg` by linear interpolation over B's (non-decreasing)
/// theta samples; NaN outside their range or if a bracketing value is NaN.
double interpolate(const std::vector<double>& theta_b, const std::vector<double>& value_b,
                   double theta_deg);

/// Aligns B onto A's theta_deg samples and compares the columns. Throws InputError
/// naming the file and header line for a missing column, naming the row's line for a
/// theta_deg that is not finite (in A or B) and for a B theta_deg that decreases, and for a
/// theta range without overlap or no columns to compare.
Comparison compareTables(const Table& a, const Table& b, const std::vector<std::string>& columns);

/// Columns whose max_abs_diff exceeds tol, or where nothing could be compared.
std::vector<std::string> failingColumns(const Comparison& c, double tol);

/// The comparison as a dsdsa table (column, max_abs_diff, rms_diff, theta_at_max_deg,
/// max_abs_A, rel_err) with '#' lines naming the inputs, samples and tolerance.
void writeComparison(std::ostream& out, const Comparison& c, const Table& a, const Table& b,
                     std::optional<double> tol);

/// A gnuplot script drawing one panel per column with compared values against theta_deg: A as
/// lines, B as points, rendered by `terminal` (e.g. "pngcairo") into `output_path`. Throws
/// std::runtime_error if no column has compared values.
std::string gnuplotScript(const Comparison& c, const Table& a, const Table& b,
                          const std::string& terminal, const std::string& output_path);

}  // namespace dsdsa::io
