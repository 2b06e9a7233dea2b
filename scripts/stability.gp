# Stability chart from `dsdsa-equilibria FILE --chart KEY1=A:B:N KEY2=C:D:M` (columns KEY1 KEY2
# valid found k_stable linear_stable min_k_eigenvalue orientation_drift): left, the verdict at
# each grid point; right, the smallest eigenvalue of the stiffness matrix K.
#   gnuplot -e "in='chart.tsv'; out='chart-a.png'; title='...'" scripts/stability.gp
# Optional: xlabel, ylabel (default: the two key names from the header).
if (!exists("in") || !exists("out")) { print "stability.gp: set in='TABLE' and out='PNG'"; exit status 2 }
if (!exists("title")) title = in
set terminal pngcairo noenhanced size 1400, 650 font "Sans,11"
set output out
set datafile separator "\t"
set key autotitle columnhead
# The table name goes to awk through the shell, in single quotes: refuse one inside it.
if (strstrt(in, "'") > 0) { print "stability.gp: the table name may not contain a single quote"; exit status 2 }
if (!exists("xlabel")) { xlabel = system(sprintf("awk -F'\t' '!/^#/ {print $1; exit}' '%s'", in)) }
if (!exists("ylabel")) { ylabel = system(sprintf("awk -F'\t' '!/^#/ {print $2; exit}' '%s'", in)) }
withunit(k) = (strlen(k) > 5 && k[strlen(k)-3:strlen(k)] eq "kgm2") ? k . " [kg m^2]" : \
              (strlen(k) > 2 && k[strlen(k)-1:strlen(k)] eq "_m") ? k . " [m]" : k
xlabel = withunit(xlabel)
ylabel = withunit(ylabel)
stats in using 7 nooutput
cbmax = (abs(STATS_min) > abs(STATS_max)) ? abs(STATS_min) : abs(STATS_max)
if (cbmax == 0) cbmax = 1
set multiplot layout 1, 2 title title
set xlabel xlabel
set ylabel ylabel
set grid front
set key outside bottom center horizontal
set title "verdict of the nominal equilibrium"
plot in using (column(3) == 0 ? column(1) : NaN):2 with points pt 5 ps 1.2 lc rgb "#bbbbbb" title "rejected", \
     in using ((column(3) != 0 && column(5) == 1) ? column(1) : NaN):2 with points pt 5 ps 1.2 lc rgb "#2a9d2a" title "stable by K", \
     in using ((column(3) != 0 && column(5) == 0 && column(6) == 1) ? column(1) : NaN):2 with points pt 5 ps 1.2 lc rgb "#e0a800" title "linearly stable only", \
     in using ((column(3) != 0 && column(5) == 0 && column(6) == 0) ? column(1) : NaN):2 with points pt 5 ps 1.2 lc rgb "#c0392b" title "unstable"
set title "smallest eigenvalue of K (min_k_eigenvalue)"
set palette defined (-1 "#c0392b", 0 "white", 1 "#2a9d2a")
set cbrange [-cbmax:cbmax]
set key off
plot in using 1:2:(column(3) != 0 ? column(7) : NaN) with points pt 5 ps 1.2 palette notitle
unset multiplot
