#!/usr/bin/python3
"""The fidelity table: every quantitative statement of the thesis' Chapters 4-6 held to a run.

    scripts/fidelity.py [--runs out/runs] [--out figures/fidelity.tsv] [--statements FILE]

reads scripts/fidelity-statements.tsv (one statement a line: the figure, the thesis line, the
quantity as the thesis states it, its value, unit and relation, and how to measure it from which
run's table), measures each from the tables under RUNS (RUN.tsv as scripts/reproduce.py writes
them), and writes OUT with the columns

    figure thesis_line quantity thesis_value measured_value verdict reason unit relation measure

Verdicts (verdict()): `match` when the measured value is within 5% of the thesis' value, `near`
within 20%, else `off`; `not-reproduced` when the run does not show the phenomenon at all (the
thesis gives a nonzero value and the run exactly zero, or a ratio's reference is zero; a value
under ZERO, round-off, counts as zero);
`not-run` when the table is missing or shorter than the statement's window (a quick set). The
distance is |measured - thesis| / max(|thesis|, scale): `scale` (a column of the statements) is
the size a zero is judged against ("roll and yaw unexcited" against the pitch amplitude). For a
relation `>=` (`<=`) only a shortfall (excess) counts. The reason of an off or not-reproduced row
comes from the statements file; a row without one is written with reason "UNEXPLAINED" (and
scripts/test_fidelity.py fails on it).

A measure is `RUN: EXPR` or `RUN: EXPR / RUN2: EXPR2` (a ratio of two runs). EXPR calls the
reducers of REDUCERS on the run's columns by name (`pitch_deg`, `u1_x1_m`, ...) and on the
derived series `U` (the thesis' U = 2 u1_x1 / l1 of Chapter 5, issue 15), with windows in
degrees of true anomaly. A value keeps its column's unit and is converted to the statement's
(deg <-> rad, m -> cm or mm). Standard library only.
"""
import argparse
import ast
import math
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STATEMENTS = os.path.join(ROOT, "scripts", "fidelity-statements.tsv")
STATEMENT_COLUMNS = ["figure", "thesis_line", "quantity", "thesis_value", "unit", "relation", "scale",
                     "measure", "reason"]
OUT_COLUMNS = ["figure", "thesis_line", "quantity", "thesis_value", "measured_value", "verdict", "reason",
               "unit", "relation", "measure"]
MATCH_TOL = 0.05  # match: within 5% (issue 15)
NEAR_TOL = 0.20  # near: within 20%
VERDICTS = ("match", "near", "off", "not-reproduced", "not-run")


# ---------------------------------------------------------------- the verdict
def verdict(thesis, measured, relation="=", scale=0.0):
    """match / near / off / not-reproduced for one measured value (module docstring)."""
    if measured is None or (isinstance(measured, float) and math.isnan(measured)):
        return "not-reproduced"
    ref = max(abs(thesis), abs(scale))
    if thesis != 0.0 and abs(measured) <= 1e-9 * ref and relation in ("=", ">="):
        return "not-reproduced"
    if ref == 0.0:
        d = 0.0 if measured == thesis else math.inf
    elif relation == ">=":
        d = max(0.0, thesis - measured) / ref
    elif relation == "<=":
        d = max(0.0, measured - thesis) / ref
    else:
        d = abs(measured - thesis) / ref
    if d <= MATCH_TOL:
        return "match"
    if d <= NEAR_TOL:
        return "near"
    return "off"


# ---------------------------------------------------------------- tables and series
class NotRun(Exception):
    """The table is missing or does not cover the statement's window."""


class NotShown(Exception):
    """The run does not show the phenomenon (a ratio's reference is zero)."""


class Series:
    def __init__(self, theta, values, unit):
        self.theta, self.values, self.unit = theta, values, unit


class Value:
    def __init__(self, x, unit):
        self.x, self.unit = float(x), unit


def read_table(path):
    meta, header, rows = [], None, []
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("#"):
                meta.append(line[1:].strip())
            elif header is None:
                header = line.split("\t")
            elif line:
                rows.append([float(c) if c else math.nan for c in line.split("\t")])
    return meta, header or [], rows


def column_unit(name):
    if name.endswith("_deg"):
        return "deg"
    if name.endswith("_m"):
        return "m"
    if name.endswith("_min"):
        return "min"
    return "1"


