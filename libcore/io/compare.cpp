#include "io/compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "dsdsa/version.hpp"
#include "dsdsa_error.hpp"

namespace dsdsa::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kTheta = "theta_deg";

std::string where(const Table& t) { return t.source + ":" + std::to_string(t.header_line); }

/// "source:LINE" of data row r (0-based), or "source: data row N" for a table not read from text.
std::string rowPlace(const Table& t, std::size_t r) {
  if (r < t.row_lines.size()) return t.source + ":" + std::to_string(t.row_lines[r]);
  return t.source + ": data row " + std::to_string(r + 1);
}

/// The theta_deg column of t; InputError naming the row unless every value is finite (a row
/// without one would be dropped unseen).
std::vector<double> thetaOf(const Table& t) {
  std::vector<double> theta = t.values(kTheta);
  for (std::size_t r = 0; r < theta.size(); ++r)
    if (!std::isfinite(theta[r]))
      throw InputError(rowPlace(t, r) + ": theta_deg: " +
                       (std::isnan(theta[r]) ? "nan or empty" : formatNumber(theta[r])) +
                       ", expected a finite number (every row is placed by its theta_deg)");
  return theta;
}

/// B's theta_deg and columns; theta must be finite and must not decrease.
struct Samples {
  std::vector<double> theta;
  std::vector<std::vector<double>> columns;
};

Samples samplesOf(const Table& t, const std::vector<std::string>& names) {
  const auto theta = thetaOf(t);
  Samples s;
  s.columns.resize(names.size());
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (!s.theta.empty() && theta[r] < s.theta.back())
      throw InputError(t.source + ": theta_deg decreases at data row " + std::to_string(r + 1) +
                       " (" + formatCell(theta[r]) + " after " + formatCell(s.theta.back()) + ")");
    s.theta.push_back(theta[r]);
    for (std::size_t c = 0; c < names.size(); ++c)
      s.columns[c].push_back(t.rows[r][static_cast<std::size_t>(t.column(names[c]))]);
  }
  return s;
}

/// Gnuplot single-quoted string (no escapes inside; a quote is doubled). A control character
/// (a newline would end the string and start gnuplot code) is refused: callers pass escaped
/// text (escapeText) or a checked file name.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char ch : s) {
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f)
      throw std::invalid_argument("gnuplot string with a control character: " + escapeText(s));
    q += (ch == '\'') ? std::string("''") : std::string(1, ch);
  }
  return q + "'";
}

void dataBlock(std::ostream& out, const std::string& name, const Table& t,
               const std::vector<std::string>& columns) {
  const int theta = t.column(kTheta);
  out << '$' << name << " << EOD\n";
  for (const auto& row : t.rows) {
    out << formatCell(row[static_cast<std::size_t>(theta)]);
    for (const auto& c : columns)
      out << '\t' << formatCell(row[static_cast<std::size_t>(t.column(c))]);
    out << '\n';
  }
  out << "EOD\n";
}

}  // namespace

std::vector<std::string> defaultColumns(const Table& a, const Table& b) {
  std::vector<std::string> names;
  for (const auto& c : a.columns)
    if (c != kTheta && c != "orbit" && c != "t_min" && b.column(c) >= 0) names.push_back(c);
  return names;
}

double interpolate(const std::vector<double>& theta_b, const std::vector<double>& value_b,
                   double theta_deg) {
  const auto it = std::lower_bound(theta_b.begin(), theta_b.end(), theta_deg);
  if (it == theta_b.end()) return kNaN;
  const auto i = static_cast<std::size_t>(it - theta_b.begin());
  if (*it == theta_deg) return value_b[i];
  if (i == 0) return kNaN;
  const double t0 = theta_b[i - 1], t1 = theta_b[i];
  return value_b[i - 1] + (value_b[i] - value_b[i - 1]) * (theta_deg - t0) / (t1 - t0);
}

