#include "io/table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "dsdsa_error.hpp"

namespace dsdsa::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// 12 significant digits are written, so a round trip is exact to ~5e-12 relative.
constexpr double kRoundTripRel = 1e-11;

Table parse(const std::string& text) {
  std::istringstream in(text);
  return readTable(in, "t.tsv");
}

/// The InputError message of parsing `text`, or "" if it parsed.
std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Table, RoundTripWriterToReader) {
  const std::vector<std::vector<double>> rows = {
      {0.0, std::numbers::pi, -1.5e-7}, {0.5, kNaN, 123456.789}, {1.0, -2.0 / 3.0, kNaN}};
  std::ostringstream out;
  TableWriter w(out, {"dsdsa-sim 0.1.0", "input: case1.toml sha256 abc"},
                {"theta_deg", "pitch_deg", "u1_x1_m"});
  for (const auto& r : rows) w.row(r);
  w.comment("stopped: end of run");

  const Table t = parse(out.str());
  EXPECT_EQ(t.meta, (std::vector<std::string>{"dsdsa-sim 0.1.0", "input: case1.toml sha256 abc",
                                              "stopped: end of run"}));
  EXPECT_EQ(t.columns, (std::vector<std::string>{"theta_deg", "pitch_deg", "u1_x1_m"}));
  EXPECT_EQ(t.header_line, 3);
  ASSERT_EQ(t.rows.size(), rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < 3; ++c) {
      if (std::isnan(rows[r][c])) {
        EXPECT_TRUE(std::isnan(t.rows[r][c])) << r << "," << c;
      } else {
        EXPECT_NEAR(t.rows[r][c], rows[r][c], kRoundTripRel * std::abs(rows[r][c]))
            << r << "," << c;
      }
    }
}

TEST(Table, WriterFormat) {
  std::ostringstream out;
  TableWriter w(out, {"m"}, {"a", "b"});
  w.row({0.125, kNaN});
  w.row({kNaN, 1.0 / 3.0});
  w.comment("");
  EXPECT_EQ(out.str(), "# m\na\tb\n0.125\t\n\t0.333333333333\n#\n");
  EXPECT_THROW(w.row({1.0}), std::invalid_argument);
  EXPECT_THROW(w.comment("two\nlines"), std::invalid_argument);
}

TEST(Table, NaNCellsAndTrailingComments) {
  const Table t = parse("# x\ntheta_deg\ta\tb\n1\t\t3\n2\t 4 \t\n# stopped: limit\n\n# tail\n");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_TRUE(std::isnan(t.rows[0][1]));
  EXPECT_EQ(t.rows[0][2], 3.0);
  EXPECT_EQ(t.rows[1][1], 4.0);
  EXPECT_TRUE(std::isnan(t.rows[1][2]));
  EXPECT_EQ(t.meta, (std::vector<std::string>{"x", "stopped: limit", "tail"}));
}

TEST(Table, ColumnLookup) {
  const Table t = parse("theta_deg\tpitch_deg\n0\t1\n10\t-2\n");
  EXPECT_EQ(t.column("pitch_deg"), 1);
  EXPECT_EQ(t.column("roll_deg"), -1);
  EXPECT_EQ(t.values("pitch_deg"), (std::vector<double>{1.0, -2.0}));
  try {
    t.values("roll_deg");
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.tsv:1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("roll_deg"), std::string::npos) << e.what();
  }
}

TEST(Table, WindowsLineEndings) {
  const Table t = parse("# m\r\na\tb\r\n1\t2\r\n");
  EXPECT_EQ(t.columns, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(t.rows[0], (std::vector<double>{1.0, 2.0}));
}

TEST(Table, RefusesMissingHeader) {
  EXPECT_NE(errorOf("# a\n# b\n").find("t.tsv:2: missing header"), std::string::npos);
  EXPECT_NE(errorOf("").find("t.tsv:1: missing header"), std::string::npos);
  // Rows without a header: the first non-'#' line is numeric.
  EXPECT_NE(errorOf("# a\n1\t2\n3\t4\n").find("t.tsv:2: missing header"), std::string::npos);
}

TEST(Table, RefusesWrongCellCount) {
  const std::string e = errorOf("a\tb\tc\n1\t2\t3\n4\t5\n");
  EXPECT_NE(e.find("t.tsv:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("2 cells"), std::string::npos) << e;
  EXPECT_NE(errorOf("a\tb\n1\t2\t3\n").find("t.tsv:2:"), std::string::npos);
}

TEST(Table, RefusesNonNumericCell) {
  const std::string e = errorOf("# m\ntheta_deg\tpitch_deg\n0\t1\n1\t1.2.3\n");
  EXPECT_NE(e.find("t.tsv:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("pitch_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("1.2.3"), std::string::npos) << e;
  EXPECT_NE(errorOf("a\n1e999\n").find("t.tsv:2:"), std::string::npos);  // out of range
}

TEST(Table, RefusesEmptyTable) {
  EXPECT_NE(errorOf("# m\na\tb\n# stopped\n").find("t.tsv:3: table has a header but no rows"),
            std::string::npos);
}

TEST(Table, RefusesBadColumnNames) {
  EXPECT_NE(errorOf("a\ta\n1\t2\n").find("t.tsv:1: duplicate column 'a'"), std::string::npos);
  EXPECT_NE(errorOf("a\t\tb\n1\t2\t3\n").find("t.tsv:1: empty name"), std::string::npos);
}

TEST(Table, AcceptsSignsAndExponents) {
  const Table t = parse("a\tb\tc\n+1.5\t-2e-3\t1E2\n");
  EXPECT_EQ(t.rows[0], (std::vector<double>{1.5, -2e-3, 100.0}));
}

TEST(Table, FileReading) {
  EXPECT_THROW(readTableFile("/nonexistent/dir/t.tsv"), InputError);
  EXPECT_THROW(readTableFile("/"), InputError);
}

// The one number format: cells (empty for NaN) and text (nan, inf) as printf's %.12g.
TEST(Table, OneNumberFormat) {
  EXPECT_EQ(formatCell(0.1 + 0.2), "0.3");
  EXPECT_EQ(formatCell(1e-10), "1e-10");
  EXPECT_EQ(formatCell(1e308), "1e+308");
  EXPECT_EQ(formatCell(std::nan("")), "");
  EXPECT_EQ(formatNumber(std::nan("")), "nan");
  EXPECT_EQ(formatNumber(-HUGE_VAL), "-inf");
  EXPECT_EQ(formatNumber(123456789.0123456), "123456789.012");
  // Issue 32: the control columns printed -0; zero has one spelling in every table.
  EXPECT_EQ(formatCell(-0.0), "0");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatCell(-1e-300), "-1e-300");
}

// What a '#' line may print of a user string: one line, control characters visible.
TEST(Table, EscapeText) {
  EXPECT_EQ(escapeText("plain text: 1 m"), "plain text: 1 m");
  EXPECT_EQ(escapeText(std::string("a\nb\rc\td\\e\0f\x7f", 12)), "a\\nb\\rc\\td\\\\e\\x00f\\x7f");
  EXPECT_EQ(escapeText("\x01"), "\\x01");
}

TEST(Table, TextRows) {
  std::ostringstream out;
  TableWriter w(out, {}, {"index", "verdict"});
  w.textRow({"1", "stable"});
  EXPECT_EQ(out.str(), "index\tverdict\n1\tstable\n");
  EXPECT_THROW(w.textRow({"1"}), std::invalid_argument);
  EXPECT_THROW(w.textRow({"1", "a\tb"}), std::invalid_argument);
}

}  // namespace
}  // namespace dsdsa::io
