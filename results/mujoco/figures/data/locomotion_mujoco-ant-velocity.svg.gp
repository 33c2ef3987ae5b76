set terminal svg size 860,520 dynamic font 'Sans,10'
set output 'results/mujoco/figures/.locomotion_mujoco-ant-velocity.tmp.svg'
set title 'Evaluations, mujoco:ant-velocity: mean return over seeds (line) and their min–max (band)'
set grid
set xlabel 'environment steps'
set ylabel 'evaluation return'
set format x '%.0f'
set rmargin 6
set xrange [0:*]
set key below font ',9'
set style fill transparent solid 0.2 noborder
plot 'results/mujoco/figures/data/locomotion_mujoco-ant-velocity_sac.dat' using 1:3:4 with filledcurves lc rgb '#1f77b4' notitle, 'results/mujoco/figures/data/locomotion_mujoco-ant-velocity_sac.dat' using 1:2 with linespoints pt 7 ps 0.4 lw 2 lc rgb '#1f77b4' title 'sac (1 seed)', 'results/mujoco/figures/data/locomotion_mujoco-ant-velocity_sacher.dat' using 1:3:4 with filledcurves lc rgb '#9467bd' notitle, 'results/mujoco/figures/data/locomotion_mujoco-ant-velocity_sacher.dat' using 1:2 with linespoints pt 7 ps 0.4 lw 2 lc rgb '#9467bd' title 'sacher (1 seed)'

unset output
