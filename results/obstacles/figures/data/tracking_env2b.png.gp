set terminal pngcairo size 860,560 font 'Sans,10'
set output 'results/obstacles/figures/.tracking_env2b.tmp.png'
set datafile separator ','
set grid
set key outside right top
set lmargin at screen 0.1
set rmargin at screen 0.78
set multiplot layout 2,1 title 'Tracking errors of the hexarotor, env2b (lowest seed of each method; position errors under 1e-7 m drawn at 1e-7)'
set ylabel 'position error [m]'
unset xlabel
set logscale y
set format y '10^{%L}'
set yrange [1e-7:0.1]
plot 'results/obstacles/cells/sacher+nlopt-slsqp/env2b/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#1f77b4' title 'sacher+nlopt-slsqp', 'results/obstacles/cells/sacher+nlopt-slsqp-lr-decay/env2b/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#d62728' title 'sacher+nlopt-slsqp-lr-decay', 'results/obstacles/cells/sacher+ompl-rrt/env2b/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#2ca02c' title 'sacher+ompl-rrt', 'results/obstacles/cells/sacher+nlopt-slsqp-landing-bonus/env2b/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#8c564b' title 'sacher+nlopt-slsqp-landing-bonus', 'results/obstacles/cells/sacher+nlopt-slsqp-average-explores/env2b/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#e377c2' title 'sacher+nlopt-slsqp-average-explores', 'results/obstacles/cells/sacher+nlopt-slsqp-landing-centring/env2b/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#7f7f7f' title 'sacher+nlopt-slsqp-landing-centring', 'results/obstacles/cells/sacher+nlopt-slsqp-jittered-starts/env2b/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#aec7e8' title 'sacher+nlopt-slsqp-jittered-starts', 'results/obstacles/../paper/cells/sac/env2b/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#1f77b4' title 'sac', 'results/obstacles/../paper/cells/sacher/env2b/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#d62728' title 'sacher'
unset logscale y
set yrange [0:*]
set format y '%g'
set ylabel '|yaw error| [rad]'
set xlabel 'time [s]'
plot 'results/obstacles/cells/sacher+nlopt-slsqp/env2b/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#1f77b4' notitle, 'results/obstacles/cells/sacher+nlopt-slsqp-lr-decay/env2b/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#d62728' notitle, 'results/obstacles/cells/sacher+ompl-rrt/env2b/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#2ca02c' notitle, 'results/obstacles/cells/sacher+nlopt-slsqp-landing-bonus/env2b/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#8c564b' notitle, 'results/obstacles/cells/sacher+nlopt-slsqp-average-explores/env2b/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#e377c2' notitle, 'results/obstacles/cells/sacher+nlopt-slsqp-landing-centring/env2b/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#7f7f7f' notitle, 'results/obstacles/cells/sacher+nlopt-slsqp-jittered-starts/env2b/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#aec7e8' notitle, 'results/obstacles/../paper/cells/sac/env2b/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#1f77b4' notitle, 'results/obstacles/../paper/cells/sacher/env2b/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#d62728' notitle
unset multiplot

unset output
