set terminal pngcairo size 900,600 font 'Sans,10'
set output 'results/planning/figures/.paths_env1.tmp.png'
set title 'Paths, env1 (top view; lowest seed of each method)'
set size ratio -1
set grid
set xlabel 'x [m]'
set ylabel 'y [m]'
set xrange [-5:25]
set yrange [-5:25]
set object 1 rectangle from -0.2,-0.2 to 0.2,0.2 fc rgb '#40a040' fs solid 0.8 noborder
set label 1 'start' at 20,20 offset 1,0.5
set label 2 'landing' at 0,0 offset 1,-0.8
set key outside right top font ',9'
set datafile separator ','
plot 'results/planning/cells/ompl-rrt/env1/seed-0/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'ompl-rrt', 'results/planning/cells/ompl-sst/env1/seed-0/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'ompl-sst', 'results/planning/cells/ompl-kpiece1/env1/seed-0/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'ompl-kpiece1', 'results/planning/cells/ompl-est/env1/seed-0/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#9467bd' title 'ompl-est', 'results/planning/cells/ompl-pdst/env1/seed-0/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#ff7f0e' title 'ompl-pdst', 'results/planning/cells/dubins-rrtstar/env1/seed-0/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#17becf' title 'dubins-rrtstar', 'results/planning/cells/dubins-bitstar/env1/seed-0/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#8c564b' title 'dubins-bitstar', 'results/planning/cells/dubins-abitstar/env1/seed-0/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#e377c2' title 'dubins-abitstar', 'results/planning/cells/nlopt-slsqp/env1/seed-0/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#7f7f7f' title 'nlopt-slsqp', 'results/planning/cells/nlopt-mma/env1/seed-0/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#bcbd22' title 'nlopt-mma', 'results/planning/cells/nlopt-cobyla/env1/seed-0/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#000000' title 'nlopt-cobyla'

unset output
