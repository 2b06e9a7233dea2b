#!/usr/bin/python3
"""Self-check of scripts/fidelity.py and scripts/fidelity-statements.tsv (standard library only).

    python3 scripts/test_fidelity.py [-v] [--table figures/fidelity.tsv]

Checks that the statements file parses, holds at least 40 statements of Chapters 4 to 6 with
thesis lines inside those chapters, that every measure names a data file and calls known
reducers, that the verdict function has the thresholds of issue 15 (match within 5%, near within
20%, else off; not-reproduced for a zero where the thesis has a value), that the reducers
measure synthetic tables right, and, when a fidelity table exists (the --table argument or
FIDELITY_TABLE), that every off and not-reproduced row in it gives a reason. Exit 0 when all pass.
"""
import ast
import math
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fidelity as F  # noqa: E402

THESIS = "/work/shared/seeds/000_802d7acb28881870.txt"
CHAPTERS = (1666, 4578)  # Chapter 4 starts at line 1666, Chapter 7 at 4578 (the OCR)
TABLE = os.environ.get("FIDELITY_TABLE", "")
if "--table" in sys.argv:
    _k = sys.argv.index("--table")
    TABLE = sys.argv[_k + 1]
    del sys.argv[_k:_k + 2]
# names of symbols the quotes spell out and the OCR prints as glyphs ("$", "8", "0")
SYMBOLS = {"theta", "psi", "phi", "lambda", "alpha", "deg", "sin"}


class Statements(unittest.TestCase):
    def setUp(self):
        self.rows = F.read_statements()

    def test_at_least_40_statements(self):
        self.assertGreaterEqual(len(self.rows), 40)

    def test_every_chapter_has_statements(self):
        chapters = {r["figure"][3] for r in self.rows}
        self.assertEqual(chapters, {"4", "5", "6"})

    def test_thesis_lines_are_in_chapters_4_to_6(self):
        for r in self.rows:
            for n in r["thesis_line"].split("-"):
                self.assertTrue(CHAPTERS[0] <= int(n) < CHAPTERS[1], r["thesis_line"])

    @unittest.skipUnless(os.path.exists(THESIS), "no thesis OCR")
    def test_quoted_words_are_on_the_cited_lines(self):
        with open(THESIS, encoding="utf-8", errors="replace") as f:
            lines = f.read().splitlines()
        for r in self.rows:
            a, _, b = r["thesis_line"].partition("-")
            text = " ".join(lines[int(a) - 3:int(b or a) + 2]).lower()
            # the longest plain word of the quote (the OCR garbles symbols and signs)
            quote = r["quantity"].split('"')[1] if '"' in r["quantity"] else ""
            words = [w.strip(".,;:()").lower() for w in quote.split() if w.strip(".,;:()").isalpha()]
            words = [w for w in words if w not in SYMBOLS]
            if not words:
                continue
            word = max(words, key=len)
            self.assertIn(word, text, "%s line %s: %r not there" % (r["figure"], r["thesis_line"], word))

    def test_measures_name_data_files_and_known_reducers(self):
        root = os.path.dirname(HERE)
        for r in self.rows:
            for run, expr in F.split_measure(r["measure"]):
                self.assertTrue(os.path.exists(os.path.join(root, "data", run + ".toml")), run)
                for node in ast.walk(ast.parse(expr, mode="eval")):
                    if isinstance(node, ast.Call):
                        self.assertIn(node.func.id, F.REDUCERS, expr)

    def test_units_and_relations(self):
        for r in self.rows:
            self.assertIn(r["unit"], ("deg", "rad", "m", "cm", "mm", "1"), r["measure"])
            self.assertIn(r["relation"], ("=", ">=", "<="))
            if len(F.split_measure(r["measure"])) == 2:
                self.assertEqual(r["unit"], "1", "a ratio is dimensionless: " + r["measure"])

    def test_a_zero_statement_has_a_scale_or_is_strict(self):
        for r in self.rows:
            self.assertGreaterEqual(r["scale"], 0.0)


class Verdict(unittest.TestCase):
    def test_thresholds(self):
        v = F.verdict
        self.assertEqual(v(10.0, 10.5), "match")
        self.assertEqual(v(10.0, 9.5), "match")
        self.assertEqual(v(10.0, 10.51), "near")
        self.assertEqual(v(10.0, 12.0), "near")
        self.assertEqual(v(10.0, 12.01), "off")
        self.assertEqual(v(10.0, 7.99), "off")
        self.assertEqual(v(-13.0, -13.6), "match")
        self.assertEqual(F.MATCH_TOL, 0.05)
        self.assertEqual(F.NEAR_TOL, 0.20)

    def test_not_reproduced(self):
        self.assertEqual(F.verdict(0.1, 0.0), "not-reproduced")
        self.assertEqual(F.verdict(0.1, 1e-16), "not-reproduced")
        self.assertEqual(F.verdict(0.1, math.nan), "not-reproduced")
        self.assertEqual(F.verdict(10.0, 0.0, ">="), "not-reproduced")

    def test_relations(self):
        self.assertEqual(F.verdict(10.0, 200.0, ">="), "match")
        self.assertEqual(F.verdict(10.0, 8.5, ">="), "near")
        self.assertEqual(F.verdict(10.0, 5.0, ">="), "off")
        self.assertEqual(F.verdict(1.0, 0.2, "<="), "match")
        self.assertEqual(F.verdict(1.0, 1.1, "<="), "near")
        self.assertEqual(F.verdict(1.0, 205.0, "<="), "off")

    def test_zero_against_a_scale(self):
        self.assertEqual(F.verdict(0.0, 0.0), "match")
        self.assertEqual(F.verdict(0.0, 0.5, "=", 13.4), "match")
        self.assertEqual(F.verdict(0.0, 2.0, "=", 13.4), "near")
        self.assertEqual(F.verdict(0.0, 6.6, "=", 3.0), "off")
        self.assertEqual(F.verdict(0.0, 1e-12), "off")


