set terminal pngcairo size 1240,500 font 'Sans,10'
set output 'results/paper/figures/.learner_paths_env1.tmp.png'
set multiplot layout 1,3 title 'Final paths of the learners, env1 (top view; every seed)'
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
set title 'sac (landed: 2 of 3 seeds)'
set ylabel 'y [m]'
plot 'results/paper/cells/sac/env1/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1', 'results/paper/cells/sac/env1/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2', 'results/paper/cells/sac/env1/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3, no landing'
set title 'ddpg (landed: 1 of 3 seeds)'
unset ylabel
plot 'results/paper/cells/ddpg/env1/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1, no landing', 'results/paper/cells/ddpg/env1/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2, no landing', 'results/paper/cells/ddpg/env1/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3'
set title 'sacher (landed: 3 of 3 seeds)'
unset ylabel
plot 'results/paper/cells/sacher/env1/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1', 'results/paper/cells/sacher/env1/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2', 'results/paper/cells/sacher/env1/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3'
unset multiplot

unset output
