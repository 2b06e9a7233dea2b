# Stability chart from `dsdsa-equilibria FILE --chart KEY1=... KEY2=...`.
# Usage: gnuplot -e "in='chart.tsv'; out='chart.png'" scripts/stability-chart.gp
# Colours: green = stable by K (Liapunov), yellow = only linearly (gyroscopically)
# stable, red = unstable, grey = no stationary point reached, white = values rejected
# (e.g. principal moments violating the triangle inequality).
if (!exists("in")) in = 'chart.tsv'
if (!exists("out")) out = 'chart.png'
set terminal pngcairo size 800,700 noenhanced
set output out
set datafile separator "\t"
set datafile commentschars "#"
# The first two column names are the swept keys.
# The table name goes to awk through the shell, in single quotes: refuse one inside it.
if (strstrt(in, "'") > 0) { print "stability-chart.gp: the table name may not contain a single quote"; exit status 2 }
xkey = system("awk -F'\t' '!/^#/ {print $1; exit}' '".in."'")
ykey = system("awk -F'\t' '!/^#/ {print $2; exit}' '".in."'")
set xlabel xkey
set ylabel ykey
set title "Nominal equilibrium: stable by K (green), linearly only (yellow), unstable (red)"
set palette defined (-1 "white", 0 "grey70", 1 "red", 2 "yellow", 3 "forest-green")
set cbrange [-1:3]
unset colorbox
set key off
# code: -1 rejected, 0 not found, 1 unstable, 2 linearly stable only, 3 stable by K
code(valid, found, k, lin) = valid == 0 ? -1 : (found == 0 ? 0 : (k == 1 ? 3 : (lin == 1 ? 2 : 1)))
# Rows after the header; empty cells (no value) become -9 so that every grid point stays.
rows = "< awk -F'\t' 'BEGIN {OFS = \"\\t\"} /^#/ {next} !h {h = 1; next} {for (i = 1; i <= NF; i++) if ($i == \"\") $i = -9; print}' '".in."'"
plot rows using 1:2:(code($3, $4, $5, $6)) with image
