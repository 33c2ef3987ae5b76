set terminal svg size 4440,500 dynamic font 'Sans,10'
set output 'results/obstacles/figures/.learner_paths_env2b.tmp.svg'
set multiplot layout 1,11 title 'Final paths of the learners, env2b (top view; every seed)'
set size ratio -1
set grid
set xlabel 'x [m]'
set ylabel 'y [m]'
set xrange [-5:25]
set yrange [-15:25]
set object 1 circle at 4,4 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 2 circle at 4,4 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 3 circle at 4,8 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 4 circle at 4,8 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 5 circle at 4,12 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 6 circle at 4,12 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 7 circle at 4,16 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 8 circle at 4,16 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 9 circle at 8,4 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 10 circle at 8,4 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 11 circle at 8,8 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 12 circle at 8,8 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 13 circle at 8,12 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 14 circle at 8,12 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 15 circle at 8,16 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 16 circle at 8,16 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 17 circle at 12,4 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 18 circle at 12,4 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 19 circle at 12,8 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 20 circle at 12,8 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 21 circle at 12,12 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 22 circle at 12,12 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 23 circle at 12,16 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 24 circle at 12,16 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 25 circle at 16,4 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 26 circle at 16,4 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 27 circle at 16,8 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 28 circle at 16,8 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 29 circle at 16,12 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 30 circle at 16,12 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 31 circle at 16,16 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 32 circle at 16,16 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 33 rectangle from -0.2,-0.2 to 0.2,0.2 fc rgb '#40a040' fs solid 0.8 noborder
set label 1 'start' at 20,20 offset 1,0.5
set label 2 'landing' at 0,0 offset 1,-0.8
set key outside below font ',9'
set datafile separator ','
set title 'sacher+nlopt-slsqp (landed: 2 of 2 seeds)'
set ylabel 'y [m]'
plot 'results/obstacles/cells/sacher+nlopt-slsqp/env2b/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1', 'results/obstacles/cells/sacher+nlopt-slsqp/env2b/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2'
set title 'sacher+nlopt-slsqp-lr-decay (landed: 3 of 3 seeds)'
unset ylabel
plot 'results/obstacles/cells/sacher+nlopt-slsqp-lr-decay/env2b/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1', 'results/obstacles/cells/sacher+nlopt-slsqp-lr-decay/env2b/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2', 'results/obstacles/cells/sacher+nlopt-slsqp-lr-decay/env2b/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3'
set title 'sacher+ompl-rrt (landed: 3 of 3 seeds)'
unset ylabel
plot 'results/obstacles/cells/sacher+ompl-rrt/env2b/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1', 'results/obstacles/cells/sacher+ompl-rrt/env2b/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2', 'results/obstacles/cells/sacher+ompl-rrt/env2b/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3'
set title 'sacher+nlopt-slsqp-landing-bonus (landed: 1 of 1 seed)'
unset ylabel
plot 'results/obstacles/cells/sacher+nlopt-slsqp-landing-bonus/env2b/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1'
set title 'sacher+nlopt-slsqp-average-explores (landed: 1 of 1 seed)'
unset ylabel
plot 'results/obstacles/cells/sacher+nlopt-slsqp-average-explores/env2b/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1'
set title 'sacher+nlopt-slsqp-landing-centring (landed: 1 of 1 seed)'
unset ylabel
plot 'results/obstacles/cells/sacher+nlopt-slsqp-landing-centring/env2b/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1'
set title 'sacher+nlopt-slsqp-jittered-starts (landed: 1 of 1 seed)'
unset ylabel
plot 'results/obstacles/cells/sacher+nlopt-slsqp-jittered-starts/env2b/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1'
set title 'sacher+nlopt-slsqp-normalized-critics (landed: 3 of 3 seeds)'
unset ylabel
plot 'results/obstacles/cells/sacher+nlopt-slsqp-normalized-critics/env2b/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1', 'results/obstacles/cells/sacher+nlopt-slsqp-normalized-critics/env2b/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2', 'results/obstacles/cells/sacher+nlopt-slsqp-normalized-critics/env2b/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3'
set title 'sac+nlopt-slsqp-normalized-critics (landed: 3 of 3 seeds)'
unset ylabel
plot 'results/obstacles/cells/sac+nlopt-slsqp-normalized-critics/env2b/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1', 'results/obstacles/cells/sac+nlopt-slsqp-normalized-critics/env2b/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2', 'results/obstacles/cells/sac+nlopt-slsqp-normalized-critics/env2b/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3'
set title 'sac (landed: 0 of 3 seeds)'
unset ylabel
plot 'results/obstacles/../paper/cells/sac/env2b/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1, no landing', 'results/obstacles/../paper/cells/sac/env2b/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2, no landing', 'results/obstacles/../paper/cells/sac/env2b/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3, no landing'
set title 'sacher (landed: 0 of 3 seeds)'
unset ylabel
plot 'results/obstacles/../paper/cells/sacher/env2b/seed-1/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#1f77b4' title 'seed 1, no landing', 'results/obstacles/../paper/cells/sacher/env2b/seed-2/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#d62728' title 'seed 2, no landing', 'results/obstacles/../paper/cells/sacher/env2b/seed-3/train/path.csv' using 'x':'y' with lines lw 2 lc rgb '#2ca02c' title 'seed 3, no landing'
unset multiplot

unset output
