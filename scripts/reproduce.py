#!/usr/bin/python3
"""Reproduce the thesis figures: run every data file, plot, write figures/index.html.

    scripts/reproduce.py [--set full|quick] [--build DIR] [--out DIR] [--figures DIR] [--jobs N]

reads data/INDEX.md's figure table (figure -> file(s) and panel) and scripts/figures.tsv (the
thesis' statement for a figure), writes a makefile fragment BUILD/reproduce[-quick].mk with one
rule per run and per figure, runs it with `make -k -j N`, and writes FIGURES/index.html. The
sub-commands `run KEY`, `plot ID` and `index` are what the fragment's rules call.

A run that stops (exit 3: divergence, angle limit) keeps its rows up to the stop; they are plotted
and the index says where it stopped. A run that exceeds its wall-clock budget (REPRODUCE_BUDGET
seconds, default 600, quick 60) is killed and the figure reported as not made. Neither stops the
other runs. Progress goes to stderr. Standard library only.
"""
import argparse
import html
import json
import math
import os
import re
import shlex
import subprocess
import sys
import textwrap
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
THESIS = "/work/shared/seeds/000_802d7acb28881870.txt"

# Chapter 6 runs use a looser tolerance than dsdsa-sim's default 1e-10 (recorded on the page):
# a figure needs ~1e-4 relative accuracy, and the stiff paddles make 1e-10 cost ~10x more steps.
CH6_RTOL = "1e-7"
CH6_ATOL = "1e-10"
# The method is dsdsa-sim's default (auto: CVODE BDF where stiff paddle modes would set the
# steps, Runge-Kutta where vibration must be followed; its choice is in each table's
# '# method_used' line).

# The reduced set: one figure per chapter, short spans (for the ctest and `make reproduce-quick`).
QUICK = {
    "fig4-02": ["--theta-end", "180"],
    "fig5-02": ["--theta-end", "60", "--step", "0.5"],
    "fig6-26": ["--theta-end", "180", "--rtol", CH6_RTOL, "--atol", CH6_ATOL],
}

# Runs too slow for the full set's ~10 minutes would get a shortened span here (flagged on their
# pages; REPRODUCE_FULL_SPANS=1 runs them whole). None needs it now (measured on 2 shared cores,
# rtol 1e-7): every Chapter 6 file runs whole in 4 to 40 s, but for the two retrievals below.
SHORT_SPANS = {}

# Started first, so that make -j does not leave them for the end: after a retrieval the paddles
# stay at 1 m, where their first mode is ~1e5 rad/rad and its micron-level vibration (2e-6 m at
# the tip) is followed cycle by cycle: ~270 s each with dopri5 in a full make reproduce.
SLOW_FIRST = ["ch6/sfu/fig6-11", "ch6/sfu/fig6-12b"]

# Output steps [deg] fine enough for the modal panels: the first mode of a 10 m SFU paddle has
# a period of 0.36 deg of true anomaly, the array's 0.335 deg (dsdsa-sim's sampling note);
# the files' 0.25 to 1 deg steps would alias them. Shorter paddles (a retrieval's 1 m) stay
# aliased; the page carries dsdsa-sim's note.
VIBRATION_STEP = {"ch6/sfu/": 0.04, "ch6/array/": 0.04}

# Stability charts (Chapter 4) from dsdsa-equilibria --chart, when the tool is built.
CHARTS = [
    ("chart-a", "ch4/orientation-a-stable", "central_body.j2_kgm2=300:900:21", "central_body.j3_kgm2=300:900:21",
     "Stability chart of orientation (a) over the central body's J2 and J3 (Test Config 1 plates)"),
    ("chart-c", "ch4/orientation-c-stable", "central_body.j1_kgm2=300:900:21", "central_body.j2_kgm2=300:900:21",
     "Stability chart of orientation (c) over the central body's J1 and J2 (short wide plates)"),
    ("chart-e", "ch4/orientation-e-stable", "central_body.j1_kgm2=300:900:21", "central_body.j3_kgm2=300:900:21",
     "Stability chart of orientation (e) over the central body's J1 and J3 (short wide plates)"),
]

# Beyond the thesis (issue 17): Floquet charts of the periodic solutions in an elliptic orbit,
# from dsdsa-equilibria --periodic --chart (one continuation in e per value of the first key).
# (id, file, KEY1 sweep, KEY2 sweep, extra tool arguments, gnuplot variables, title). CPU
# measured on a 2-core machine shared with builds: the rigid chart 4.9 s, the 9 x 11 Shuttle
# chart 8.2 s (docs/dsdsa-equilibria.md, "Numerics"; before the chord Newton and the
# interpolated Jacobian the rigid chart took 114 s and a 2 x 3 Shuttle chart 86 + 741 s).
PERIODIC_CHARTS = [
    ("floquet-rigid", "beyond/rigid-pitch", "central_body.j1_kgm2=100:880:14", "orbit.eccentricity=0:0.3:16",
     [], {"kj2": 900, "kj3": 1000},
     "Beyond the thesis: Floquet stability of the periodic pitch libration of a rigid body (J2 = 900, J3 = 1000 kg m^2), "
     "eccentricity against K = (J2 - J1)/J3, full three-axis verdict (the classic chart: Zlatoustov et al. 1964, Modi and Brereton)"),
    ("floquet-shuttle", "ch6/shuttle/reference", "central_body.j1_kgm2=1077195:4000000:9", "orbit.eccentricity=0:0.1:11",
     ["--set", "appendage[1].modes_x=1", "--set", "appendage[1].modes_y=1"], {},
     "Beyond the thesis: Floquet stability of the Shuttle's periodic libration with its 33 m beam along the orbit normal "
     "(first beam mode each way), eccentricity against the Orbiter's J1"),
]

# Beyond the thesis (issue 16): controlled counterparts of Figures 6-21(a) and 6-30(a), the files
# of data/beyond/ ([control] tables); attitude and torque, in their own section of the page.
BEYOND = [
    {"id": "beyond-fig6-21a", "fig": "6-21", "letter": "a", "chapter": "beyond",
     "run": "beyond/fig6-21a-computed-torque", "kind": "control"},
    {"id": "beyond-fig6-30a", "fig": "6-30", "letter": "a", "chapter": "beyond",
     "run": "beyond/fig6-30a-pd", "kind": "control"},
]