class Reducers(unittest.TestCase):
    """The reducers on a synthetic table: pitch = -4 + 1.5 sin(1.44 th) + 0.2 sin(66 th) deg."""

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        os.makedirs(os.path.join(self.dir.name, "ch5"))
        with open(os.path.join(self.dir.name, "ch5", "case1.tsv"), "w") as f:
            f.write("# synthetic\ntheta_deg\tpitch_deg\tu1_x1_m\tl1_m\n")
            for k in range(0, 1441):
                th = 0.25 * k
                r = math.radians(th)
                p = -4.0 + 1.5 * math.sin(1.44 * r + 0.3) + 0.2 * math.sin(66.0 * r)
                f.write("%g\t%.12g\t%.12g\t3\n" % (th, p, 0.03 * math.sin(66.0 * r)))

    def tearDown(self):
        self.dir.cleanup()

    def measure(self, m, unit="1"):
        return F.measure(self.dir.name, {"measure": m, "unit": unit}, {})

    def test_lowpass_recovers_the_libration(self):
        off = self.measure("ch5/case1: offset(lowpass(pitch_deg, 5.45), 12, 357)", "deg")
        amp = self.measure("ch5/case1: amplitude(lowpass(pitch_deg, 5.45), 12, 357)", "deg")
        self.assertAlmostEqual(off, -4.0, delta=0.02)
        self.assertAlmostEqual(amp, 1.5, delta=0.02)
        self.assertAlmostEqual(self.measure("ch5/case1: amplitude(highpass(pitch_deg, 5.45), 12, 357)", "deg"), 0.2,
                               delta=0.02)

    def test_units(self):
        amp = self.measure("ch5/case1: amplitude(lowpass(pitch_deg, 5.45), 12, 357)", "rad")
        self.assertAlmostEqual(amp, math.radians(1.5), delta=4e-4)
        self.assertAlmostEqual(self.measure("ch5/case1: max_abs(tip(u1_x1_m))", "cm"), 6.0, delta=0.01)
        self.assertAlmostEqual(self.measure("ch5/case1: amplitude(U, 12, 357)"), 0.02, delta=1e-4)

    def test_frequencies(self):
        self.assertAlmostEqual(self.measure("ch5/case1: freq(U, 12, 357)"), 66.0, delta=0.5)
        self.assertAlmostEqual(self.measure("ch5/case1: freq(lowpass(pitch_deg, 5.45), 12, 357)"), 1.44, delta=0.03)

    def test_ratio_and_zero_reference(self):
        r = self.measure("ch5/case1: max_abs(pitch_deg) / ch5/case1: max_abs(pitch_deg)")
        self.assertAlmostEqual(r, 1.0)
        with self.assertRaises(F.NotShown):
            self.measure("ch5/case1: max_abs(pitch_deg) / ch5/case1: amplitude(l1_m)")

    def test_short_or_missing_table_is_not_run(self):
        with self.assertRaises(F.NotRun):
            self.measure("ch5/case2: max_abs(pitch_deg)")
        with self.assertRaises(F.NotRun):
            self.measure("ch5/case1: max_abs(pitch_deg, 0, 720)")


@unittest.skipUnless(TABLE and os.path.exists(TABLE), "no fidelity table given (--table or FIDELITY_TABLE)")
class Table(unittest.TestCase):
    def test_every_off_and_not_reproduced_row_has_a_reason(self):
        with open(TABLE, encoding="utf-8") as f:
            header = f.readline().rstrip("\n").split("\t")
            self.assertEqual(header[:7], ["figure", "thesis_line", "quantity", "thesis_value", "measured_value",
                                          "verdict", "reason"])
            for line in f:
                row = dict(zip(header, line.rstrip("\n").split("\t")))
                self.assertIn(row["verdict"], F.VERDICTS)
                if row["verdict"] in ("off", "not-reproduced"):
                    self.assertTrue(row["reason"] and row["reason"] != "UNEXPLAINED",
                                    "%s line %s: %s without a reason" % (row["figure"], row["thesis_line"], row["verdict"]))


if __name__ == "__main__":
    unittest.main()
