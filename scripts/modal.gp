# Modal responses: every modal coordinate u*_m (and each deployed length l*_m) against the
# true anomaly, stacked. The column names come from the table's header; pass them in cols.
#   gnuplot -e "in='run.tsv'; out='modal.png'; title='...'; cols='u1_x1_m u2_x1_m l1_m'" scripts/modal.gp
if (!exists("cols")) { print "modal.gp: pass the modal columns, e.g. cols='u1_x1_m l1_m'"; exit status 2 }
if (!exists("dir")) dir = "scripts/"
load dir . "stacked.gp"