def file_span(run):
    """The span [deg] the data file asks for ([run] theta_end_deg or 360 x orbits)."""
    try:
        with open(os.path.join(ROOT, "data", run + ".toml"), encoding="utf-8") as f:
            text = f.read()
    except OSError:
        return None
    sec = text.split("[run]", 1)[1] if "[run]" in text else ""
    m = re.search(r"^theta_end_deg\s*=\s*([0-9.eE+-]+)", sec, re.M)
    if m:
        return float(m.group(1))
    m = re.search(r"^orbits\s*=\s*([0-9.eE+-]+)", sec, re.M)
    return 360.0 * float(m.group(1)) if m else 360.0


class Run:
    """One run's table: its columns as Series, whether it stopped, the span it covers."""

    def __init__(self, runs_dir, run):
        path = os.path.join(runs_dir, run + ".tsv")
        if not os.path.exists(path):
            raise NotRun("no table %s" % os.path.relpath(path, ROOT))
        meta, self.header, rows = read_table(path)
        if not rows or "theta_deg" not in self.header:
            raise NotRun("empty table %s" % os.path.relpath(path, ROOT))
        self.run = run
        self.stopped = any(m.startswith("stopped:") for m in meta)
        self.cols = {h: [r[k] for r in rows] for k, h in enumerate(self.header)}
        self.theta = self.cols["theta_deg"]
        self.end = self.theta[-1]

    def series(self, name):
        if name == "U" or re.match(r"^U\d$", name):
            i = name[1:] or "1"
            u, l = self.series("u%s_x1_m" % i), self.series("l%s_m" % i)
            return Series(self.theta, [2.0 * a / b for a, b in zip(u.values, l.values)], "1")
        if name not in self.cols:
            raise NotRun("%s has no column %s" % (self.run, name))
        return Series(self.theta, self.cols[name], column_unit(name))

    def need(self, to_deg):
        """The window must lie in the run, unless the run stopped (its rows end where it did)."""
        if to_deg is not None and self.end < to_deg - 1e-6 and not self.stopped:
            raise NotRun("%s ends at %g deg, the statement needs %g deg" % (self.run, self.end, to_deg))


# ---------------------------------------------------------------- reducers
def _window(run, s, a=None, b=None):
    span = file_span(run.run)
    b = span if b is None else b
    run.need(b)
    a = 0.0 if a is None else a
    v = [x for t, x in zip(s.theta, s.values) if a - 1e-9 <= t <= b + 1e-9 and not math.isnan(x)]
    if not v:
        raise NotRun("%s: no rows in [%g, %g] deg" % (run.run, a, b))
    return v


def r_max_abs(run, s, a=None, b=None):
    return Value(max(abs(x) for x in _window(run, s, a, b)), s.unit)


def r_amplitude(run, s, a=None, b=None):
    v = _window(run, s, a, b)
    return Value((max(v) - min(v)) / 2.0, s.unit)


def r_offset(run, s, a=None, b=None):
    v = _window(run, s, a, b)
    return Value((max(v) + min(v)) / 2.0, s.unit)


def r_mean(run, s, a=None, b=None):
    v = _window(run, s, a, b)
    return Value(sum(v) / len(v), s.unit)


def r_final(run, s):
    run.need(file_span(run.run))
    return Value(s.values[-1], s.unit)


def r_tip(run, s):
    """Tip deflection of a first mode: 2 u (docs/model.md section 10.1)."""
    return Series(s.theta, [2.0 * x for x in s.values], s.unit)


def _box(theta, values, half):
    th, out = [], []
    acc = sum(values[:2 * half + 1])
    for k in range(half, len(values) - half):
        if k > half:
            acc += values[k + half] - values[k - half - 1]
        th.append(theta[k])
        out.append(acc / (2 * half + 1))
    return th, out


def r_lowpass(run, s, period_deg):
    """Two passes of a centred moving average over period_deg (a triangular filter): removes a
    vibration of that period; a window off the period by 15% lets 2% of it through."""
    step = (s.theta[-1] - s.theta[0]) / max(1, len(s.theta) - 1)
    half = max(1, int(round(period_deg / step / 2.0)))
    th, out = _box(s.theta, s.values, half)
    th, out = _box(th, out, half)
    return Series(th, out, s.unit)


def r_highpass(run, s, period_deg):
    low = r_lowpass(run, s, period_deg)
    at = {t: x for t, x in zip(s.theta, s.values)}
    return Series(low.theta, [at[t] - x for t, x in zip(low.theta, low.values)], s.unit)


