set terminal svg size 480,380 dynamic font 'Sans,10'
set output 'results/paper/figures/.learning_env2b.tmp.svg'
set multiplot layout 1,1 title "Learning curves, env2b (the lowest 2% of the mean returns lie below the axis)"
set grid
set xlabel 'episode'
set key bottom right
set yrange [-146.776:-120.801]
set title 'sac (1 seed)'
set ylabel 'return'
plot 'results/paper/figures/data/learning_env2b_sac.dat' using 1:2 with lines lc rgb '#b0b0b0' title 'return (mean over seeds)', 'results/paper/figures/data/learning_env2b_sac.dat' using 1:3 with lines lw 2 lc rgb '#1f77b4' title '20-episode average'
unset multiplot

unset output
