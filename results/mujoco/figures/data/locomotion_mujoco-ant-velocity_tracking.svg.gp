set terminal svg size 700,640 dynamic font 'Sans,10'
set output 'results/mujoco/figures/.locomotion_mujoco-ant-velocity_tracking.tmp.svg'
set title 'Velocity tracking, mujoco:ant-velocity: training episodes of each run''s last 10 % of steps'
set grid
set xlabel 'target forward velocity v* [m/s]'
set ylabel 'mean forward velocity of the episode [m/s]'
set key below font ',9'
set size ratio -1
plot 'results/mujoco/figures/data/locomotion_mujoco-ant-velocity_tracking_sac.dat' using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.5 lc rgb '#1f77b4' title 'sac, time limit reached', 'results/mujoco/figures/data/locomotion_mujoco-ant-velocity_tracking_sac.dat' using 1:($3 != 0 ? $2 : 1/0) with points pt 6 ps 0.7 lc rgb '#1f77b4' title 'sac, fell', 'results/mujoco/figures/data/locomotion_mujoco-ant-velocity_tracking_sacher.dat' using 1:($3 == 0 ? $2 : 1/0) with points pt 7 ps 0.5 lc rgb '#9467bd' title 'sacher, time limit reached', 'results/mujoco/figures/data/locomotion_mujoco-ant-velocity_tracking_sacher.dat' using 1:($3 != 0 ? $2 : 1/0) with points pt 6 ps 0.7 lc rgb '#9467bd' title 'sacher, fell', x with lines dt 2 lw 1.5 lc rgb '#404040' title 'v = v*'

unset output
