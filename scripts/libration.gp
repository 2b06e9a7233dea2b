# The libration triplet: yaw, roll and pitch against the true anomaly, three stacked panels.
#   gnuplot -e "in='out/runs/ch6/sfu/fig6-06a.tsv'; out='fig.png'; title='Figure 6-6(a)'" scripts/libration.gp
if (!exists("cols")) cols = "yaw_deg roll_deg pitch_deg"
if (!exists("dir")) dir = "scripts/"
load dir . "stacked.gp"