Comparison compareTables(const Table& a, const Table& b, const std::vector<std::string>& columns) {
  if (columns.empty())
    throw InputError(where(a) + ": no columns in common with " + b.source + " to compare");
  const auto theta_a = thetaOf(a);
  b.values(kTheta);  // throws naming B if absent
  for (const auto& c : columns)
    for (const Table* t : {&a, &b})
      if (t->column(c) < 0) throw InputError(where(*t) + ": no column '" + c + "'");
  const Samples sb = samplesOf(b, columns);
  if (sb.theta.empty()) throw InputError(b.source + ": no row has a theta_deg value");

  Comparison cmp;
  cmp.theta_min_deg = sb.theta.front();
  cmp.theta_max_deg = sb.theta.back();
  cmp.columns.resize(columns.size());
  std::vector<double> sum_sq(columns.size(), 0.0);
  for (std::size_t c = 0; c < columns.size(); ++c) cmp.columns[c].column = columns[c];
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    const double theta = theta_a[r];
    if (!(theta >= cmp.theta_min_deg && theta <= cmp.theta_max_deg)) {
      ++cmp.outside_range;
      continue;
    }
    ++cmp.samples;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double va = a.rows[r][static_cast<std::size_t>(a.column(columns[c]))];
      const double vb = interpolate(sb.theta, sb.columns[c], theta);
      if (std::isnan(va) || std::isnan(vb)) continue;
      ColumnDiff& d = cmp.columns[c];
      const double diff = std::abs(vb - va);
      if (d.samples == 0 || diff > d.max_abs_diff) {
        d.max_abs_diff = diff;
        d.theta_at_max_deg = theta;
      }
      d.max_abs_a = std::max(d.max_abs_a, std::abs(va));
      sum_sq[c] += diff * diff;
      ++d.samples;
    }
  }
  if (cmp.samples == 0)
    throw InputError("theta_deg ranges do not overlap: " + b.source + " covers [" +
                     formatCell(cmp.theta_min_deg) + ", " + formatCell(cmp.theta_max_deg) +
                     "], no sample of " + a.source + " lies inside");
  for (std::size_t c = 0; c < columns.size(); ++c) {
    ColumnDiff& d = cmp.columns[c];
    if (d.samples == 0) {
      d.max_abs_diff = d.rms_diff = d.theta_at_max_deg = d.max_abs_a = d.rel_err = kNaN;
      continue;
    }
    d.rms_diff = std::sqrt(sum_sq[c] / static_cast<double>(d.samples));
    d.rel_err = d.max_abs_a > 0.0 ? d.max_abs_diff / d.max_abs_a : kNaN;
  }
  return cmp;
}

std::vector<std::string> failingColumns(const Comparison& c, double tol) {
  std::vector<std::string> names;
  for (const auto& d : c.columns)
    if (d.samples == 0 || d.max_abs_diff > tol) names.push_back(d.column);
  return names;
}

void writeComparison(std::ostream& out, const Comparison& c, const Table& a, const Table& b,
                     std::optional<double> tol) {
  std::ostringstream samples;
  samples << "samples: " << c.samples << " compared, " << c.outside_range
          << " of A outside B's theta_deg range [" << formatCell(c.theta_min_deg) << ", "
          << formatCell(c.theta_max_deg) << "]";
  TableWriter w(out,
                {std::string("dsdsa-compare ") + kVersion, "A: " + escapeText(a.source),
                 "B: " + escapeText(b.source), samples.str(),
                 "tolerance: " + (tol ? formatCell(*tol) : std::string("none"))},
                {"column", "max_abs_diff", "rms_diff", "theta_at_max_deg", "max_abs_A", "rel_err"});
  for (const auto& d : c.columns)
    w.labelledRow(d.column,
                  {d.max_abs_diff, d.rms_diff, d.theta_at_max_deg, d.max_abs_a, d.rel_err});
  for (const auto& d : c.columns)
    if (d.samples == 0) w.comment("nothing compared in " + d.column + " (NaN on either side)");
  if (tol) {
    std::string failing;
    for (const auto& name : failingColumns(c, *tol))
      failing += (failing.empty() ? "" : ", ") + name;
    w.comment(failing.empty() ? "within tolerance" : "exceeds tolerance: " + failing);
  }
}

std::string gnuplotScript(const Comparison& c, const Table& a, const Table& b,
                          const std::string& terminal, const std::string& output_path) {
  std::vector<std::string> names;
  for (const auto& d : c.columns)
    if (d.samples > 0) names.push_back(d.column);
  if (names.empty()) throw std::runtime_error("nothing to plot: no column has compared values");
  const std::size_t n = names.size();
  std::ostringstream s;
  s << "set terminal " << terminal << " noenhanced size 900," << 80 + 260 * n << "\n"
    << "set output " << quoted(output_path) << "\n"
    << "set datafile separator \"\\t\"\n";
  dataBlock(s, "A", a, names);
  dataBlock(s, "B", b, names);
  s << "set multiplot layout " << n << ",1 title "
    << quoted("A: " + escapeText(a.source) + " (lines)   B: " + escapeText(b.source) + " (points)")
    << "\n"
    << "set grid\nset xlabel 'theta_deg'\n";
  for (std::size_t i = 0; i < n; ++i)
    s << "set ylabel " << quoted(names[i]) << "\n"
      << "plot $A using 1:" << i + 2 << " with lines lw 2 title 'A', $B using 1:" << i + 2
      << " with points pt 7 ps 0.6 title 'B'\n";
  s << "unset multiplot\nunset output\n";
  return s.str();
}

}  // namespace dsdsa::io
