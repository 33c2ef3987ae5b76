set terminal pngcairo size 900,600 font 'Sans,10'
set output 'results/policy-average/figures/.paths_env1.tmp.png'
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
plot 'results/policy-average/cells/sacher-avg/env1/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'sacher-avg', 'results/policy-average/cells/sacher/env1/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'sacher, no landing'

unset output
