set terminal svg size 860,560 dynamic font 'Sans,10'
set output 'results/obstacles/figures/.tracking_env2a.tmp.svg'
set datafile separator ','
set grid
set key outside right top
set lmargin at screen 0.1
set rmargin at screen 0.78
set multiplot layout 2,1 title 'Tracking errors of the hexarotor, env2a (lowest seed of each method; position errors under 1e-7 m drawn at 1e-7)'
set ylabel 'position error [m]'
unset xlabel
set logscale y
set format y '10^{%L}'
set yrange [1e-7:10]
plot 'results/obstacles/cells/sacher+nlopt-slsqp-env2a/env2a/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#9467bd' title 'sacher+nlopt-slsqp-env2a', 'results/obstacles/../paper/cells/sac/env2a/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#d62728' title 'sac', 'results/obstacles/../paper/cells/sacher/env2a/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#2ca02c' title 'sacher'
unset logscale y
set yrange [0:*]
set format y '%g'
set ylabel '|yaw error| [rad]'
set xlabel 'time [s]'
plot 'results/obstacles/cells/sacher+nlopt-slsqp-env2a/env2a/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#9467bd' notitle, 'results/obstacles/../paper/cells/sac/env2a/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#d62728' notitle, 'results/obstacles/../paper/cells/sacher/env2a/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#2ca02c' notitle
unset multiplot

unset output