def log(msg):
    print("reproduce: " + msg, file=sys.stderr, flush=True)


# ---------------------------------------------------------------- the figure list
def fig_id(fig, letter=""):
    ch, num = fig.split("-")
    return "fig%s-%02d%s" % (ch, int(num), letter)


def panel_letters(panel):
    """'6-6(a)' -> ['a'], '6-28(a-c)' -> ['a','b','c'], '6-30(a,b)' -> ['a','b'], '4-2' -> ['']."""
    m = re.match(r"^\d+-\d+(?:\((.*)\))?$", panel.strip())
    if not m or not m.group(1):
        return [""]
    inner = m.group(1)
    if re.match(r"^[a-z]-[a-z]$", inner):
        return [chr(c) for c in range(ord(inner[0]), ord(inner[2]) + 1)]
    return [p.strip() for p in inner.split(",")]


def parse_index():
    """Figures of data/INDEX.md: list of dicts {id, fig, letter, chapter, file}."""
    figures = []
    text = open(os.path.join(ROOT, "data", "INDEX.md"), encoding="utf-8").read()
    for line in text.splitlines():
        m = re.match(r"^\| (\d+-\d+) \| (.*?) \| (.*) \|$", line)
        if not m:
            continue
        fig, files = m.group(1), m.group(2)
        for fm in re.finditer(r"`([^`]+)\.toml` \((\d+-\d+(?:\([^)]*\))?)\)", files):
            run, panel = fm.group(1), fm.group(2)
            letters = panel_letters(panel)
            for k, letter in enumerate(letters):
                kind = {"4": "ch4", "5": "ch5", "6": "response"}[fig.split("-")[0]]
                # Several panels from one run: the thesis' (a) librations, (b) vibration, (c) tip path.
                if len(letters) > 1:
                    kind = ["libration", "modal", "phase"][k] if len(letters) == 3 else ["response", "phase"][k]
                if fig == "6-33":
                    kind = "phase"
                figures.append({"id": fig_id(fig, letter), "fig": fig, "letter": letter,
                                "chapter": fig.split("-")[0], "run": run, "kind": kind})
    return figures + BEYOND


def read_statements():
    st = {}
    for line in open(os.path.join(ROOT, "scripts", "figures.tsv"), encoding="utf-8"):
        if line.startswith("#") or not line.strip():
            continue
        parts = line.rstrip("\n").split("\t")
        st[parts[0]] = {"key": parts[1], "thesis": parts[2]}
    return st


CAPTION_START = re.compile(r"^\s*-?\s*Figure (\d)[- ](\d+)\s+(\S.*)$")
# prose that names a figure at the start of a line ("Figure 6-21 (a) shows ...") is not a caption
PROSE = re.compile(r"^(\(\w\)\s*)?(through|to|and|shows|studies|corresponds|considers|pertain|presents|investigates)\b")


def caption_block(lines, i, first):
    """A caption's text from line i on: up to 6 lines, to an empty line or the next caption, or
    where a finished sentence is followed by prose of the page ("case. On the other hand", a
    short heading such as "Orientation B") or by the next panel's caption without its "Figure"."""
    block = [first.strip()]
    j = i + 1
    while j < len(lines) and j < i + 6 and lines[j].strip() and not CAPTION_START.match(lines[j]):
        nxt = lines[j].strip()
        if not re.search(r"[A-Za-z]{3}", nxt):  # an axis' tick labels ("0° 30° 60° ...")
            break
        if block[-1].endswith(".") and (nxt[0].islower() or len(nxt.split()) < 4 or nxt.startswith(block[0][:30])):
            break
        block.append(nxt)
        j += 1
    text = re.sub(r"- (\w)", r"\1", " ".join(block))
    return text, j


def clean_caption(text):
    """The OCR's degree signs (30", 60', +30•‹), spaced panel letters ("( a )") and fractions
    ("112 orbit" for 1/2 orbit, "1112" for 1/12) as the thesis prints them."""
    text = text.replace("•‹", "°")
    text = re.sub(r"(\d)[\"']", r"\1°", text)
    text = re.sub(r"\(\s*([a-c])\s*\)", r"(\1)", text)
    text = re.sub(r"\b1112 orbit", "1/12 orbit", text)
    text = re.sub(r"\b112 orbit", "1/2 orbit", text)
    return re.sub(r"\s+", " ", text).strip()


def thesis_captions():
    """Caption blocks of the thesis OCR: {'6-19': [text, ...]}, the OCR's text (clean_caption()
    tidies it for a title). A panel's caption that the OCR printed without its "Figure 6-29"
    (line 3961) is found by the opening words of the figure's other captions."""
    caps = {}
    try:
        lines = open(THESIS, encoding="utf-8", errors="replace").read().splitlines()
    except OSError:
        return caps
    i = 0
    while i < len(lines):
        m = CAPTION_START.match(lines[i])
        if m and not PROSE.match(m.group(3)):
            text, i = caption_block(lines, i, m.group(3))
            caps.setdefault("%s-%s" % (m.group(1), m.group(2)), []).append(text)
        else:
            i += 1
    for fig, blocks in caps.items():
        lead = blocks[0].split(":")[0] + ":"
        if len(lead) < 30:
            continue
        for k, line in enumerate(lines):
            if line.strip().startswith(lead) and not CAPTION_START.match(line):
                text, _ = caption_block(lines, k, line)
                if text not in blocks:
                    blocks.append(text)
    return caps


def file_title(run):
    try:
        for line in open(os.path.join(ROOT, "data", run + ".toml"), encoding="utf-8"):
            m = re.match(r'^title\s*=\s*"(.*)"', line)
            if m:
                return m.group(1) + " (the file's title; the thesis caption is not legible in the OCR)"
    except OSError:
        pass
    return run


def caption(caps, f):
    if f["chapter"] == "beyond":
        return file_title(f["run"]).split(" (the file's title")[0]
    return caption_for(caps, f["fig"], f["letter"], file_title(f["run"]))


