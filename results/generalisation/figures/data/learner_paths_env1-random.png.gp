set terminal pngcairo size 1240,500 font 'Sans,10'
set output 'results/generalisation/figures/.learner_paths_env1-random.tmp.png'
set multiplot layout 1,3 title 'Final paths of the learners, env1-random (top view; every seed)'
set size ratio -1
set grid
set xlabel 'x [m]'
set ylabel 'y [m]'
set xrange [-5:25]
set yrange [-5:25]
set object 1 rectangle from 0.8,0.8 to 1.2,1.2 fc rgb '#40a040' fs solid 0.8 noborder
set label 1 'start' at 16,16 offset 1,0.5
set label 2 'landing' at 1,1 offset 1,-0.8
set key outside below font ',9'
set datafile separator ','
set title 'sacher (landed: 3 of 3 seeds)'
set ylabel 'y [m]'
plot 'results/generalisation/cells/sacher/env1-random/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1', 'results/generalisation/cells/sacher/env1-random/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2', 'results/generalisation/cells/sacher/env1-random/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3'
set title 'sac (landed: 2 of 3 seeds)'
unset ylabel
plot 'results/generalisation/cells/sac/env1-random/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1', 'results/generalisation/cells/sac/env1-random/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2', 'results/generalisation/cells/sac/env1-random/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3, no landing'
set title 'sacher-future-gf (landed: 3 of 3 seeds)'
unset ylabel
plot 'results/generalisation/cells/sacher-future-gf/env1-random/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1', 'results/generalisation/cells/sacher-future-gf/env1-random/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2', 'results/generalisation/cells/sacher-future-gf/env1-random/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3'
unset multiplot

unset output
