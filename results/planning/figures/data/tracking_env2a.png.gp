set terminal pngcairo size 860,560 font 'Sans,10'
set output 'results/planning/figures/.tracking_env2a.tmp.png'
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
set yrange [1e-7:0.1]
plot 'results/planning/cells/ompl-rrt/env2a/seed-0/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#1f77b4' title 'ompl-rrt', 'results/planning/cells/ompl-sst/env2a/seed-0/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#d62728' title 'ompl-sst', 'results/planning/cells/ompl-kpiece1/env2a/seed-0/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#2ca02c' title 'ompl-kpiece1', 'results/planning/cells/ompl-est/env2a/seed-0/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#9467bd' title 'ompl-est', 'results/planning/cells/ompl-pdst/env2a/seed-0/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#ff7f0e' title 'ompl-pdst', 'results/planning/cells/dubins-rrtstar/env2a/seed-0/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#17becf' title 'dubins-rrtstar', 'results/planning/cells/nlopt-slsqp/env2a/seed-0/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#7f7f7f' title 'nlopt-slsqp', 'results/planning/cells/nlopt-mma/env2a/seed-0/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#bcbd22' title 'nlopt-mma', 'results/planning/cells/nlopt-cobyla/env2a/seed-0/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#000000' title 'nlopt-cobyla'
unset logscale y
set yrange [0:*]
set format y '%g'
set ylabel '|yaw error| [rad]'
set xlabel 'time [s]'
plot 'results/planning/cells/ompl-rrt/env2a/seed-0/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#1f77b4' notitle, 'results/planning/cells/ompl-sst/env2a/seed-0/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#d62728' notitle, 'results/planning/cells/ompl-kpiece1/env2a/seed-0/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#2ca02c' notitle, 'results/planning/cells/ompl-est/env2a/seed-0/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#9467bd' notitle, 'results/planning/cells/ompl-pdst/env2a/seed-0/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#ff7f0e' notitle, 'results/planning/cells/dubins-rrtstar/env2a/seed-0/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#17becf' notitle, 'results/planning/cells/nlopt-slsqp/env2a/seed-0/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#7f7f7f' notitle, 'results/planning/cells/nlopt-mma/env2a/seed-0/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#bcbd22' notitle, 'results/planning/cells/nlopt-cobyla/env2a/seed-0/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#000000' notitle
unset multiplot

unset output