def caption_for(caps, fig, letter, fallback):
    blocks = caps.get(fig, [])
    if letter:
        for b in blocks:
            if re.search(r"\(\s*%s\s*\)" % letter, b):
                return "Figure %s %s" % (fig, clean_caption(b))
    if blocks:
        return "Figure %s %s" % (fig, clean_caption(blocks[0]))
    return fallback


# ---------------------------------------------------------------- runs
class Ctx:
    def __init__(self, a):
        self.set = a.set
        self.build = os.path.abspath(a.build)
        self.out = os.path.abspath(a.out)
        self.figures = os.path.abspath(a.figures)
        self.budget = float(os.environ.get("REPRODUCE_BUDGET", "60" if a.set == "quick" else "600"))

    def tool(self, name):
        return os.path.join(self.build, name)

    def runs_dir(self):
        return os.path.join(self.out, "runs")


def selected(ctx, figures):
    if ctx.set == "quick":
        return [f for f in figures if f["id"] in QUICK]
    return figures


def run_args(ctx, figures, run):
    for f in figures:
        if f["run"] == run and ctx.set == "quick" and f["id"] in QUICK:
            return list(QUICK[f["id"]])
    args = []
    if run in SHORT_SPANS and os.environ.get("REPRODUCE_FULL_SPANS") != "1":
        args += ["--theta-end", str(SHORT_SPANS[run])]
    if run.startswith(("ch6/", "beyond/")):
        args += ["--rtol", CH6_RTOL, "--atol", CH6_ATOL]
    for prefix, step in VIBRATION_STEP.items():
        if run.startswith(prefix) and file_run_key(run, "step_deg", 1.0) > step:
            args += ["--step", str(step)]
    return args


def file_run_key(run, key, default):
    """A number of the file's [run] table (default when absent or unreadable)."""
    try:
        text = open(os.path.join(ROOT, "data", run + ".toml"), encoding="utf-8").read()
        sec = text.split("[run]", 1)[1] if "[run]" in text else ""
        m = re.search(r"^%s\s*=\s*([0-9.eE+-]+)" % re.escape(key), sec, re.M)
        return float(m.group(1)) if m else default
    except (OSError, IndexError, ValueError):
        return default


def file_span(run):
    """The file's [run] span in deg (theta_end_deg or 360 orbits; default 360)."""
    end = file_run_key(run, "theta_end_deg", None)
    return end if end is not None else 360.0 * file_run_key(run, "orbits", 1.0)


def span_args(args):
    """The --theta-end/--step pairs of a dsdsa-sim argument list (what dsdsa-butenin shares)."""
    keep = []
    for k in range(0, len(args) - 1):
        if args[k] in ("--theta-end", "--step"):
            keep += args[k:k + 2]
    return keep


def tsv_path(ctx, run, suffix=".tsv"):
    return os.path.join(ctx.runs_dir(), run + suffix)


def sim_command(ctx, run, args):
    # no --quiet: the tool's progress lines (every 10%) tell how far a run got within its budget
    return [ctx.tool("dsdsa-sim"), os.path.join("data", run + ".toml")] + args


def do_run(ctx, run, args, command, outfile):
    """Run one command into outfile (stdout), with the budget; write outfile.status.json."""
    os.makedirs(os.path.dirname(outfile), exist_ok=True)
    status = {"command": " ".join(shlex.quote(c) for c in command).replace(ROOT + "/", ""),
              "budget_s": ctx.budget}
    log("start %s" % status["command"])
    t0 = time.monotonic()
    tmp = outfile + ".part"
    with open(tmp, "w") as so, open(outfile + ".stderr", "w") as se:
        try:
            p = subprocess.run(command, stdout=so, stderr=se, cwd=ROOT, timeout=ctx.budget)
            status["exit"] = p.returncode
        except subprocess.TimeoutExpired:
            status["exit"] = None
            status["timed_out"] = True
    status["wall_s"] = round(time.monotonic() - t0, 2)
    os.replace(tmp, outfile)
    with open(outfile + ".stderr") as se:
        err = se.read()
    done = re.findall(r"^dsdsa-sim: (\d+)%$", err, re.M)
    status["progress_pct"] = int(done[-1]) if done else 0
    status["stderr"] = "\n".join(l for l in err.splitlines() if not re.match(r"^dsdsa-sim: \d+%$", l))[-1500:]
    json.dump(status, open(outfile + ".status.json", "w"), indent=1)
    log("done  %s: %s in %.1f s" % (run, "budget exceeded" if status.get("timed_out") else "exit %s" % status["exit"],
                                     status["wall_s"]))


def read_table(path):
    meta, header, rows = [], None, []
    try:
        f = open(path, encoding="utf-8")
    except OSError:
        return meta, header, rows
    for line in f:
        line = line.rstrip("\n")
        if line.startswith("#"):
            meta.append(line[1:].strip())
        elif header is None:
            header = line.split("\t")
        elif line:
            rows.append([float(c) if c not in ("",) else math.nan for c in line.split("\t")])
    return meta, header, rows


def column(header, rows, name):
    if not header or name not in header:
        return []
    k = header.index(name)
    return [r[k] for r in rows if k < len(r)]


# ---------------------------------------------------------------- plots
def gnuplot(script, variables, log_to):
    def quote(k, v):
        if k in ("title", "note"):
            # wrapped to the plot's width: a double-quoted gnuplot string, where \\n is a newline
            lines = textwrap.wrap(str(v), 110) or [""]
            esc = [x.replace("\\", "\\\\").replace('"', '\\"') for x in lines]
            return '%s="%s"' % (k, "\\n".join(esc))
        if k in ("scale",) or isinstance(v, (int, float)):
            return "%s=%s" % (k, float(v))
        return "%s='%s'" % (k, str(v).replace("'", "''"))
    variables = dict(variables)
    variables_lines = sum(len(textwrap.wrap(str(variables.get(k, "")), 110)) for k in ("title", "note"))
    expr = "tlines=%d; " % max(1, variables_lines)
    expr += "; ".join(quote(k, v) for k, v in variables.items())
    cmd = ["gnuplot", "-e", expr, os.path.join("scripts", script)]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    with open(log_to, "a") as f:
        f.write(p.stderr)
    shown = "gnuplot -e \"%s\" scripts/%s" % (expr.replace(ROOT + "/", ""), script)
    return p.returncode == 0, shown


