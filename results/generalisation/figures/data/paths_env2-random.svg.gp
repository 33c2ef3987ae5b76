set terminal svg size 900,600 dynamic font 'Sans,10'
set output 'results/generalisation/figures/.paths_env2-random.tmp.svg'
set title 'Paths, env2-random (top view; lowest seed of each method)'
set size ratio -1
set grid
set xlabel 'x [m]'
set ylabel 'y [m]'
set xrange [-15:25]
set yrange [-5:25]
set object 1 circle at 5,5 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 2 circle at 5,5 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 3 circle at 5,10 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 4 circle at 5,10 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 5 circle at 5,15 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 6 circle at 5,15 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 7 circle at 10,5 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 8 circle at 10,5 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 9 circle at 10,10 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 10 circle at 10,10 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 11 circle at 10,15 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 12 circle at 10,15 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 13 circle at 15,5 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 14 circle at 15,5 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 15 circle at 15,10 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 16 circle at 15,10 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 17 circle at 15,15 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 18 circle at 15,15 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 19 rectangle from 0.8,0.8 to 1.2,1.2 fc rgb '#40a040' fs solid 0.8 noborder
set label 1 'start' at 18.25,18.25 offset 1,0.5
set label 2 'landing' at 1,1 offset 1,-0.8
set key outside right top font ',9'
set datafile separator ','
plot 'results/generalisation/cells/sacher/env2-random/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'sacher, no landing', 'results/generalisation/cells/sac/env2-random/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'sac, no landing', 'results/generalisation/cells/sacher-future-gf/env2-random/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'sacher-future-gf', 'results/generalisation/cells/sacher+nlopt-slsqp-normalized-critics/env2-random/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#9467bd' title 'sacher+nlopt-slsqp-normalized-critics, no landing, collided', 'results/generalisation/cells/nlopt-slsqp/env2-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#ff7f0e' title 'nlopt-slsqp', 'results/generalisation/cells/ompl-sst/env2-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#17becf' title 'ompl-sst', 'results/generalisation/cells/dubins-bitstar/env2-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#8c564b' title 'dubins-bitstar', 'results/generalisation/cells/ompl-sst-0.05/env2-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#e377c2' title 'ompl-sst-0.05', 'results/generalisation/cells/ompl-sst-0.2/env2-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#7f7f7f' title 'ompl-sst-0.2', 'results/generalisation/cells/ompl-sst-1/env2-random/seed-1/plan/path.csv' using 'x':'y' with lines lw 2 lc rgb '#bcbd22' title 'ompl-sst-1'

unset output
