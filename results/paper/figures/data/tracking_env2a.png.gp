set terminal pngcairo size 860,560 font 'Sans,10'
set output 'results/paper/figures/.tracking_env2a.tmp.png'
set datafile separator ','
set grid
set key outside right top
set lmargin at screen 0.1
set rmargin at screen 0.78
set multiplot layout 2,1 title 'Tracking errors of the hexarotor, env2a (position errors under 1e-7 m drawn at 1e-7)'
set ylabel 'position error [m]'
unset xlabel
set logscale y
set format y '10^{%L}'
set yrange [1e-7:10]
plot 'results/paper/cells/sac/env2a/seed-1/eval/tracking.csv' using (column('t')):((column('pos_error')) > 1e-7 ? (column('pos_error')) : 1e-7) with lines lw 1.5 lc rgb '#1f77b4' title 'sac', 'results/paper/cells/ddpg/env2a/seed-1/eval/tracking.csv' using (column('t')):((column('pos_error')) > 1e-7 ? (column('pos_error')) : 1e-7) with lines lw 1.5 lc rgb '#d62728' title 'ddpg', 'results/paper/cells/ompl-rrt/env2a/seed-1/eval/tracking.csv' using (column('t')):((column('pos_error')) > 1e-7 ? (column('pos_error')) : 1e-7) with lines lw 1.5 lc rgb '#2ca02c' title 'ompl-rrt', 'results/paper/cells/ompl-sst/env2a/seed-1/eval/tracking.csv' using (column('t')):((column('pos_error')) > 1e-7 ? (column('pos_error')) : 1e-7) with lines lw 1.5 lc rgb '#9467bd' title 'ompl-sst', 'results/paper/cells/ompl-kpiece1/env2a/seed-1/eval/tracking.csv' using (column('t')):((column('pos_error')) > 1e-7 ? (column('pos_error')) : 1e-7) with lines lw 1.5 lc rgb '#ff7f0e' title 'ompl-kpiece1', 'results/paper/cells/ompl-est/env2a/seed-1/eval/tracking.csv' using (column('t')):((column('pos_error')) > 1e-7 ? (column('pos_error')) : 1e-7) with lines lw 1.5 lc rgb '#17becf' title 'ompl-est', 'results/paper/cells/ompl-pdst/env2a/seed-1/eval/tracking.csv' using (column('t')):((column('pos_error')) > 1e-7 ? (column('pos_error')) : 1e-7) with lines lw 1.5 lc rgb '#8c564b' title 'ompl-pdst', 'results/paper/cells/dubins-rrtstar/env2a/seed-1/eval/tracking.csv' using (column('t')):((column('pos_error')) > 1e-7 ? (column('pos_error')) : 1e-7) with lines lw 1.5 lc rgb '#e377c2' title 'dubins-rrtstar', 'results/paper/cells/nlopt-slsqp/env2a/seed-1/eval/tracking.csv' using (column('t')):((column('pos_error')) > 1e-7 ? (column('pos_error')) : 1e-7) with lines lw 1.5 lc rgb '#7f7f7f' title 'nlopt-slsqp', 'results/paper/cells/nlopt-mma/env2a/seed-1/eval/tracking.csv' using (column('t')):((column('pos_error')) > 1e-7 ? (column('pos_error')) : 1e-7) with lines lw 1.5 lc rgb '#bcbd22' title 'nlopt-mma'
unset logscale y
set format y '%g'
set ylabel 'yaw error [rad]'
set xlabel 'time [s]'
plot 'results/paper/cells/sac/env2a/seed-1/eval/tracking.csv' using (column('t')):(column('yaw_error')) with lines lw 1.5 lc rgb '#1f77b4' notitle, 'results/paper/cells/ddpg/env2a/seed-1/eval/tracking.csv' using (column('t')):(column('yaw_error')) with lines lw 1.5 lc rgb '#d62728' notitle, 'results/paper/cells/ompl-rrt/env2a/seed-1/eval/tracking.csv' using (column('t')):(column('yaw_error')) with lines lw 1.5 lc rgb '#2ca02c' notitle, 'results/paper/cells/ompl-sst/env2a/seed-1/eval/tracking.csv' using (column('t')):(column('yaw_error')) with lines lw 1.5 lc rgb '#9467bd' notitle, 'results/paper/cells/ompl-kpiece1/env2a/seed-1/eval/tracking.csv' using (column('t')):(column('yaw_error')) with lines lw 1.5 lc rgb '#ff7f0e' notitle, 'results/paper/cells/ompl-est/env2a/seed-1/eval/tracking.csv' using (column('t')):(column('yaw_error')) with lines lw 1.5 lc rgb '#17becf' notitle, 'results/paper/cells/ompl-pdst/env2a/seed-1/eval/tracking.csv' using (column('t')):(column('yaw_error')) with lines lw 1.5 lc rgb '#8c564b' notitle, 'results/paper/cells/dubins-rrtstar/env2a/seed-1/eval/tracking.csv' using (column('t')):(column('yaw_error')) with lines lw 1.5 lc rgb '#e377c2' notitle, 'results/paper/cells/nlopt-slsqp/env2a/seed-1/eval/tracking.csv' using (column('t')):(column('yaw_error')) with lines lw 1.5 lc rgb '#7f7f7f' notitle, 'results/paper/cells/nlopt-mma/env2a/seed-1/eval/tracking.csv' using (column('t')):(column('yaw_error')) with lines lw 1.5 lc rgb '#bcbd22' notitle
unset multiplot

unset output
