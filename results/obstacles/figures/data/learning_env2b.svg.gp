set terminal svg size 4680,400 dynamic font 'Sans,10'
set output 'results/obstacles/figures/.learning_env2b.tmp.svg'
set multiplot layout 1,11 title "Learning curves, env2b (the lowest 2% of the mean returns lie below the axis)"."\n".'grey: the mean return over seeds; colour: its 20-episode average; only episodes flown from the scene''s start (not from a demonstration''s state)'
set grid
set xlabel 'episode'
unset key
set yrange [-298.046:4.34557]
set title 'sacher+nlopt-slsqp (2 seeds)'
set ylabel 'return'
plot 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp.dat' using 1:3 with lines lw 2 lc rgb '#1f77b4'
set title 'sacher+nlopt-slsqp-lr-decay (3 seeds)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-lr-decay.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-lr-decay.dat' using 1:3 with lines lw 2 lc rgb '#d62728'
set title 'sacher+ompl-rrt (3 seeds)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2b_sacher+ompl-rrt.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2b_sacher+ompl-rrt.dat' using 1:3 with lines lw 2 lc rgb '#2ca02c'
set title 'sacher+nlopt-slsqp-landing-bonus (1 seed)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-landing-bonus.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-landing-bonus.dat' using 1:3 with lines lw 2 lc rgb '#8c564b'
set title 'sacher+nlopt-slsqp-average-explores (1 seed)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-average-explores.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-average-explores.dat' using 1:3 with lines lw 2 lc rgb '#e377c2'
set title 'sacher+nlopt-slsqp-landing-centring (1 seed)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-landing-centring.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-landing-centring.dat' using 1:3 with lines lw 2 lc rgb '#7f7f7f'
set title 'sacher+nlopt-slsqp-jittered-starts (1 seed)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-jittered-starts.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-jittered-starts.dat' using 1:3 with lines lw 2 lc rgb '#aec7e8'
set title 'sacher+nlopt-slsqp-normalized-critics (3 seeds)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-normalized-critics.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2b_sacher+nlopt-slsqp-normalized-critics.dat' using 1:3 with lines lw 2 lc rgb '#98df8a'
set title 'sac+nlopt-slsqp-normalized-critics (3 seeds)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2b_sac+nlopt-slsqp-normalized-critics.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2b_sac+nlopt-slsqp-normalized-critics.dat' using 1:3 with lines lw 2 lc rgb '#1f77b4'
set title 'sac (3 seeds)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2b_sac.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2b_sac.dat' using 1:3 with lines lw 2 lc rgb '#d62728'
set title 'sacher (3 seeds)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2b_sacher.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2b_sacher.dat' using 1:3 with lines lw 2 lc rgb '#2ca02c'
unset multiplot

unset output
