#include "io/table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "dsdsa_error.hpp"
#include "io/input_file.hpp"
#include "number_text.hpp"

namespace dsdsa::io {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \r") - first + 1);
}

std::vector<std::string_view> splitTabs(std::string_view line) {
  std::vector<std::string_view> cells;
  for (std::size_t start = 0;;) {
    const auto tab = line.find('\t', start);
    cells.push_back(trim(line.substr(start, tab - start)));
    if (tab == std::string_view::npos) return cells;
    start = tab + 1;
  }
}

/// The cell as a number: NaN for an empty cell, nullopt if it is not a number.
std::optional<double> parseCell(std::string_view cell) {
  if (cell.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (cell.front() == '+') cell.remove_prefix(1);  // from_chars refuses a leading '+'
  double value = 0.0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec == std::errc::result_out_of_range) return std::nullopt;
  if (ec != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw InputError(source + ":" + std::to_string(line) + ": " + what);
}

/// std::getline, but a line stops growing one byte past kMaxTableLineBytes (the rest of it is
/// left unread): a huge file without a newline is refused, not held in memory.
bool readLine(std::istream& in, std::string& line) {
  line.clear();
  std::streambuf& buf = *in.rdbuf();
  for (;;) {
    const int c = buf.sbumpc();
    if (c == std::char_traits<char>::eof()) return !line.empty();
    if (c == '\n') return true;
    line.push_back(static_cast<char>(c));
    if (line.size() > kMaxTableLineBytes) return true;
  }
}

void checkNoNewline(const std::string& s) {
  if (s.find_first_of("\n\r") != std::string::npos)
    throw std::invalid_argument("table line contains a newline: " + s);
}

}  // namespace

int Table::column(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> Table::values(std::string_view name) const {
  const int c = column(name);
  if (c < 0) fail(source, header_line, "no column '" + std::string(name) + "'");
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(r[static_cast<std::size_t>(c)]);
  return v;
}

Table readTable(std::istream& in, const std::string& source_name) {
  Table t;
  t.source = source_name;
  std::string line;
  int n = 0;
  while (readLine(in, line)) {
    ++n;
    if (line.size() > kMaxTableLineBytes)
      fail(source_name, n, "a line longer than 1 MiB (not a table?)");
    const std::string_view text = trim(line);
    if (text.empty()) continue;
    if (text.front() == '#') {
      std::string_view m = text.substr(1);
      if (!m.empty() && m.front() == ' ') m.remove_prefix(1);
      t.meta.emplace_back(m);
      continue;
    }
    const auto cells = splitTabs(text);
    if (t.header_line == 0) {
      bool all_numeric = true;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].empty()) fail(source_name, n, "empty name of column " + std::to_string(i + 1));
        const std::string name(cells[i]);
        for (const auto& c : t.columns)
          if (c == name) fail(source_name, n, "duplicate column '" + name + "'");
        t.columns.push_back(name);
        all_numeric = all_numeric && parseCell(cells[i]).has_value();
      }
      if (all_numeric) fail(source_name, n, "missing header: first non-'#' line is numeric");
      t.header_line = n;
      continue;
    }
    if (cells.size() != t.columns.size())
      fail(source_name, n,
           std::to_string(cells.size()) + " cells, header (line " + std::to_string(t.header_line) +
               ") has " + std::to_string(t.columns.size()) + " columns");
    std::vector<double> row;
    row.reserve(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const auto value = parseCell(cells[i]);
      if (!value)
        fail(source_name, n,
             "column '" + t.columns[i] + "': '" + std::string(cells[i]) + "' is not a number");
      row.push_back(*value);
    }
    if (t.rows.size() == kMaxTableRows)
      fail(source_name, n, "more than " + std::to_string(kMaxTableRows) + " rows");
    t.rows.push_back(std::move(row));
    t.row_lines.push_back(n);
  }
  if (in.bad()) fail(source_name, n, "read error");
  const int end_line = std::max(n, 1);
  if (t.header_line == 0) fail(source_name, end_line, "missing header line (no non-'#' line)");
  if (t.rows.empty()) fail(source_name, end_line, "table has a header but no rows");
  return t;
}

Table readTableFile(const std::string& path) {
  InputFile file(path, kMaxTableBytes, "a table");
  return readTable(file.stream(), path == "-" ? "<stdin>" : path);
}

std::string formatCell(double value) {
  return std::isnan(value) ? std::string() : numberText(value);
}

std::string formatNumber(double value) { return numberText(value); }

std::string escapeText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\\':
        out += "\\\\";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          static const char* const kHex = "0123456789abcdef";
          out += "\\x";
          out += kHex[c >> 4];
          out += kHex[c & 15];
        } else {
          out += ch;
        }
    }
  }
  return out;
}

TableWriter::TableWriter(std::ostream& out, const std::vector<std::string>& meta,
                         const std::vector<std::string>& columns)
    : out_(out), n_columns_(columns.size()) {
  if (columns.empty()) throw std::invalid_argument("TableWriter: no columns");
  for (const auto& m : meta) comment(m);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const auto& c = columns[i];
    if (c.empty() || c.find_first_of("\t\n\r#") != std::string::npos)
      throw std::invalid_argument("TableWriter: bad column name '" + c + "'");
    out_ << (i ? "\t" : "") << c;
  }
  out_ << '\n';
}

void TableWriter::row(const std::vector<double>& values) {
  if (values.size() != n_columns_)
    throw std::invalid_argument("TableWriter::row: " + std::to_string(values.size()) +
                                " values for " + std::to_string(n_columns_) + " columns");
  for (std::size_t i = 0; i < values.size(); ++i) out_ << (i ? "\t" : "") << formatCell(values[i]);
  out_ << '\n';
}

void TableWriter::labelledRow(const std::string& label, const std::vector<double>& values) {
  if (values.size() + 1 != n_columns_)
    throw std::invalid_argument("TableWriter::labelledRow: " + std::to_string(values.size()) +
                                " values + label for " + std::to_string(n_columns_) + " columns");
  if (label.empty() || label.find_first_of("\t\n\r#") != std::string::npos)
    throw std::invalid_argument("TableWriter::labelledRow: bad label '" + label + "'");
  out_ << label;
  for (double v : values) out_ << '\t' << formatCell(v);
  out_ << '\n';
}

void TableWriter::textRow(const std::vector<std::string>& cells) {
  if (cells.size() != n_columns_)
    throw std::invalid_argument("TableWriter::textRow: " + std::to_string(cells.size()) +
                                " cells for " + std::to_string(n_columns_) + " columns");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].find_first_of("\t\n\r") != std::string::npos)
      throw std::invalid_argument("TableWriter::textRow: bad cell '" + cells[i] + "'");
    out_ << (i ? "\t" : "") << cells[i];
  }
  out_ << '\n';
}

void TableWriter::comment(const std::string& line) {
  checkNoNewline(line);
  out_ << (line.empty() ? "#" : "# " + line) << '\n';
}

}  // namespace dsdsa::io