def fig_png(ctx, f, suffix=""):
    folder = "beyond" if f["chapter"] == "beyond" else "ch" + f["chapter"]
    return os.path.join(ctx.figures, folder, f["id"] + suffix + ".png")


# ---------------------------------------------------------------- presentation (issue 15 section 3)
# What a reader of the thesis sees: its captions as titles (caption()), its symbols and units on
# the axes, x over the run's span, time in orbits where the thesis counts orbits (Chapter 4's
# "true anomaly (number of orbits)", lines 1955-2135; Figure 6-3's, line 2942; the Shuttle's
# "in five orbits", "1/2 orbit", lines 3888-4099), the true anomaly in degrees elsewhere
# (Chapter 5, lines 2599-2782; the SFU, lines 3365-3415; the array's "4 deg of true anomaly").
ANGLE_LABELS = {"yaw_deg": "yaw λ [deg]", "roll_deg": "roll φ [deg]", "pitch_deg": "pitch ψ [deg]"}


def in_orbits(run):
    return run.startswith(("ch4/", "ch6/modi-ng/", "ch6/shuttle/"))


def run_span_deg(ctx, run):
    """The span the run was asked for [deg]: its --theta-end, else the file's."""
    try:
        cmd = json.load(open(tsv_path(ctx, run) + ".status.json")).get("command", "")
    except (OSError, ValueError):
        cmd = ""
    m = re.search(r"--theta-end (\S+)", cmd)
    return float(m.group(1)) if m else file_span(run)


def panel_label(run, c):
    """(y label, factor) of a column in the thesis' terms.

    SFU: u1 (lower paddle), u2 (upper), half the tip deflections in m (lines 3175-3177); the
    Shuttle: u_ij, direction i (1 local vertical plane, 2 local horizontal), mode j, in m (lines
    3853-3865); the array: the tip deflection 2u in cm, the unit of its text (lines 4365, 4431)."""
    if c in ANGLE_LABELS:
        return ANGLE_LABELS[c], 1.0
    m = re.match(r"^alpha(\d+)_([xyz])_deg$", c)
    if m:
        return "α%s (about %s%s) [deg]" % (m.group(1), m.group(2), m.group(1)), 1.0
    m = re.match(r"^u(\d+)_([xy])(\d+)_m$", c)
    if m:
        i, d, j = m.groups()
        if run.startswith("ch6/array/"):
            return "tip deflection 2u%s [cm]" % i, 200.0
        if run.startswith("ch6/sfu/"):
            return "u%s (%s paddle) [m]" % (i, "lower" if i == "1" else "upper") + ("" if d == "x" else " (%s)" % c), 1.0
        if run.startswith("ch6/shuttle/"):
            return "u%s%s [m]" % ("1" if d == "x" else "2", j), 1.0
        return "%s [m]" % c, 1.0
    m = re.match(r"^l(\d+)_m$", c)
    if m:
        return "length l%s [m]" % m.group(1), 1.0
    m = re.match(r"^torque_([xyz])_nm$", c)
    if m:
        return "torque about %s0 [N m]" % m.group(1), 1.0
    return c, 1.0


def stacked_vars(ctx, f, cols):
    """Variables of scripts/stacked.gp for these panels: x column, label and range; y labels."""
    orbits = in_orbits(f["run"])
    span = run_span_deg(ctx, f["run"])
    v = {"x": "orbit" if orbits else "theta_deg",
         "xlabel": "true anomaly θ (number of orbits)" if orbits else "true anomaly θ [deg]",
         "xmin": 0.0, "xmax": span / 360.0 if orbits else span}
    for k, c in enumerate(cols, 1):
        v["label%d" % k], v["scale%d" % k] = panel_label(f["run"], c)
    return v


def phase_vars(f, xcol, ycol):
    """Tip-path axes: in cm for Figures 6-30(b) and 6-33 (line 4018, "both in centimeter"), in m
    for 6-28(c) (line 3918, "both in meters")."""
    cm = f["fig"] in ("6-30", "6-33")
    unit, scale = ("cm", 200.0) if cm else ("m", 2.0)
    return {"scale": scale,
            "xlabel": "tip deflection 2%s along x1 (local vertical plane) [%s]" % (xcol[:-2], unit),
            "ylabel": "tip deflection 2%s along y1 (local horizontal plane) [%s]" % (ycol[:-2], unit)}


def plot_ch5(ctx, f, table, ana, caption, note, logf, info):
    """Figure 5-n: the numerical run (dots) against Butenin's solution (lines), pitch and U =
    2 u1_x1 / l (scripts/ch5.gp); dsdsa-compare gives the numbers beside it."""
    out = fig_png(ctx, f)
    _, header, rows = read_table(table)
    length = column(header, rows, "l1_m")[0]
    ok, shown = gnuplot("ch5.gp", {"num": table, "ana": ana, "out": out, "title": caption, "note": note,
                                   "len": length, "xmax": run_span_deg(ctx, f["run"])}, logf)
    if ok and os.path.exists(out) and os.path.getsize(out) > 0:
        info["pngs"].append(os.path.relpath(out, ctx.figures))
    info["commands"].append(shown)
    cols = ",".join(c for c in ("pitch_deg", "u1_x1_m") if c in header)
    cmd = [ctx.tool("dsdsa-compare"), table, ana, "--columns", cols]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    open(out + ".compare.tsv", "w").write(p.stdout)
    info["commands"].append(" ".join(shlex.quote(c) for c in cmd).replace(ROOT + "/", ""))
    if p.returncode not in (0, 1):
        info["notes"].append("dsdsa-compare failed: " + p.stderr.strip()[-300:])
    info["compare"] = p.stdout