def _sine_residual(t, x, w):
    """Residual sum of squares of the least-squares fit c + a sin(w t) + b cos(w t)."""
    cols = [[1.0] * len(t), [math.sin(w * u) for u in t], [math.cos(w * u) for u in t]]
    m = [[sum(p * q for p, q in zip(ci, cj)) for cj in cols] for ci in cols]
    r = [sum(p * q for p, q in zip(ci, x)) for ci in cols]
    for k in range(3):  # Gaussian elimination, 3 x 3 (the normal equations)
        piv = m[k][k]
        if abs(piv) < 1e-300:
            return math.inf
        for j in range(k + 1, 3):
            f = m[j][k] / piv
            m[j] = [a - f * b for a, b in zip(m[j], m[k])]
            r[j] -= f * r[k]
    coef = [0.0, 0.0, 0.0]
    for k in (2, 1, 0):
        coef[k] = (r[k] - sum(m[k][j] * coef[j] for j in range(k + 1, 3))) / m[k][k]
    return sum((xi - coef[0] - coef[1] * c1 - coef[2] * c2) ** 2 for xi, c1, c2 in zip(x, cols[1], cols[2]))


def r_freq(run, s, a=None, b=None):
    """Frequency [rad per rad of true anomaly] of the window's dominant oscillation: a first
    guess from the crossings of its mean (pi per half period), refined by the least-squares fit
    of one sinusoid and a constant, scanned over +-30% of the guess and then bisected."""
    span = file_span(run.run)
    b = span if b is None else b
    run.need(b)
    a = 0.0 if a is None else a
    pts = [(math.radians(t), x) for t, x in zip(s.theta, s.values) if a <= t <= b and not math.isnan(x)]
    t, x = [p[0] for p in pts], [p[1] for p in pts]
    mean = sum(x) / len(x)
    cross = [t0 + (t1 - t0) * (mean - x0) / (x1 - x0)
             for t0, x0, t1, x1 in zip(t, x, t[1:], x[1:]) if (x0 - mean) * (x1 - mean) < 0]
    if len(cross) < 2:
        raise NotShown("fewer than 2 crossings of the mean in [%g, %g] deg" % (a, b))
    guess = math.pi * (len(cross) - 1) / (cross[-1] - cross[0])
    resolution = 2.0 * math.pi / (t[-1] - t[0])  # the width of the fit's minimum
    n = max(12, int(math.ceil(0.6 * guess / (0.2 * resolution))))
    grid = [guess * (0.7 + 0.6 * k / n) for k in range(n + 1)]
    best = min(grid, key=lambda w: _sine_residual(t, x, w))
    lo, hi = best - 0.6 * guess / n, best + 0.6 * guess / n
    for _ in range(40):  # golden-section search of the minimum between the grid's neighbours
        m1, m2 = hi - 0.618 * (hi - lo), lo + 0.618 * (hi - lo)
        if _sine_residual(t, x, m1) < _sine_residual(t, x, m2):
            hi = m2
        else:
            lo = m1
    return Value((lo + hi) / 2.0, "1")


def r_count_over(run, limit_deg, *series):
    """How many of the columns exceed limit_deg in magnitude over the run (an 'unstable' count)."""
    return Value(sum(1 for s in series if max(abs(x) for x in _window(run, s)) > limit_deg), "1")


def r_correlation(run, s1, s2):
    v1, v2 = _window(run, s1), _window(run, s2)
    m1, m2 = sum(v1) / len(v1), sum(v2) / len(v2)
    c = sum((x - m1) * (y - m2) for x, y in zip(v1, v2))
    n = math.sqrt(sum((x - m1) ** 2 for x in v1) * sum((y - m2) ** 2 for y in v2))
    if n == 0.0:
        raise NotShown("a constant column")
    return Value(c / n, "1")


def r_stopped(run):
    run.need(None)
    return Value(1.0 if run.stopped else 0.0, "1")


def r_larger(run, *values):
    """The largest of several measured values (same unit)."""
    return Value(max(v.x for v in values), values[0].unit)


REDUCERS = {
    "max_abs": r_max_abs, "amplitude": r_amplitude, "offset": r_offset, "mean": r_mean, "final": r_final,
    "tip": r_tip, "lowpass": r_lowpass, "highpass": r_highpass, "freq": r_freq, "count_over": r_count_over,
    "correlation": r_correlation, "stopped": r_stopped, "larger": r_larger,
}


