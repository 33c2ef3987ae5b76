set terminal svg size 860,560 dynamic font 'Sans,10'
set output 'results/generalisation/figures/.tracking_env1-random.tmp.svg'
set datafile separator ','
set grid
set key outside right top
set lmargin at screen 0.1
set rmargin at screen 0.78
set multiplot layout 2,1 title 'Tracking errors of the hexarotor, env1-random (lowest seed of each method; position errors under 1e-7 m drawn at 1e-7)'
set ylabel 'position error [m]'
unset xlabel
set logscale y
set format y '10^{%L}'
set yrange [1e-7:0.01]
plot 'results/generalisation/cells/sacher/env1-random/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#1f77b4' title 'sacher', 'results/generalisation/cells/sac/env1-random/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#d62728' title 'sac', 'results/generalisation/cells/sacher-future-gf/env1-random/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#2ca02c' title 'sacher-future-gf', 'results/generalisation/cells/nlopt-slsqp/env1-random/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#ff7f0e' title 'nlopt-slsqp', 'results/generalisation/cells/ompl-sst/env1-random/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#17becf' title 'ompl-sst', 'results/generalisation/cells/dubins-bitstar/env1-random/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#8c564b' title 'dubins-bitstar', 'results/generalisation/cells/ompl-sst-0.05/env1-random/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#e377c2' title 'ompl-sst-0.05', 'results/generalisation/cells/ompl-sst-0.2/env1-random/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#7f7f7f' title 'ompl-sst-0.2', 'results/generalisation/cells/ompl-sst-1/env1-random/seed-1/eval/tracking.csv' using (column('t')):((abs(column('pos_error'))) > 1e-7 ? (abs(column('pos_error'))) : 1e-7) with lines lw 1.5 lc rgb '#bcbd22' title 'ompl-sst-1'
unset logscale y
set yrange [0:*]
set format y '%g'
set ylabel '|yaw error| [rad]'
set xlabel 'time [s]'
plot 'results/generalisation/cells/sacher/env1-random/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#1f77b4' notitle, 'results/generalisation/cells/sac/env1-random/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#d62728' notitle, 'results/generalisation/cells/sacher-future-gf/env1-random/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#2ca02c' notitle, 'results/generalisation/cells/nlopt-slsqp/env1-random/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#ff7f0e' notitle, 'results/generalisation/cells/ompl-sst/env1-random/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#17becf' notitle, 'results/generalisation/cells/dubins-bitstar/env1-random/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#8c564b' notitle, 'results/generalisation/cells/ompl-sst-0.05/env1-random/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#e377c2' notitle, 'results/generalisation/cells/ompl-sst-0.2/env1-random/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#7f7f7f' notitle, 'results/generalisation/cells/ompl-sst-1/env1-random/seed-1/eval/tracking.csv' using (column('t')):(abs(column('yaw_error'))) with lines lw 1.5 lc rgb '#bcbd22' notitle
unset multiplot

unset output