def do_plot(ctx, f, caption):
    run = f["run"]
    table = tsv_path(ctx, run)
    meta, header, rows = read_table(table)
    info = {"pngs": [], "commands": [], "notes": []}
    out = fig_png(ctx, f)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    logf = out + ".log"
    open(logf, "w").close()
    if not header or not rows:
        info["notes"].append("no rows to plot")
        json.dump(info, open(out + ".json", "w"), indent=1)
        return
    stop = next((m[len("stopped:"):].strip() for m in meta if m.startswith("stopped:")), "")
    note = ""
    if stop:
        note = "diverged/stopped at theta = %g deg: %s" % (rows[-1][0], stop)
    tol = next((m for m in meta if m.startswith("tolerances:")), "")
    note = (note + "   " if note else "") + tol
    lib = [c for c in ("yaw_deg", "roll_deg", "pitch_deg") if c in header]
    free = [c for c in header if re.match(r"^alpha\d+_[xyz]_deg$", c)]
    modal = [c for c in header if re.match(r"^u\d+_.*_m$", c)]
    lengths = [c for c in header if re.match(r"^l\d+_m$", c)]
    # the lengths only when they change
    lengths = [c for c in lengths if len(set(column(header, rows, c))) > 1]
    var = {"in": table, "title": caption, "note": note}

    def plot(script, png, **extra):
        v = dict(var, out=png, **extra)
        ok, shown = gnuplot(script, v, logf)
        if ok and os.path.exists(png) and os.path.getsize(png) > 0:
            info["pngs"].append(os.path.relpath(png, ctx.figures))
        info["commands"].append(shown)

    kind = f["kind"]
    if kind == "ch4":
        plot("ch4.gp", out, cols=" ".join(lib + free), **stacked_vars(ctx, f, lib + free))
    elif kind == "ch5":
        plot_ch5(ctx, f, table, tsv_path(ctx, run, ".butenin.tsv"), caption, note, logf, info)
    elif kind in ("response", "libration"):
        plot("libration.gp", out, cols=" ".join(lib), **stacked_vars(ctx, f, lib))
        if kind == "response" and (modal or lengths or free):
            plot("modal.gp", fig_png(ctx, f, "-modal"), cols=" ".join(free + modal + lengths),
                 **stacked_vars(ctx, f, free + modal + lengths))
    elif kind == "modal":
        plot("modal.gp", out, cols=" ".join(modal + lengths) or "pitch_deg",
             **stacked_vars(ctx, f, modal + lengths or ["pitch_deg"]))
    elif kind == "control":
        torque = [c for c in header if re.match(r"^torque_[xyz]_nm$", c)]
        plot("control.gp", out, cols=" ".join(lib + torque), **stacked_vars(ctx, f, lib + torque))
    elif kind == "phase":
        x = next((c for c in modal if c.startswith("u1_x1")), None)
        y = next((c for c in modal if c.startswith("u1_y1")), None)
        if x and y:
            plot("phase.gp", out, xcol=x, ycol=y, **phase_vars(f, x, y))
        else:
            info["notes"].append("no u1_x1/u1_y1 columns for a phase plot")
    json.dump(info, open(out + ".json", "w"), indent=1)


# ---------------------------------------------------------------- measurements
def measure(header, rows):
    m = {}
    if not header or not rows:
        return m
    th = column(header, rows, "theta_deg")
    m["theta_end_deg"] = th[-1]
    for c in ("yaw_deg", "roll_deg", "pitch_deg"):
        v = [x for x in column(header, rows, c) if not math.isnan(x)]
        if v:
            m["max_" + c[:-4]] = max(abs(x) for x in v)
    p = column(header, rows, "pitch_deg")
    if p:
        # the last orbit of the run (the last half when shorter than two orbits)
        win = min(360.0, th[-1] / 2.0)
        w = [x for t, x in zip(th, p) if t >= th[-1] - win]
        m["pitch_offset"] = (max(w) + min(w)) / 2.0
        m["pitch_amp"] = (max(w) - min(w)) / 2.0
        m["window_deg"] = win
    tips = {}
    for c in header:
        if re.match(r"^u\d+_.*_m$", c):
            v = [abs(x) for x in column(header, rows, c) if not math.isnan(x)]
            if v:
                tips[c] = max(v)
    if tips:
        m["modal"] = tips
        first = [v for c, v in tips.items() if re.match(r"^u\d+_[xy]1_m$", c)]
        if first:
            m["max_tip"] = 2.0 * max(first)
    free = {}
    for c in header:
        if re.match(r"^alpha\d+_[xyz]_deg$", c):
            free[c] = max(abs(x) for x in column(header, rows, c))
    if free:
        m["free"] = free
    m["max_angle"] = max([m.get(k, 0.0) for k in ("max_yaw", "max_roll", "max_pitch")] + list(free.values()))
    return m


def fmt(x, unit=""):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return ("%.4g" % x) + (" " + unit if unit else "")


def measured_text(m):
    parts = []
    for k, label in (("max_yaw", "max |yaw|"), ("max_roll", "max |roll|"), ("max_pitch", "max |pitch|")):
        if k in m:
            parts.append("%s %s" % (label, fmt(m[k], "deg")))
    if "pitch_offset" in m:
        parts.append("pitch over the last %g deg: offset %s, amplitude %s (half the peak-to-peak)"
                     % (m["window_deg"], fmt(m["pitch_offset"], "deg"), fmt(m["pitch_amp"], "deg")))
    for c, v in m.get("free", {}).items():
        parts.append("max |%s| %s" % (c, fmt(v, "deg")))
    for c, v in m.get("modal", {}).items():
        parts.append("max |%s| %s" % (c, fmt(v, "m")))
    if "max_tip" in m:
        parts.append("max first-mode tip deflection 2|u| %s" % fmt(m["max_tip"], "m"))
    return parts


KEY_UNITS = {"max_yaw": "deg", "max_roll": "deg", "max_pitch": "deg", "pitch_amp": "deg", "pitch_offset": "deg",
             "max_tip": "m", "max_angle": "deg"}
KEY_LABEL = {"max_yaw": "max |yaw|", "max_roll": "max |roll|", "max_pitch": "max |pitch|",
             "pitch_amp": "pitch amplitude (last orbit)", "pitch_offset": "pitch offset (last orbit)",
             "max_tip": "max tip deflection", "max_angle": "max angle"}