def evaluate(run, expr):
    """EXPR on one run: calls of REDUCERS, column names, numbers, and / between values."""
    def ev(node):
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return float(node.value)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            return -ev(node.operand)
        if isinstance(node, ast.Name):
            return run.series(node.id)
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div):
            num, den = ev(node.left), ev(node.right)
            if den.x == 0.0:
                raise NotShown("the reference value is zero")
            return Value(num.x / convert(den.x, den.unit, num.unit), "1")
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in REDUCERS:
            return REDUCERS[node.func.id](run, *[ev(a) for a in node.args])
        raise ValueError("measure: unsupported expression %s" % ast.dump(node))
    return ev(ast.parse(expr.strip(), mode="eval"))


FACTORS = {("deg", "rad"): math.pi / 180.0, ("rad", "deg"): 180.0 / math.pi, ("m", "cm"): 100.0,
           ("m", "mm"): 1000.0, ("cm", "m"): 0.01}


def convert(x, unit, to):
    if unit == to or to in ("", "1") and unit == "1":
        return x
    if (unit, to) in FACTORS:
        return x * FACTORS[(unit, to)]
    raise ValueError("cannot convert %s to %s" % (unit, to))


def split_measure(measure):
    """'RUN: EXPR' or 'RUN: EXPR / RUN2: EXPR2' -> [(run, expr), ...]."""
    parts = re.split(r"\s+/\s+(?=ch\d/)", measure.strip())
    out = []
    for p in parts:
        m = re.match(r"^(ch\d/[\w/.-]+):\s*(.+)$", p.strip())
        if not m:
            raise ValueError("measure %r: expected RUN: EXPR" % p)
        out.append((m.group(1), m.group(2)))
    if len(out) > 2:
        raise ValueError("measure %r: at most one ratio" % measure)
    return out


# Below these a value is round-off of an exact zero (a symmetric case's roll is ~1e-16 deg): far
# under anything the thesis reads off a figure (its smallest, 0.01 deg and 0.0001 m).
ZERO = {"deg": 1e-9, "rad": 1e-11, "m": 1e-12, "1": 0.0}


def exact(v):
    return Value(0.0, v.unit) if abs(v.x) < ZERO.get(v.unit, 0.0) else v


def measure(runs_dir, st, cache):
    """The measured value of a statement in its unit: (value, None) or (None, why) (NotRun/NotShown)."""
    vals = []
    for run_key, expr in split_measure(st["measure"]):
        if run_key not in cache:
            try:
                cache[run_key] = Run(runs_dir, run_key)
            except NotRun as e:
                cache[run_key] = e
        run = cache[run_key]
        if isinstance(run, NotRun):
            raise run
        vals.append(exact(evaluate(run, expr)))
    if len(vals) == 2:
        num, den = vals
        if den.x == 0.0:
            raise NotShown("the reference run's value is zero")
        return convert(num.x, num.unit, den.unit) / den.x if num.unit != den.unit else num.x / den.x
    v = vals[0]
    return convert(v.x, v.unit, st["unit"])


# ---------------------------------------------------------------- the statements and the table
def read_statements(path=STATEMENTS):
    rows = []
    with open(path, encoding="utf-8") as f:
        header = None
        for n, line in enumerate(f, 1):
            if line.startswith("#") or not line.strip():
                continue
            cells = line.rstrip("\n").split("\t")
            if header is None:
                header = cells
                if header != STATEMENT_COLUMNS:
                    raise ValueError("%s: header %s, expected %s" % (path, header, STATEMENT_COLUMNS))
                continue
            if len(cells) < len(header) - 1 or len(cells) > len(header):
                raise ValueError("%s:%d: %d cells, expected %d" % (path, n, len(cells), len(header)))
            st = dict(zip(header, cells + [""] * (len(header) - len(cells))))
            st["thesis_value"] = float(st["thesis_value"])
            st["scale"] = float(st["scale"]) if st["scale"] else 0.0
            if st["relation"] not in ("=", ">=", "<="):
                raise ValueError("%s:%d: relation %r" % (path, n, st["relation"]))
            if not re.match(r"^fig[4-6]-\d\d[a-c]?$", st["figure"]):
                raise ValueError("%s:%d: figure %r" % (path, n, st["figure"]))
            if not re.match(r"^\d{4}(-\d{4})?$", st["thesis_line"]):
                raise ValueError("%s:%d: thesis_line %r" % (path, n, st["thesis_line"]))
            split_measure(st["measure"])
            st["line"] = n
            rows.append(st)
    return rows


