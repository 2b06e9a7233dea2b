#!/bin/sh
# Stability charts of Test Config 1 about orientations (a), (c) and (e) (thesis Chapter 4):
# the nominal equilibrium of each data/ch4 "stable" case over two central-body moments.
# Usage: scripts/ch4-charts.sh [BUILD_DIR] [OUT_DIR]   (defaults: build, docs/ch4)
set -eu
build=${1:-build}
out=${2:-docs/ch4}
tool="$build/dsdsa-equilibria"
mkdir -p "$out"
# (a): stable by K iff J03 > J02 (with J2*, J3* > J1*), whatever the plates.
"$tool" data/ch4/orientation-a-stable.toml \
  --chart central_body.j2_kgm2=300:900:31 central_body.j3_kgm2=300:900:31 >"$out/chart-a.tsv"
# (c): J3* > J1*, J1* > J2*, J3* - J2* > 2 Ip (short wide plates, J03 = 700).
"$tool" data/ch4/orientation-c-stable.toml \
  --chart central_body.j1_kgm2=300:900:31 central_body.j2_kgm2=300:900:31 >"$out/chart-c.tsv"
# (e): J1* > J3*, J1* > J2*, J3* - J2* > 2 Ip (short wide plates, J02 = 500).
"$tool" data/ch4/orientation-e-stable.toml \
  --chart central_body.j1_kgm2=300:900:31 central_body.j3_kgm2=300:900:31 >"$out/chart-e.tsv"
for c in a c e; do
  gnuplot -e "in='$out/chart-$c.tsv'; out='$out/chart-$c.png'" scripts/stability-chart.gp
done
echo "wrote $out/chart-{a,c,e}.{tsv,png}" >&2