# ---------------------------------------------------------------- the makefile fragment
def write_fragment(ctx, figures, script_args):
    figs = selected(ctx, figures)
    runs = sorted(set(f["run"] for f in figs))
    me = "python3 scripts/reproduce.py " + " ".join(shlex.quote(a) for a in script_args)
    lines = ["# generated by scripts/reproduce.py (set %s); do not edit" % ctx.set, "R := " + me, ""]
    targets = []
    for run in runs:
        t = tsv_path(ctx, run, ".tsv.status.json")
        lines += ["%s:" % t, "\t@$(R) run %s" % run, ""]
        if run.startswith("ch5/"):
            b = tsv_path(ctx, run, ".butenin.tsv.status.json")
            lines += ["%s:" % b, "\t@$(R) run-butenin %s" % run, ""]
    for f in sorted(figs, key=lambda f: f["run"] not in SLOW_FIRST):
        png = fig_png(ctx, f) + ".json"
        deps = [tsv_path(ctx, f["run"], ".tsv.status.json")]
        if f["kind"] == "ch5":
            deps.append(tsv_path(ctx, f["run"], ".butenin.tsv.status.json"))
        lines += ["%s: %s" % (png, " ".join(deps)), "\t@$(R) plot %s" % f["id"], ""]
        targets.append(png)
    if ctx.set == "full":
        for cid, run, k1, k2, _ in CHARTS:
            t = os.path.join(ctx.runs_dir(), cid + ".tsv.status.json")
            png = os.path.join(ctx.figures, "ch4", cid + ".png.json")
            lines += ["%s:" % t, "\t@$(R) run-chart %s" % cid, "", "%s: %s" % (png, t), "\t@$(R) plot-chart %s" % cid, ""]
            targets.append(png)
        for c in PERIODIC_CHARTS:
            t = os.path.join(ctx.runs_dir(), c[0] + ".tsv.status.json")
            png = os.path.join(ctx.figures, "beyond", c[0] + ".png.json")
            lines += ["%s:" % t, "\t@$(R) run-chart %s" % c[0], "", "%s: %s" % (png, t), "\t@$(R) plot-chart %s" % c[0], ""]
            targets.append(png)
    index = os.path.join(ctx.figures, "index.html")
    lines = ["all: %s" % index, ".PHONY: all"] + lines
    lines += ["%s: %s" % (index, " ".join(targets)), "\t@$(R) index", ""]
    path = os.path.join(ctx.out, "reproduce-quick.mk" if ctx.set == "quick" else "reproduce.mk")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    open(path, "w").write("\n".join(lines))
    return path, len(runs), len(figs)


# ---------------------------------------------------------------- the fidelity table (issue 15)
def fidelity_section(ctx):
    """Write FIGURES/fidelity.tsv (scripts/fidelity.py: the thesis' statements held to the runs
    under OUT/runs) and return its table for index.html; on an error, say so on the page."""
    sys.path.insert(0, os.path.join(ROOT, "scripts"))
    try:
        import fidelity
        rows = fidelity.assess(ctx.runs_dir())
        fidelity.write_tsv(rows, os.path.join(ctx.figures, "fidelity.tsv"))
    except (OSError, ValueError) as e:
        log("fidelity table not written: %s" % e)
        return "<h2 id='fidelity'>Fidelity to the thesis</h2><p class='bad'>not written: %s</p>" % html.escape(str(e))
    c = fidelity.counts(rows)
    log("fidelity: %d statements: %s" % (len(rows), ", ".join("%s %d" % (v, n) for v, n in c.items() if n)))
    return fidelity.html_section(rows, html.escape)