def fmt(x):
    if x is None:
        return ""
    return "%.4g" % x


def assess(runs_dir, statements=None):
    """One output row (dict of OUT_COLUMNS) per statement."""
    statements = read_statements() if statements is None else statements
    cache, out = {}, []
    for st in statements:
        row = {k: st.get(k, "") for k in OUT_COLUMNS}
        row["thesis_value"] = fmt(st["thesis_value"])
        try:
            value = measure(runs_dir, st, cache)
            row["measured_value"] = fmt(value)
            row["verdict"] = verdict(st["thesis_value"], value, st["relation"], st["scale"])
        except NotRun as e:
            row["measured_value"], row["verdict"] = "", "not-run"
            row["reason"] = str(e)
            out.append(row)
            continue
        except NotShown as e:
            row["measured_value"], row["verdict"] = "", "not-reproduced"
            row["reason"] = (st["reason"] + " " if st["reason"] else "") + "(" + str(e) + ")"
        if row["verdict"] in ("off", "not-reproduced") and not st["reason"]:
            row["reason"] = "UNEXPLAINED"
        elif row["verdict"] == "match":
            row["reason"] = ""
        out.append(row)
    return out


def counts(rows):
    c = {v: 0 for v in VERDICTS}
    for r in rows:
        c[r["verdict"]] = c.get(r["verdict"], 0) + 1
    return c


def write_tsv(rows, path):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write("\t".join(OUT_COLUMNS) + "\n")
        for r in rows:
            f.write("\t".join(str(r[k]).replace("\t", " ") for k in OUT_COLUMNS) + "\n")
    os.replace(path + ".tmp", path)


def html_section(rows, esc):
    """The table for figures/index.html: counts first, each row linked to its figure's anchor."""
    c = counts(rows)
    chap = {}
    for r in rows:
        chap[r["figure"][3]] = chap.get(r["figure"][3], 0) + 1
    out = ["<h2 id='fidelity'>Fidelity to the thesis</h2>",
           "<p><b>%d statements</b> of Chapters 4 to 6 (%s), each held to a run (<a href='fidelity.tsv'>fidelity.tsv</a>, "
           "from <code>scripts/fidelity-statements.tsv</code>): <b>%s</b>.</p>" % (
               len(rows), ", ".join("Chapter %s: %d" % (k, chap[k]) for k in sorted(chap)),
               ", ".join("%s %d" % (v, c[v]) for v in VERDICTS if c.get(v))),
           "<p class='na'>match: within 5% of the thesis' value; near: within 20%; off: further; not-reproduced: the run does "
           "not show the phenomenon at all; not-run: the table is missing or too short (the quick set). A relation &ge; "
           "(&le;) counts only a shortfall (excess). Every off and not-reproduced row says why.</p>",
           "<table><tr><th>figure</th><th>line</th><th>thesis</th><th>thesis value</th><th>measured</th>"
           "<th>verdict</th><th>reason</th></tr>"]
    cls = {"match": "", "near": "", "off": "bad", "not-reproduced": "bad", "not-run": "na"}
    for r in rows:
        rel = {"=": "", ">=": "&ge; ", "<=": "&le; "}[r["relation"]]
        unit = "" if r["unit"] in ("1", "") else " " + esc(r["unit"])
        out.append("<tr><td><a href='#%s'>%s</a></td><td>%s</td><td>%s<br><small><code>%s</code></small></td>"
                   "<td>%s%s%s</td><td>%s%s</td><td class='%s'>%s</td><td>%s</td></tr>" % (
                       esc(r["figure"]), esc(r["figure"]), esc(r["thesis_line"]), esc(r["quantity"]), esc(r["measure"]),
                       rel, esc(r["thesis_value"]), unit, esc(r["measured_value"]), unit if r["measured_value"] else "",
                       cls.get(r["verdict"], ""), esc(r["verdict"]), esc(r["reason"])))
    out.append("</table>")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default=os.path.join(ROOT, "out", "runs"))
    ap.add_argument("--out", default=os.path.join(ROOT, "figures", "fidelity.tsv"))
    ap.add_argument("--statements", default=STATEMENTS)
    a = ap.parse_args()
    rows = assess(a.runs, read_statements(a.statements))
    write_tsv(rows, a.out)
    c = counts(rows)
    print("fidelity: %d statements: %s -> %s" % (len(rows), ", ".join("%s %d" % (v, c[v]) for v in VERDICTS),
                                                 os.path.relpath(a.out)), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
