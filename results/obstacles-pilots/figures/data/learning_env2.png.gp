set terminal pngcairo size 1320,400 font 'Sans,10'
set output 'results/obstacles-pilots/figures/.learning_env2.tmp.png'
set multiplot layout 1,3 title "Learning curves, env2 (the lowest 2% of the mean returns lie below the axis)"."\n".'grey: the mean return over seeds; colour: its 20-episode average; only episodes flown from the scene''s start (not from a demonstration''s state)'
set grid
set xlabel 'episode'
unset key
set yrange [-241.825:-19.1074]
set title 'sacher+nlopt-slsqp-slow-average (1 seed)'
set ylabel 'return'
plot 'results/obstacles-pilots/figures/data/learning_env2_sacher+nlopt-slsqp-slow-average.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles-pilots/figures/data/learning_env2_sacher+nlopt-slsqp-slow-average.dat' using 1:3 with lines lw 2 lc rgb '#1f77b4'
set title 'sacher+nlopt-slsqp-lr-decay (1 seed)'
unset ylabel
plot 'results/obstacles-pilots/figures/data/learning_env2_sacher+nlopt-slsqp-lr-decay.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles-pilots/figures/data/learning_env2_sacher+nlopt-slsqp-lr-decay.dat' using 1:3 with lines lw 2 lc rgb '#d62728'
set title 'sacher+nlopt-slsqp (2 seeds)'
unset ylabel
plot 'results/obstacles-pilots/figures/data/learning_env2_sacher+nlopt-slsqp.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/obstacles-pilots/figures/data/learning_env2_sacher+nlopt-slsqp.dat' using 1:3 with lines lw 2 lc rgb '#2ca02c'
unset multiplot

unset output
