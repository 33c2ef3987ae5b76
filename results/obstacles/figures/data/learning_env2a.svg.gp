set terminal svg size 1320,400 dynamic font 'Sans,10'
set output 'results/obstacles/figures/.learning_env2a.tmp.svg'
set multiplot layout 1,3 title "Learning curves, env2a (the lowest 2% of the mean returns lie below the axis)"."\n".'grey: the mean return over seeds; colour: its 20-episode average'
set grid
set xlabel 'episode'
unset key
set yrange [-278.205:-18.4521]
set title 'sacher+nlopt-slsqp-env2a (1 seed)'
set ylabel 'return'
plot 'results/obstacles/figures/data/learning_env2a_sacher+nlopt-slsqp-env2a.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2a_sacher+nlopt-slsqp-env2a.dat' using 1:3 with lines lw 2 lc rgb '#9467bd'
set title 'sac (3 seeds)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2a_sac.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2a_sac.dat' using 1:3 with lines lw 2 lc rgb '#d62728'
set title 'sacher (3 seeds)'
unset ylabel
plot 'results/obstacles/figures/data/learning_env2a_sacher.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles/figures/data/learning_env2a_sacher.dat' using 1:3 with lines lw 2 lc rgb '#2ca02c'
unset multiplot

unset output
