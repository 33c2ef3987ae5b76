set terminal pngcairo size 1320,380 font 'Sans,10'
set output 'results/paper/figures/.learning_env2b.tmp.png'
set multiplot layout 1,3 title "Learning curves, env2b (the lowest 2% of the mean returns lie below the axis)"
set grid
set xlabel 'episode'
set key bottom right
set yrange [-332.883:-48.5701]
set title 'sac (2 seeds)'
set ylabel 'return'
plot 'results/paper/figures/data/learning_env2b_sac.dat' using 1:2 with lines lc rgb '#b0b0b0' title 'return (mean over seeds)', 'results/paper/figures/data/learning_env2b_sac.dat' using 1:3 with lines lw 2 lc rgb '#1f77b4' title '20-episode average'
set title 'ddpg (2 seeds)'
unset ylabel
plot 'results/paper/figures/data/learning_env2b_ddpg.dat' using 1:2 with lines lc rgb '#b0b0b0' title 'return (mean over seeds)', 'results/paper/figures/data/learning_env2b_ddpg.dat' using 1:3 with lines lw 2 lc rgb '#d62728' title '20-episode average'
set title 'sacher (2 seeds)'
unset ylabel
plot 'results/paper/figures/data/learning_env2b_sacher.dat' using 1:2 with lines lc rgb '#b0b0b0' title 'return (mean over seeds)', 'results/paper/figures/data/learning_env2b_sacher.dat' using 1:3 with lines lw 2 lc rgb '#2ca02c' title '20-episode average'
unset multiplot

unset output
