set terminal pngcairo size 860,560 font 'Sans,10'
set output 'results/obstacles/figures/.tracking_env2.tmp.png'
set datafile separator ','
set grid
set key outside right top
set lmargin at screen 0.1
set rmargin at screen 0.78
set multiplot layout 2,1 title 'Tracking errors of the hexarotor, env2 (lowest seed of each method; position errors under 1e-7 m drawn at 1e-7)'
set ylabel 'position error [m]'
unset xlabel
set logscale y
set format y '10^{%L}'
set yrange [1e-7:0.01]
plot 'results/obstacles/cells/sacher+nlopt-slsqp/env2/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#1f77b4' title 'sacher+nlopt-slsqp', 'results/obstacles/cells/sacher+nlopt-slsqp-lr-decay/env2/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#d62728' title 'sacher+nlopt-slsqp-lr-decay', 'results/obstacles/cells/sacher+ompl-rrt/env2/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#2ca02c' title 'sacher+ompl-rrt', 'results/obstacles/cells/sacher+nlopt-slsqp-slow-average/env2/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#17becf' title 'sacher+nlopt-slsqp-slow-average', 'results/obstacles/cells/sacher+nlopt-slsqp-landing-bonus/env2/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#8c564b' title 'sacher+nlopt-slsqp-landing-bonus', 'results/obstacles/cells/sacher+nlopt-slsqp-goal-jitter/env2/seed-2/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#bcbd22' title 'sacher+nlopt-slsqp-goal-jitter', 'results/obstacles/cells/sacher+nlopt-slsqp-short-curriculum/env2/seed-2/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#000000' title 'sacher+nlopt-slsqp-short-curriculum', 'results/obstacles/../paper/cells/sac/env2/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#aec7e8' title 'sac', 'results/obstacles/../paper/cells/sacher/env2/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#98df8a' title 'sacher'
unset logscale y
set yrange [0:*]
set format y '%g'
set ylabel '|yaw error| [rad]'
set xlabel 'time [s]'
plot 'results/obstacles/cells/sacher+nlopt-slsqp/env2/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#1f77b4' notitle, 'results/obstacles/cells/sacher+nlopt-slsqp-lr-decay/env2/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#d62728' notitle, 'results/obstacles/cells/sacher+ompl-rrt/env2/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#2ca02c' notitle, 'results/obstacles/cells/sacher+nlopt-slsqp-slow-average/env2/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#17becf' notitle, 'results/obstacles/cells/sacher+nlopt-slsqp-landing-bonus/env2/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#8c564b' notitle, 'results/obstacles/cells/sacher+nlopt-slsqp-goal-jitter/env2/seed-2/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#bcbd22' notitle, 'results/obstacles/cells/sacher+nlopt-slsqp-short-curriculum/env2/seed-2/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#000000' notitle, 'results/obstacles/../paper/cells/sac/env2/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#aec7e8' notitle, 'results/obstacles/../paper/cells/sacher/env2/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#98df8a' notitle
unset multiplot

unset output