# ---------------------------------------------------------------- index.html
def write_index(ctx, figures):
    figs = selected(ctx, figures)
    st = read_statements()
    caps = thesis_captions()
    out = []
    rowsum = []
    w = out.append
    w("<!DOCTYPE html><html><head><meta charset='utf-8'><title>dsdsa: the thesis figures reproduced</title>")
    w("<style>body{font-family:sans-serif;max-width:1100px;margin:auto}img{max-width:900px;border:1px solid #ccc}"
      "code{background:#f4f4f4;word-break:break-all}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 6px;vertical-align:top}"
      ".bad{color:#b00}.na{color:#777}</style></head><body>")
    w("<h1>dsdsa: the thesis figures reproduced (%s set)</h1>" % ctx.set)
    w("<p>Made by <code>scripts/reproduce.py --set %s</code> (<code>make reproduce%s</code>). Each figure: the thesis caption "
      "(from the OCR), the file and the exact command, the numbers measured from the run's table, and the thesis' own "
      "statement. Chapter 6 runs use rtol %s, atol %s (a figure's accuracy; the tool's default is 1e-10) and dsdsa-sim's default method (auto). Pitch offset and "
      "amplitude are (max+min)/2 and (max-min)/2 of the pitch over the last orbit of the run (the last half when it is "
      "shorter than two orbits). Tip deflection is 2 max|u| of a first mode. Wall-clock budget per run: %g s.</p>"
      % (ctx.set, "-quick" if ctx.set == "quick" else "", CH6_RTOL, CH6_ATOL, ctx.budget))
    toc = []
    body = []
    for chap in ("4", "5", "6", "beyond"):
        items = [f for f in figs if f["chapter"] == chap]
        charts = [c for c in CHARTS if chap == "4" and ctx.set == "full"]
        if not items and not charts:
            continue
        body.append("<h2>Beyond the thesis: attitude control (not thesis figures)</h2>" if chap == "beyond"
                    else "<h2>Chapter %s</h2>" % chap)
        for f in items:
            cap = caption(caps, f)
            toc.append("<a href='#%s'>%s</a>" % (f["id"], f["id"]))
            table = tsv_path(ctx, f["run"])
            status = {}
            try:
                status = json.load(open(table + ".status.json"))
            except (OSError, ValueError):
                pass
            meta, header, rows = read_table(table)
            m = measure(header, rows)
            try:
                info = json.load(open(fig_png(ctx, f) + ".json"))
            except (OSError, ValueError):
                info = {"pngs": [], "commands": [], "notes": ["not plotted"]}
            body.append("<h3 id='%s'>%s</h3><p><b>%s</b></p>" % (f["id"], f["id"], html.escape(cap)))
            for p in info["pngs"]:
                body.append("<p><img src='%s' alt='%s'></p>" % (html.escape(p), html.escape(p)))
            if status.get("timed_out"):
                state = "<span class='bad'>not finished within the budget of %g s (at least %d%% of the span done; " \
                        "rows are only written at the end): the figure is not made</span>" % (
                            status["budget_s"], status.get("progress_pct", 0))
            elif status.get("exit") == 0:
                state = "ran to theta = %s deg in %s s" % (fmt(m.get("theta_end_deg")), status.get("wall_s"))
            elif status.get("exit") == 3:
                stop = next((x for x in meta if x.startswith("stopped:")), "stopped")
                state = "<span class='bad'>diverged at theta = %s deg (%s)</span>, %s s; rows up to the stop are plotted" % (
                    fmt(m.get("theta_end_deg")), html.escape(stop), status.get("wall_s"))
            elif status:
                state = "<span class='bad'>failed, exit %s: %s</span>" % (status.get("exit"), html.escape(status.get("stderr", "")))
            else:
                state = "<span class='bad'>not run</span>"
            rhs = next((x for x in meta if x.startswith("rhs_evaluations:")), "")
            if "--theta-end" in status.get("command", "") and ctx.set == "full":
                state += " <span class='bad'>(span shortened from the file's %g deg for time; " \
                         "REPRODUCE_FULL_SPANS=1 runs it whole)</span>" % file_span(f["run"])
            body.append("<table><tr><th>file</th><td><code>data/%s.toml</code></td></tr>" % html.escape(f["run"]))
            body.append("<tr><th>run</th><td><code>%s</code><br>%s %s</td></tr>" % (
                html.escape(status.get("command", "")), state, html.escape(rhs)))
            for c in info["commands"]:
                body.append("<tr><th>plot</th><td><code>%s</code></td></tr>" % html.escape(c))
            for n in info["notes"] + [l[len("dsdsa-sim: note: "):] for l in status.get("stderr", "").splitlines()
                                      if l.startswith("dsdsa-sim: note: ")]:
                body.append("<tr><th>note</th><td class='na'>%s</td></tr>" % html.escape(n))
            body.append("<tr><th>measured</th><td>%s</td></tr>" % "<br>".join(html.escape(x) for x in measured_text(m)))
            if info.get("compare"):
                body.append("<tr><th>dsdsa-compare</th><td><pre>%s</pre></td></tr>" % html.escape(
                    "\n".join(l for l in info["compare"].splitlines() if not l.startswith("#"))))
            s = st.get(f["id"])
            if s:
                key = s["key"]
                body.append("<tr><th>thesis</th><td>%s<br><i>compare: %s = %s</i></td></tr>" % (
                    html.escape(s["thesis"]), KEY_LABEL.get(key, key), fmt(m.get(key), KEY_UNITS.get(key, ""))))
                rowsum.append((f["id"], "%s = %s" % (KEY_LABEL.get(key, key), fmt(m.get(key), KEY_UNITS.get(key, ""))),
                               s["thesis"], status.get("wall_s"), "diverged" if status.get("exit") == 3 else
                               ("budget" if status.get("timed_out") else "")))
            body.append("</table>")
        for cid, run, k1, k2, title in charts:
            toc.append("<a href='#%s'>%s</a>" % (cid, cid))
            png = os.path.join(ctx.figures, "ch4", cid + ".png")
            t = os.path.join(ctx.runs_dir(), cid + ".tsv")
            status = {}
            try:
                status = json.load(open(t + ".status.json"))
            except (OSError, ValueError):
                pass
            body.append("<h3 id='%s'>%s</h3><p><b>%s</b> (the thesis' stability diagrams are lost from the OCR)</p>" % (cid, cid, html.escape(title)))
            if os.path.exists(png):
                body.append("<p><img src='ch4/%s.png'></p>" % cid)
            body.append("<table><tr><th>run</th><td><code>%s</code> (exit %s, %s s)</td></tr>" % (
                html.escape(status.get("command", "")), status.get("exit"), status.get("wall_s")))
            _, h, r = read_table(t)
            if h and r:
                valid = [x for x in r if x[2] != 0]
                ks = sum(1 for x in valid if x[4] == 1)
                body.append("<tr><th>measured</th><td>%d grid points, %d valid, %d stable by K, %d linearly stable</td></tr>" % (
                    len(r), len(valid), ks, sum(1 for x in valid if x[5] == 1)))
            body.append("</table>")
    if ctx.set == "full":
        body.append("<h2>Beyond the thesis</h2><p>Periodic solutions in an elliptic orbit and their Floquet stability "
                    "(issue 17; the thesis treats circular orbits only): <code>dsdsa-equilibria --periodic --chart</code>.</p>")
    for cid, run, k1, k2, _, _, title in (PERIODIC_CHARTS if ctx.set == "full" else []):
        toc.append("<a href='#%s'>%s</a>" % (cid, cid))
        t = os.path.join(ctx.runs_dir(), cid + ".tsv")
        status = {}
        try:
            status = json.load(open(t + ".status.json"))
        except (OSError, ValueError):
            pass
        body.append("<h3 id='%s'>%s</h3><p><b>%s</b></p>" % (cid, cid, html.escape(title)))
        if os.path.exists(os.path.join(ctx.figures, "beyond", cid + ".png")):
            body.append("<p><img src='beyond/%s.png'></p>" % cid)
        body.append("<table><tr><th>file</th><td><code>data/%s.toml</code></td></tr>" % html.escape(run))
        body.append("<tr><th>run</th><td><code>%s</code> (exit %s, %s s)</td></tr>" % (
            html.escape(status.get("command", "")), status.get("exit"), status.get("wall_s")))
        _, h, r = read_table(t)
        if h and r:
            conv = [x for x in r if x[4] == 1]
            body.append("<tr><th>measured</th><td>%d grid points, %d continued, %d stable by Floquet</td></tr>" % (
                len(r), len(conv), sum(1 for x in conv if x[7] == 1)))
        s = st.get(cid)
        if s:
            body.append("<tr><th>literature</th><td>%s</td></tr>" % html.escape(s["thesis"]))
        body.append("</table>")
    w("<p><a href='#fidelity'>fidelity table</a> " + " ".join(toc) + "</p>")
    w(fidelity_section(ctx))
    if rowsum:
        w("<h2>Key numbers</h2><table><tr><th>figure</th><th>measured</th><th>thesis</th><th>run [s]</th><th></th></tr>")
        for r in rowsum:
            w("<tr><td><a href='#%s'>%s</a></td><td>%s</td><td>%s</td><td>%s</td><td class='bad'>%s</td></tr>" % (
                r[0], r[0], html.escape(r[1]), html.escape(r[2]), r[3], r[4]))
        w("</table>")
    out += body
    w("</body></html>")
    os.makedirs(ctx.figures, exist_ok=True)
    path = os.path.join(ctx.figures, "index.html")
    open(path + ".tmp", "w", encoding="utf-8").write("\n".join(out))
    os.replace(path + ".tmp", path)
    # the key numbers also as a table, for the report
    with open(os.path.join(ctx.figures, "key-numbers.tsv"), "w") as kt:
        kt.write("figure\tmeasured\tthesis\twall_s\tnote\n")
        for r in rowsum:
            kt.write("\t".join(str(x) for x in r) + "\n")
    log("wrote %s" % path)


