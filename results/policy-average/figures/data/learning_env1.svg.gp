set terminal svg size 900,400 dynamic font 'Sans,10'
set output 'results/policy-average/figures/.learning_env1.tmp.svg'
set multiplot layout 1,2 title "Learning curves, env1 (the lowest 2% of the mean returns lie below the axis)"."\n".'grey: the mean return over seeds; colour: its 20-episode average'
set grid
set xlabel 'episode'
unset key
set yrange [-50.0933:-27.755]
set title 'sacher-avg (1 seed)'
set ylabel 'return'
plot 'results/policy-average/figures/data/learning_env1_sacher-avg.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/policy-average/figures/data/learning_env1_sacher-avg.dat' using 1:3 with lines lw 2 lc rgb '#1f77b4'
set title 'sacher (1 seed)'
unset ylabel
plot 'results/policy-average/figures/data/learning_env1_sacher.dat' using 1:2 with lines lc rgb '#b0b0b0', 'results/policy-average/figures/data/learning_env1_sacher.dat' using 1:3 with lines lw 2 lc rgb '#2ca02c'
unset multiplot

unset output
