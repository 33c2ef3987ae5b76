set terminal pngcairo size 900,600 font 'Sans,10'
set output 'results/generalisation/figures/.paths_env1-random.tmp.png'
set title 'Paths, env1-random (top view; lowest seed of each method)'
set size ratio -1
set grid
set xlabel 'x [m]'
set ylabel 'y [m]'
set xrange [-5:25]
set yrange [-5:25]
set object 1 rectangle from 0.8,0.8 to 1.2,1.2 fc rgb '#40a040' fs solid 0.8 noborder
set label 1 'start' at 16,16 offset 1,0.5
set label 2 'landing' at 1,1 offset 1,-0.8
set key outside right top font ',9'
set datafile separator ','
plot 'results/generalisation/cells/sacher/env1-random/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'sacher', 'results/generalisation/cells/sac/env1-random/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'sac', 'results/generalisation/cells/sacher-future-gf/env1-random/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'sacher-future-gf', 'results/generalisation/cells/nlopt-slsqp/env1-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#ff7f0e' title 'nlopt-slsqp', 'results/generalisation/cells/ompl-sst/env1-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#17becf' title 'ompl-sst', 'results/generalisation/cells/dubins-bitstar/env1-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#8c564b' title 'dubins-bitstar', 'results/generalisation/cells/ompl-sst-0.05/env1-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#e377c2' title 'ompl-sst-0.05', 'results/generalisation/cells/ompl-sst-0.2/env1-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#7f7f7f' title 'ompl-sst-0.2', 'results/generalisation/cells/ompl-sst-1/env1-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#bcbd22' title 'ompl-sst-1'

unset output
