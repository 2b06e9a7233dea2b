# Beyond the thesis: a controlled run's attitude (yaw, roll, pitch) and the control torque on
# the central body (torque_x_nm, torque_y_nm, torque_z_nm), stacked against the true anomaly.
#   gnuplot -e "in='out/runs/beyond/fig6-21a-computed-torque.tsv'; out='fig.png'; title='...'" scripts/control.gp
if (!exists("cols")) cols = "yaw_deg roll_deg pitch_deg torque_x_nm torque_y_nm torque_z_nm"
if (!exists("dir")) dir = "scripts/"
load dir . "stacked.gp"
