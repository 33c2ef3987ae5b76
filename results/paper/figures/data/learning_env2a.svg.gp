set terminal svg size 1320,380 dynamic font 'Sans,10'
set output 'results/paper/figures/.learning_env2a.tmp.svg'
set multiplot layout 1,3 title "Learning curves, env2a (the lowest 2% of the mean returns lie below the axis)"
set grid
set xlabel 'episode'
set key bottom right
set yrange [-308.241:-26.5994]
set title 'sac (3 seeds)'
set ylabel 'return'
plot 'results/paper/figures/data/learning_env2a_sac.dat' using 1:2 with lines lc rgb '#b0b0b0' title 'return (mean over seeds)', 'results/paper/figures/data/learning_env2a_sac.dat' using 1:3 with lines lw 2 lc rgb '#1f77b4' title '20-episode average'
set title 'ddpg (3 seeds)'
unset ylabel
plot 'results/paper/figures/data/learning_env2a_ddpg.dat' using 1:2 with lines lc rgb '#b0b0b0' title 'return (mean over seeds)', 'results/paper/figures/data/learning_env2a_ddpg.dat' using 1:3 with lines lw 2 lc rgb '#d62728' title '20-episode average'
set title 'sacher (3 seeds)'
unset ylabel
plot 'results/paper/figures/data/learning_env2a_sacher.dat' using 1:2 with lines lc rgb '#b0b0b0' title 'return (mean over seeds)', 'results/paper/figures/data/learning_env2a_sacher.dat' using 1:3 with lines lw 2 lc rgb '#2ca02c' title '20-episode average'
unset multiplot

unset output
