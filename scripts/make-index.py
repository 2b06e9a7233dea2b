#!/usr/bin/env python3
"""Writes data/INDEX.md from the titles of the data files and the notes on the choices (docs/model.md section 9)."""
import glob
import os
import re

os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
titles = {}
for f in sorted(glob.glob("data/**/*.toml", recursive=True)):
    for line in open(f):
        if line.startswith("title = "):
            titles[f[5:]] = line.split("=", 1)[1].strip().strip('"')


def fig_files(fig):
    out = []
    for f, t in titles.items():
        if f.startswith("beyond/"):  # not thesis figures: listed below
            continue
        m = re.match(r"Figure (.*?):", t)
        if not m:
            continue
        for part in re.split(r", (?=\d)", m.group(1)):
            if re.match(r"(\d-\d+)", part).group(1) == fig:
                out.append((part, f))
    return sorted(out, key=lambda x: x[1])


figs = ["4-%d" % k for k in range(2, 11)] + ["5-%d" % k for k in range(2, 10)] + ["6-3"] + \
       ["6-%d" % k for k in range(6, 46)]
no_run = {
    "6-13": "Time history of the nominal slew (a plot of the profile, no run): the `slew_y` profile of `ch6/sfu/fig6-15.toml`.",
    "6-14": "Schematic of the nominal slews in Orientations A and B (no run): the frames of `ch6/sfu/fig6-15.toml` (A, a V) and `ch6/sfu/fig6-19a.toml` (B, a Z).",
    "6-34": "Diagram of the two-dimensionally deployable array (no run).",
    "6-35": "Diagram of the sun-pointing array (no run); its case is `ch6/array/fig6-37a.toml`.",
    "6-36": "Diagram of the array Orientations B to E (no run); see the 6-38 to 6-45 files.",
}
L = ["# data/: the thesis cases as spacecraft files", "",
     "Every file is written by `scripts/make-data.py` (edit the script, not the files, so that the",
     "SFU, Shuttle and array data stay the same everywhere); this index by `scripts/make-index.py`.",
     "Each file's `title` names its figure; its `[run]` table the span the figure shows (a [choice]",
     "where the axis is unreadable). Run one with `dsdsa-sim data/ch5/case1.toml`.", "",
     "## Figures", "", "| Figure | File(s) (panel) | Case |", "|---|---|---|"]
for fig in figs:
    if fig in no_run:
        L.append("| %s | - | %s |" % (fig, no_run[fig]))
        continue
    ff = fig_files(fig)
    if not ff:
        raise SystemExit("no file for Figure " + fig)
    cells = ", ".join("`%s` (%s)" % (f, p) for p, f in ff)
    L.append("| %s | %s | %s |" % (fig, cells, titles[ff[0][1]].split(":", 1)[1].strip()))
L += ["", "Test Configurations 1 and 2 of Chapter 3 have no figure: `ch3/config1.toml`, `ch3/config2.toml`.",
      "Test Configuration 1 is the system of every Chapter 4 file.", "",
      "Beyond the thesis (not thesis figures): `beyond/` holds controlled counterparts of thesis cases",
      "(issue 16), their files with a `[control]` table: " +
      ", ".join("`%s`" % f for f in titles if f.startswith("beyond/") and "[control]" in open("data/" + f).read()) +
      "; and the rigid body of the Floquet chart in an elliptic orbit (issue 17): " +
      ", ".join("`%s`" % f for f in titles if f.startswith("beyond/") and "[control]" not in open("data/" + f).read()) +
      ".", ""]
L += open("scripts/index-choices.md").read().splitlines()
L += ["", "## Files", ""]
L += ["- `%s`: %s" % (f, t) for f, t in sorted(titles.items())]
open("data/INDEX.md", "w").write("\n".join(L) + "\n")
