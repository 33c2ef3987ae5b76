set terminal pngcairo size 1320,400 font 'Sans,10'
set output 'results/learning/figures/.learning_env2.tmp.png'
set multiplot layout 1,3 title "Learning curves, env2 (the lowest 2% of the mean returns lie below the axis)"."\n".'grey: the mean return over seeds; colour: its 20-episode average'
set grid
set xlabel 'episode'
unset key
set yrange [-218.493:-37.2964]
set title 'sac (3 seeds)'
set ylabel 'return'
plot 'results/learning/figures/data/learning_env2_sac.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/learning/figures/data/learning_env2_sac.dat' using 1:3 with lines lw 2 lc rgb '#1f77b4'
set title 'ddpg (3 seeds)'
unset ylabel
plot 'results/learning/figures/data/learning_env2_ddpg.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/learning/figures/data/learning_env2_ddpg.dat' using 1:3 with lines lw 2 lc rgb '#d62728'
set title 'sacher (3 seeds)'
unset ylabel
plot 'results/learning/figures/data/learning_env2_sacher.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/learning/figures/data/learning_env2_sacher.dat' using 1:3 with lines lw 2 lc rgb '#2ca02c'
unset multiplot

unset output
