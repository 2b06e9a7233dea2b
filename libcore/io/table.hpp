#pragma once
#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace dsdsa::io {

/// A dsdsa text table: '#' metadata lines, one tab-separated header line of column
/// names (units in the names), numeric rows; an empty cell is "no value" (NaN).
struct Table {
  std::vector<std::string> meta;  ///< '#' lines in file order, without the leading "# "
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  ///< NaN for empty cells
  std::string source;                     ///< name used in error messages
  int header_line = 0;                    ///< 1-based line of the header in `source`
  std::vector<int> row_lines;             ///< 1-based line of each row (readTable)

  /// Index of the column, -1 if absent.
  int column(std::string_view name) const;
  /// All values of the column; throws InputError "source:header_line: ..." if absent.
  std::vector<double> values(std::string_view name) const;
};

/// The longest line a table may have: 1 MiB (tens of thousands of cells).
inline constexpr std::size_t kMaxTableLineBytes = std::size_t{1} << 20;
/// The most rows a table may have (as many as a run may write, run::kMaxRows).
inline constexpr std::size_t kMaxTableRows = 10'000'000;

/// Reads a table. Blank lines are ignored (so a NaN row of a one-column table is lost); '#' lines
/// may come anywhere. Throws InputError "source_name:LINE: what" for a missing header, a duplicate
/// or empty column name, a row with the wrong number of cells, a non-numeric cell, a line over
/// kMaxTableLineBytes, more than kMaxTableRows rows and a table without rows.
Table readTable(std::istream& in, const std::string& source_name);

/// Reads the file at `path`, or standard input (named "<stdin>") if `path` is "-", at most
/// io::kMaxTableBytes (io/input_file.hpp). Throws InputError if the file cannot be opened or read,
/// is not a file or a pipe, or is larger.
Table readTableFile(const std::string& path);

/// A number as tables write it: 12 significant digits (printf's %.12g), empty for NaN. The one
/// number format of the tools' cells, metadata lines and messages.
std::string formatCell(double value);

/// formatCell for text (metadata lines, messages): "nan", "inf", "-inf" instead of an empty cell.
std::string formatNumber(double value);

/// The text with every control character escaped (\n, \r, \t, \\ for a backslash, \xNN for
/// NUL and the others): what a '#' line or a one-line message may print of a user string.
std::string escapeText(std::string_view text);

/// Writes a table: the constructor writes the meta lines and the header.
/// Misuse (a row of the wrong size, a newline in a line) throws std::invalid_argument.
class TableWriter {
 public:
  TableWriter(std::ostream& out, const std::vector<std::string>& meta,
              const std::vector<std::string>& columns);
  void row(const std::vector<double>& values);  ///< NaN -> empty cell
  /// A row whose first cell is text (e.g. a column name in a summary table).
  void labelledRow(const std::string& label, const std::vector<double>& values);
  /// A row of text cells (e.g. verdicts): no tab or newline in a cell.
  void textRow(const std::vector<std::string>& cells);
  void comment(const std::string& line);  ///< a '#' line, e.g. "stopped: ..."

 private:
  std::ostream& out_;
  std::size_t n_columns_;
};

}  // namespace dsdsa::io
