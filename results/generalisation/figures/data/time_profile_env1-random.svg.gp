set terminal svg size 1000,460 dynamic font 'Sans,10'
set output 'results/generalisation/figures/.time_profile_env1-random.tmp.svg'
set multiplot layout 1,2 title 'Time profiles, env1-random: planners at several time limits'
set grid
set logscale x
set format x '10^{%L}'
set xlabel 'time per query [s]'
set key bottom right font ',9'
set title 'clean landings, 95% Wilson interval'
set ylabel 'queries [%]'
set yrange [0:105]
plot 'results/generalisation/figures/data/time_profile_env1-random.dat' index 0 using 2:4:5:6 with yerrorlines pt 7 lc 1 title 'ompl-sst (median)', 'results/generalisation/figures/data/time_profile_env1-random.dat' index 0 using 3:4 with linespoints dt 2 pt 6 lc 1 title 'ompl-sst (mean)'
set title 'mean return'
set ylabel 'return'
set yrange [*:*]
plot 'results/generalisation/figures/data/time_profile_env1-random.dat' index 0 using 2:7 with linespoints pt 7 lc 1 title 'ompl-sst (median)', 'results/generalisation/figures/data/time_profile_env1-random.dat' index 0 using 3:7 with linespoints dt 2 pt 6 lc 1 title 'ompl-sst (mean)'
unset multiplot

unset output
