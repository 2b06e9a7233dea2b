# Chapter 4 response: the librations and the plates' free rotations against the true anomaly.
#   gnuplot -e "in='run.tsv'; out='fig4-02.png'; title='Figure 4-2'; cols='yaw_deg roll_deg pitch_deg alpha1_z_deg alpha2_z_deg'" scripts/ch4.gp
if (!exists("cols")) cols = "yaw_deg roll_deg pitch_deg"
if (!exists("dir")) dir = "scripts/"
load dir . "stacked.gp"
