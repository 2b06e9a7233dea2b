# Chapter 5 figure: the numerical solution (dots, as the thesis draws it) against Butenin's
# analytical solution (lines), pitch psi [deg] and U = 2 u1_x1 / l (the thesis' U, issue 15)
# against the true anomaly theta [deg], two stacked panels (three when the run is longer than
# the thesis' 30 deg U axis: U again over 0-30 deg).
#   gnuplot -e "num='out/runs/ch5/case1.tsv'; ana='out/runs/ch5/case1.butenin.tsv'; out='fig5-02.png'; title='Figure 5-2 ...'; len=3; xmax=360" scripts/ch5.gp
# Both tables have theta_deg, pitch_deg and u1_x1_m (metres); len is the beam's length l [m].
# Optional: note='...', every=1 (the pitch panel plots every n-th numerical row).
if (!exists("num") || !exists("ana") || !exists("out") || !exists("len")) { print "ch5.gp: set num, ana, out and len"; exit status 2 }
if (!exists("title")) title = ""
if (!exists("note")) note = ""
if (!exists("xmax")) xmax = 360
if (!exists("every")) every = 1
if (!exists("tlines")) tlines = (note eq "") ? 1 : 2
zoom = (xmax > 60) ? 1 : 0
n = 2 + zoom
height = 290 * n + 17 * tlines
set terminal pngcairo noenhanced size 900, height font "Sans,11"
set output out
set datafile separator "\t"
set datafile commentschars "#"
set grid
set key top right opaque box
set format y "%.3g"
top = 1.0 - (25.0 + 17.0 * tlines) / height
set multiplot layout n, 1 title (note eq "" ? title : title . "\n" . note) margins 0.12, 0.97, 55.0 / height, top spacing 0, 60.0 / height
set xrange [0:xmax]
set xlabel "true anomaly θ [deg]"
set ylabel "pitch ψ [deg]"
plot num every every using "theta_deg":"pitch_deg" with points pt 7 ps 0.45 lc rgb "#c0392b" title "numerical", \
     ana using "theta_deg":"pitch_deg" with lines lw 1.5 lc rgb "#1f4e9c" title "analytical (Butenin)"
set ylabel "U = 2 u1_x1 / l (tip deflection / l)"
plot num using "theta_deg":(2 * column("u1_x1_m") / len) with points pt 7 ps 0.45 lc rgb "#c0392b" title "numerical", \
     ana using "theta_deg":(2 * column("u1_x1_m") / len) with lines lw 1.5 lc rgb "#1f4e9c" title "analytical (Butenin)"
if (zoom) {
  set xrange [0:30]
  set xlabel "true anomaly θ [deg] (the thesis' U axis, 0-30 deg)"
  plot num using "theta_deg":(2 * column("u1_x1_m") / len) with points pt 7 ps 0.45 lc rgb "#c0392b" title "numerical", \
       ana using "theta_deg":(2 * column("u1_x1_m") / len) with lines lw 1.5 lc rgb "#1f4e9c" title "analytical (Butenin)"
}
unset multiplot
