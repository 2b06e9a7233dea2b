# Floquet chart from `dsdsa-equilibria FILE --periodic --chart KEY1=A:B:N KEY2=C:D:M` (beyond the
# thesis, issue 17; columns KEY1 KEY2 valid found converged eccentricity_reached
# max_abs_multiplier floquet_stable ...): left, the Floquet verdict of the periodic solution
# grown from the nominal equilibrium at each grid point; right, log10 of its largest
# multiplier modulus.
#   gnuplot -e "in='floquet.tsv'; out='floquet.png'; title='...'" scripts/floquet-chart.gp
# Optional: xlabel, ylabel (default: the key names); kj2, kj3 (with KEY1 = central_body.j1_kgm2):
# plot the inertia ratio K = (J2 - J1)/J3 on x instead of J1.
if (!exists("in") || !exists("out")) { print "floquet-chart.gp: set in='TABLE' and out='PNG'"; exit status 2 }
if (!exists("title")) title = in
set terminal pngcairo noenhanced size 1400, 650 font "Sans,11"
set output out
set datafile separator "\t"
set key autotitle columnhead
# The table name goes to awk through the shell, in single quotes: refuse one inside it.
if (strstrt(in, "'") > 0) { print "floquet-chart.gp: the table name may not contain a single quote"; exit status 2 }
if (!exists("xlabel")) { xlabel = system(sprintf("awk -F'\t' '!/^#/ {print $1; exit}' '%s'", in)) }
if (!exists("ylabel")) { ylabel = system(sprintf("awk -F'\t' '!/^#/ {print $2; exit}' '%s'", in)) }
ratio = exists("kj2") && exists("kj3")
if (ratio) { xlabel = "K = (J2 - J1)/J3" }
x(v) = ratio ? (kj2 - v) / kj3 : v
set multiplot layout 1, 2 title title
set xlabel xlabel
set ylabel ylabel
set grid front
set key outside bottom center horizontal
set title "Floquet verdict of the periodic solution (|multiplier| <= 1 + 1e-6: stable)"
plot in using (column(3) == 0 ? x(column(1)) : NaN):2 with points pt 5 ps 1.6 lc rgb "#dddddd" title "rejected", \
     in using ((column(3) != 0 && column(5) == 0) ? x(column(1)) : NaN):2 with points pt 5 ps 1.6 lc rgb "#888888" title "not continued", \
     in using ((column(5) == 1 && column(8) == 1) ? x(column(1)) : NaN):2 with points pt 5 ps 1.6 lc rgb "#2a9d2a" title "stable", \
     in using ((column(5) == 1 && column(8) == 0) ? x(column(1)) : NaN):2 with points pt 5 ps 1.6 lc rgb "#c0392b" title "unstable"
set title "log10 of the largest multiplier modulus (max_abs_multiplier)"
set palette defined (0 "white", 0.1 "#f6c6b8", 1 "#c0392b", 2 "#5a0f08")
set cbrange [0:2]
set key off
plot in using (x(column(1))):2:(column(5) == 1 ? log10(column(7)) : NaN) with points pt 5 ps 1.6 palette notitle
unset multiplot
