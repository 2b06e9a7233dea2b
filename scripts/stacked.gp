# Stacked panels of dsdsa table columns against the true anomaly, one panel per column,
# columns found by name in the table's header line. Used by the other scripts.
#   gnuplot -e "in='run.tsv'; out='run.png'; title='...'; cols='yaw_deg roll_deg pitch_deg'" scripts/stacked.gp
# Optional: x='theta_deg' (the abscissa column), note='...' (a line under the title),
#           width=900, height=0 (0: 230 px per panel, at least 700),
#           xmin, xmax (the x range: the run's span), xlabel='...' (the abscissa's label),
#           label1, label2, ... (panel i's y label, e.g. 'pitch ψ [deg]'), scale1, ... (panel i
#           plots scale_i x the column, e.g. 200 for a tip deflection 2u in cm).
if (!exists("in") || !exists("out")) { print "stacked.gp: set in='TABLE' and out='PNG'"; exit status 2 }
if (!exists("cols")) cols = "pitch_deg"
if (!exists("title")) title = in
if (!exists("note")) note = ""
if (!exists("x")) x = "theta_deg"
if (!exists("width")) width = 900
if (!exists("height")) height = 0
n = words(cols)
if (height <= 0) height = (n * 230 > 700) ? n * 230 : 700
set terminal pngcairo noenhanced size width, height font "Sans,11"
set output out
set datafile separator "\t"
set datafile commentschars "#"
# the unit of a column from its name: *_deg -> deg, *_m -> m, *_min -> min
unit(c) = (strstrt(c, "_deg") == strlen(c) - 3 && strlen(c) > 4) ? "deg" : \
          (strlen(c) > 2 && c[strlen(c)-1:strlen(c)] eq "_m") ? "m" : \
          (strlen(c) > 4 && c[strlen(c)-3:strlen(c)] eq "_min") ? "min" : ""
label(c) = (unit(c) eq "") ? c : sprintf("%s [%s]", c, unit(c))
xlab = exists("xlabel") ? xlabel : (x eq "theta_deg") ? "true anomaly theta [deg]" : label(x)
if (exists("xmin") && exists("xmax")) { set xrange [xmin:xmax] }
set grid
set key off
set format y "%.3g"
# room for the title: tlines lines of ~17 px (the number of title and note lines)
if (!exists("tlines")) tlines = (note eq "") ? 1 : 2
top = 1.0 - (25.0 + 17.0 * tlines) / height
set multiplot layout n, 1 title (note eq "" ? title : title . "\n" . note) margins 0.12, 0.97, 0.085, top spacing 0, 0.025
do for [i = 1:n] {
  c = word(cols, i)
  lab = sprintf("label%d", i)
  set ylabel (exists(lab) ? value(lab) : label(c))
  sc = sprintf("scale%d", i)
  k = exists(sc) ? value(sc) : 1.0
  if (i == n) { set xlabel xlab; set format x "%g" } else { unset xlabel; set format x "" }
  plot in using x:(k * column(c)) with lines lw 1.5 lc rgb "#1f4e9c"
}
unset multiplot
