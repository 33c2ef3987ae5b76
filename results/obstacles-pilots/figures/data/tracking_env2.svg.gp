set terminal svg size 860,560 dynamic font 'Sans,10'
set output 'results/obstacles-pilots/figures/.tracking_env2.tmp.svg'
set datafile separator ','
set grid
set key outside right top
set lmargin at screen 0.1
set rmargin at screen 0.78
set multiplot layout 2,1 title 'Tracking errors of the hexarotor, env2 (lowest seed of each method; position errors under 1e-7 m drawn at 1e-7)'."\n".'not drawn (lowest seed > 1, no tracking kept): sacher+nlopt-slsqp-slow-average, sacher+nlopt-slsqp-lr-decay'
set ylabel 'position error [m]'
unset xlabel
set logscale y
set format y '10^{%L}'
set yrange [1e-7:0.01]
plot 'results/obstacles-pilots/../obstacles/cells/sacher+nlopt-slsqp/env2/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#2ca02c' title 'sacher+nlopt-slsqp'
unset logscale y
set yrange [0:*]
set format y '%g'
set ylabel '|yaw error| [rad]'
set xlabel 'time [s]'
plot 'results/obstacles-pilots/../obstacles/cells/sacher+nlopt-slsqp/env2/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#2ca02c' notitle
unset multiplot

unset output
