set terminal pngcairo size 900,380 font 'Sans,10'
set output 'results/policy-average/figures/.learning_env1.tmp.png'
set multiplot layout 1,2 title 'Learning curves, env1'
set grid
set xlabel 'episode'
set key bottom right
set title 'sacher-avg (1 seed)'
set ylabel 'return'
set yrange [-50.0933:-27.755]
plot 'results/policy-average/figures/data/learning_env1_sacher-avg.dat' using 1:2 with lines lc rgb '#b0b0b0' title 'return (mean over seeds)', 'results/policy-average/figures/data/learning_env1_sacher-avg.dat' using 1:3 with lines lw 2 lc rgb '#1f77b4' title '20-episode average'
set title 'sacher (1 seed)'
unset ylabel
plot 'results/policy-average/figures/data/learning_env1_sacher.dat' using 1:2 with lines lc rgb '#b0b0b0' title 'return (mean over seeds)', 'results/policy-average/figures/data/learning_env1_sacher.dat' using 1:3 with lines lw 2 lc rgb '#d62728' title '20-episode average'
unset multiplot

unset output
