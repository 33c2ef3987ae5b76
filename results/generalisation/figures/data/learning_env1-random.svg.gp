set terminal svg size 1320,400 dynamic font 'Sans,10'
set output 'results/generalisation/figures/.learning_env1-random.tmp.svg'
set multiplot layout 1,3 title "Learning curves, env1-random (the lowest 2% of the mean returns lie below the axis)"."\n".'grey: the mean return over seeds; colour: its 20-episode average'
set grid
set xlabel 'episode'
unset key
set yrange [-70.1311:3.68899]
set title 'sacher (3 seeds)'
set ylabel 'return'
plot 'results/generalisation/figures/data/learning_env1-random_sacher.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/generalisation/figures/data/learning_env1-random_sacher.dat' using 1:3 with lines lw 2 lc rgb '#1f77b4'
set title 'sac (3 seeds)'
unset ylabel
plot 'results/generalisation/figures/data/learning_env1-random_sac.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/generalisation/figures/data/learning_env1-random_sac.dat' using 1:3 with lines lw 2 lc rgb '#d62728'
set title 'sacher-future-gf (3 seeds)'
unset ylabel
plot 'results/generalisation/figures/data/learning_env1-random_sacher-future-gf.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/generalisation/figures/data/learning_env1-random_sacher-future-gf.dat' using 1:3 with lines lw 2 lc rgb '#2ca02c'
unset multiplot

unset output
