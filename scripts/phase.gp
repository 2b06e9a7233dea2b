# Tip-deflection phase plot of one appendage: the tip deflection along x_i against that along
# y_i (thesis Figures 6-28(c), 6-30(b), 6-33). For a first mode the tip deflection is 2 u.
#   gnuplot -e "in='run.tsv'; out='fig6-28c.png'; title='...'; xcol='u1_x1_m'; ycol='u1_y1_m'" scripts/phase.gp
# Optional: scale=2 (tip deflection = scale * modal coordinate; 200 for cm), note='...',
#           xlabel, ylabel (the axes' labels).
if (!exists("in") || !exists("out")) { print "phase.gp: set in='TABLE' and out='PNG'"; exit status 2 }
if (!exists("xcol")) xcol = "u1_x1_m"
if (!exists("ycol")) ycol = "u1_y1_m"
if (!exists("scale")) scale = 2.0
if (!exists("title")) title = in
if (!exists("note")) note = ""
set terminal pngcairo noenhanced size 900, 800 font "Sans,11"
set output out
set datafile separator "\t"
set title (note eq "" ? title : title . "\n" . note)
set xlabel (exists("xlabel") ? xlabel : sprintf("tip deflection %g x %s [m]", scale, xcol))
set ylabel (exists("ylabel") ? ylabel : sprintf("tip deflection %g x %s [m]", scale, ycol))
set grid

set key outside bottom center horizontal
set format x "%.3g"
set format y "%.3g"
plot in using (scale * column(xcol)):(scale * column(ycol)) with lines lw 1 lc rgb "#1f4e9c" title "tip path", \
     in every ::0::0 using (scale * column(xcol)):(scale * column(ycol)) with points pt 7 ps 1.5 lc rgb "#2a9d2a" title "start"
