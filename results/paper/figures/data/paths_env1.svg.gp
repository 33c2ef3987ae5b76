set terminal svg size 900,600 dynamic font 'Sans,10'
set output 'results/paper/figures/.paths_env1.tmp.svg'
set title 'Paths, env1 (top view; lowest seed of each method)'
set size ratio -1
set grid
set xlabel 'x [m]'
set ylabel 'y [m]'
set xrange [-10:25]
set yrange [-10:25]
set object 1 rectangle from -0.2,-0.2 to 0.2,0.2 fc rgb '#40a040' fs solid 0.8 noborder
set label 1 'start' at 20,20 offset 1,0.5
set label 2 'landing' at 0,0 offset 1,-0.8
set key outside right top font ',9'
set datafile separator ','
plot 'results/paper/cells/sac/env1/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'sac', 'results/paper/cells/ddpg/env1/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'ddpg, no landing', 'results/paper/cells/sacher/env1/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'sacher', 'results/paper/cells/ompl-rrt/env1/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#9467bd' title 'ompl-rrt', 'results/paper/cells/ompl-sst/env1/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#ff7f0e' title 'ompl-sst', 'results/paper/cells/ompl-kpiece1/env1/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#17becf' title 'ompl-kpiece1', 'results/paper/cells/ompl-est/env1/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#8c564b' title 'ompl-est', 'results/paper/cells/ompl-pdst/env1/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#e377c2' title 'ompl-pdst', 'results/paper/cells/dubins-rrtstar/env1/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#7f7f7f' title 'dubins-rrtstar', 'results/paper/cells/dubins-bitstar/env1/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#bcbd22' title 'dubins-bitstar', 'results/paper/cells/dubins-abitstar/env1/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#000000' title 'dubins-abitstar', 'results/paper/cells/nlopt-slsqp/env1/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#aec7e8' title 'nlopt-slsqp', 'results/paper/cells/nlopt-mma/env1/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#98df8a' title 'nlopt-mma', 'results/paper/cells/nlopt-cobyla/env1/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#ff9896' title 'nlopt-cobyla'

unset output