# ---------------------------------------------------------------- main
def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--set", choices=("full", "quick"), default=os.environ.get("REPRODUCE_SET", "full"))
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out"))
    ap.add_argument("--figures", default=os.path.join(ROOT, "figures"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("action", nargs="?", default="all", choices=("all", "run", "run-butenin", "run-chart", "plot", "plot-chart", "index"))
    ap.add_argument("name", nargs="?")
    a = ap.parse_args()
    ctx = Ctx(a)
    script_args = ["--set", a.set, "--build", ctx.build, "--out", ctx.out, "--figures", ctx.figures]
    figures = parse_index()
    if a.action == "run":
        do_run(ctx, a.name, None, sim_command(ctx, a.name, run_args(ctx, figures, a.name)), tsv_path(ctx, a.name))
    elif a.action == "run-butenin":
        do_run(ctx, a.name, None, [ctx.tool("dsdsa-butenin"), os.path.join("data", a.name + ".toml")] +
               span_args(run_args(ctx, figures, a.name)), tsv_path(ctx, a.name, ".butenin.tsv"))
    elif a.action == "run-chart" and a.name in [c[0] for c in PERIODIC_CHARTS]:
        c = next(c for c in PERIODIC_CHARTS if c[0] == a.name)
        do_run(ctx, c[0], None, [ctx.tool("dsdsa-equilibria"), os.path.join("data", c[1] + ".toml"), "--periodic",
                                 "--chart", c[2], c[3]] + c[4],
               os.path.join(ctx.runs_dir(), c[0] + ".tsv"))
    elif a.action == "plot-chart" and a.name in [c[0] for c in PERIODIC_CHARTS]:
        c = next(c for c in PERIODIC_CHARTS if c[0] == a.name)
        png = os.path.join(ctx.figures, "beyond", c[0] + ".png")
        os.makedirs(os.path.dirname(png), exist_ok=True)
        v = {"in": os.path.join(ctx.runs_dir(), c[0] + ".tsv"), "out": png, "title": c[6]}
        v.update(c[5])
        ok, shown = gnuplot("floquet-chart.gp", v, png + ".log")
        json.dump({"ok": ok, "command": shown}, open(png + ".json", "w"))
    elif a.action == "run-chart":
        c = next(c for c in CHARTS if c[0] == a.name)
        do_run(ctx, c[0], None, [ctx.tool("dsdsa-equilibria"), os.path.join("data", c[1] + ".toml"), "--chart", c[2], c[3]],
               os.path.join(ctx.runs_dir(), c[0] + ".tsv"))
    elif a.action == "plot-chart":
        c = next(c for c in CHARTS if c[0] == a.name)
        png = os.path.join(ctx.figures, "ch4", c[0] + ".png")
        os.makedirs(os.path.dirname(png), exist_ok=True)
        gnuplot("stability.gp", {"in": os.path.join(ctx.runs_dir(), c[0] + ".tsv"), "out": png, "title": c[4]}, png + ".log")
        json.dump({}, open(png + ".json", "w"))
    elif a.action == "plot":
        f = next(f for f in figures if f["id"] == a.name)
        caps = thesis_captions()
        do_plot(ctx, f, caption(caps, f))
        log("plotted %s" % f["id"])
    elif a.action == "index":
        write_index(ctx, figures)
    else:
        frag, nruns, nfigs = write_fragment(ctx, figures, script_args)
        # a fresh start: the fragment's targets are the status files of the previous run
        for d in (ctx.runs_dir(),):
            if os.path.isdir(d):
                for dp, _, fs in os.walk(d):
                    for x in fs:
                        if x.endswith(".status.json"):
                            os.remove(os.path.join(dp, x))
        if os.path.isdir(ctx.figures):
            for dp, _, fs in os.walk(ctx.figures):
                for x in fs:
                    if x.endswith(".png.json"):
                        os.remove(os.path.join(dp, x))
        log("%s: %d runs, %d figures, %d jobs, budget %g s per run" % (frag, nruns, nfigs, a.jobs, ctx.budget))
        t0 = time.monotonic()
        rc = subprocess.run(["make", "--no-print-directory", "-k", "-j", str(a.jobs), "-f", frag], cwd=ROOT).returncode
        log("finished in %.1f s (make exit %d)" % (time.monotonic() - t0, rc))
        if not os.path.exists(os.path.join(ctx.figures, "index.html")):
            write_index(ctx, figures)
        slow = []
        for dp, _, fs in os.walk(ctx.runs_dir()):
            for x in fs:
                if x.endswith(".status.json"):
                    s = json.load(open(os.path.join(dp, x)))
                    slow.append((s.get("wall_s", 0), os.path.relpath(os.path.join(dp, x), ctx.runs_dir())))
        for s, n in sorted(slow, reverse=True)[:3]:
            log("slowest: %s %.1f s" % (n[:-len(".tsv.status.json")], s))
        return 0 if rc == 0 else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
