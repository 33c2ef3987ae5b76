set terminal pngcairo size 1740,400 font 'Sans,10'
set output 'results/generalisation/figures/.learning_env2-random.tmp.png'
set multiplot layout 1,4 title "Learning curves, env2-random (the lowest 2% of the mean returns lie below the axis)"."\n".'grey: the mean return over seeds; colour: its 20-episode average; only episodes flown from the scene''s start (not from a demonstration''s state)'
set grid
set xlabel 'episode'
unset key
set yrange [-214.038:7.81384]
set title 'sacher (3 seeds)'
set ylabel 'return'
plot 'results/generalisation/figures/data/learning_env2-random_sacher.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/generalisation/figures/data/learning_env2-random_sacher.dat' using 1:3 with lines lw 2 lc rgb '#1f77b4'
set title 'sac (3 seeds)'
unset ylabel
plot 'results/generalisation/figures/data/learning_env2-random_sac.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/generalisation/figures/data/learning_env2-random_sac.dat' using 1:3 with lines lw 2 lc rgb '#d62728'
set title 'sacher-future-gf (3 seeds)'
unset ylabel
plot 'results/generalisation/figures/data/learning_env2-random_sacher-future-gf.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/generalisation/figures/data/learning_env2-random_sacher-future-gf.dat' using 1:3 with lines lw 2 lc rgb '#2ca02c'
set title 'sacher+nlopt-slsqp-normalized-critics (3 seeds)'
unset ylabel
plot 'results/generalisation/figures/data/learning_env2-random_sacher+nlopt-slsqp-normalized-critics.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/generalisation/figures/data/learning_env2-random_sacher+nlopt-slsqp-normalized-critics.dat' using 1:3 with lines lw 2 lc rgb '#9467bd'
unset multiplot

unset output
