#!/usr/bin/env python3
"""Auto's global error on every Chapter 6 file (make bench-accuracy).

For each data/ch6 file: dsdsa-sim at the defaults (method auto, rtol 1e-10, atol 1e-12, the
file's span and step) against a reference, Odeint's rkf78 at rtol 1e-12 and atol 1e-14 (cached
in OUT/ref/), and the same against rkf78 at the defaults ("what a one-step method gives at the
same tolerances"). Prints one row per file: auto's method, its right-hand sides, the largest
angle error [deg] and the largest modal error relative to that column's peak, then the same for
rkf78 at the defaults, and the totals. The goal (docs/spacecraft-file.md, [run] method): every
angle within 1e-6 deg and every modal column within 1e-3 of its peak.

    bench/auto_accuracy.py BUILD_DIR [--out DIR] [--jobs N] [--only fig6-21a,fig6-29a]
"""
import argparse
import concurrent.futures
import os
import subprocess
import sys
from pathlib import Path

SOURCE = Path(__file__).resolve().parent.parent
ANGLE_GOAL_DEG = 1e-6
MODAL_GOAL = 1e-3
# A modal column whose reference peak is below this [m] is zero by symmetry: its error is
# measured against this floor instead of its round-off peak.
MODAL_FLOOR_M = 1e-9


def read_table(path):
    header, rows, meta = None, [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                meta.append(line[1:].strip())
                continue
            cells = line.rstrip("\n").split("\t")
            if header is None:
                header = cells
            else:
                rows.append([float(c) if c else 0.0 for c in cells])
    return header, rows, meta


def meta_value(meta, key):
    for m in meta:
        if m.startswith(key + ":"):
            return m[len(key) + 1:].strip()
    return ""


def errors(path, ref_path):
    """(largest angle error [deg], largest modal error / peak, its column, rhs, method)."""
    h, a, meta = read_table(path)
    hr, b, _ = read_table(ref_path)
    n = min(len(a), len(b))
    angle, modal, worst = 0.0, 0.0, ""
    for j, c in enumerate(h):
        if c == "theta_deg" or c not in hr:
            continue
        k = hr.index(c)
        diff = max(abs(a[i][j] - b[i][k]) for i in range(n))
        if c.endswith("_deg"):
            angle = max(angle, diff)
        elif c.startswith("u") and c.endswith("_m"):
            peak = max(abs(b[i][k]) for i in range(n))
            rel = diff / max(peak, MODAL_FLOOR_M)
            if rel > modal:
                modal, worst = rel, c
    method = meta_value(meta, "method_used").split("(")[0].replace("auto -> ", "").strip()
    return angle, modal, worst, int(meta_value(meta, "rhs_evaluations") or 0), method


def run(sim, toml, out, extra):
    out.parent.mkdir(parents=True, exist_ok=True)
    r = subprocess.run([sim, str(toml), "--quiet", "-o", str(out)] + extra,
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{toml}: exit {r.returncode}: {r.stderr.strip()}")


def one(sim, toml, out_dir):
    name = toml.stem
    ref = out_dir / "ref" / f"{name}.tsv"
    if not ref.exists():
        run(sim, toml, ref, ["--method", "rkf78", "--rtol", "1e-12", "--atol", "1e-14"])
    run(sim, toml, out_dir / "auto" / f"{name}.tsv", [])
    run(sim, toml, out_dir / "rkf78" / f"{name}.tsv", ["--method", "rkf78"])
    return (name, errors(out_dir / "auto" / f"{name}.tsv", ref),
            errors(out_dir / "rkf78" / f"{name}.tsv", ref))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("build")
    p.add_argument("--out", default=str(SOURCE / "out" / "bench-accuracy"))
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    p.add_argument("--only", default="")
    a = p.parse_args()
    sim = str(Path(a.build) / "dsdsa-sim")
    files = sorted((SOURCE / "data" / "ch6").glob("*/*.toml"))
    if a.only:
        files = [f for f in files if any(o in f.name for o in a.only.split(","))]
    out_dir = Path(a.out)
    print("# auto (rtol 1e-10, atol 1e-12) and rkf78 at the same tolerances against rkf78 at "
          "rtol 1e-12, atol 1e-14; goal: angles within 1e-6 deg, modal columns within 1e-3 "
          "of their peak")
    print("\t".join(["file", "auto_method", "auto_rhs", "auto_angle_err_deg", "auto_modal_rel",
                     "auto_worst_column", "rkf78_rhs", "rkf78_angle_err_deg", "rkf78_modal_rel"]))
    total_auto = total_rkf = 0
    misses = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        for k, (name, au, rk) in enumerate(pool.map(lambda f: one(sim, f, out_dir), files)):
            print(f"{name}\t{au[4]}\t{au[3]}\t{au[0]:.3g}\t{au[1]:.3g}\t{au[2] or '-'}\t"
                  f"{rk[3]}\t{rk[0]:.3g}\t{rk[1]:.3g}", flush=True)
            print(f"bench-accuracy: {k + 1}/{len(files)} {name}", file=sys.stderr)
            total_auto += au[3]
            total_rkf += rk[3]
            if au[0] > ANGLE_GOAL_DEG or au[1] > MODAL_GOAL:
                misses.append(name)
    print(f"# total right-hand sides: auto {total_auto}, rkf78 {total_rkf} "
          f"(auto / rkf78 = {total_auto / max(total_rkf, 1):.3f})")
    print(f"# files beyond the goal: {len(misses)}" + (f" ({', '.join(misses)})" if misses else ""))
    return 1 if misses else 0


if __name__ == "__main__":
    sys.exit(main())
