set terminal pngcairo size 840,500 font 'Sans,10'
set output 'results/policy-average/figures/.learner_paths_env1.tmp.png'
set multiplot layout 1,2 title 'Final paths of the learners, env1 (top view; every seed)'
set size ratio -1
set grid
set xlabel 'x [m]'
set ylabel 'y [m]'
set xrange [-10:25]
set yrange [-10:25]
set object 1 rectangle from -0.2,-0.2 to 0.2,0.2 fc rgb '#40a040' fs solid 0.8 noborder
set label 1 'start' at 20,20 offset 1,0.5
set label 2 'landing' at 0,0 offset 1,-0.8
set key outside below font ',9'
set datafile separator ','
set title 'sacher-avg (landed: 1 of 1 seed)'
set ylabel 'y [m]'
plot 'results/policy-average/cells/sacher-avg/env1/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1'
set title 'sacher (landed: 0 of 1 seed)'
unset ylabel
plot 'results/policy-average/cells/sacher/env1/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1, no landing'
unset multiplot

unset output
