set terminal pngcairo size 1000,460 font 'Sans,10'
set output 'results/generalisation/figures/.generalisation_env2-random.tmp.png'
set multiplot layout 1,2 title 'Held-out queries, env2-random: clean landings and time per answer'
set style fill solid 0.7 noborder
set boxwidth 0.6
set grid y
unset key
set xtics rotate by -30 font ',9'
set xrange [-0.6:9.6]
set title 'clean landings (every seed), 95% Wilson interval'
set ylabel 'queries [%]'
set yrange [0:105]
plot 'results/generalisation/figures/data/generalisation_env2-random.dat' using 1:3:xtic(2) with boxes lc rgb '#2ca02c', '' using 1:3:6:7 with yerrorbars pt 7 ps 0 lc rgb '#000000', '' using 1:7:(sprintf('%.0f', $3)) with labels offset 0,0.7 font ',9'
set title 'time per answer: median (bar), p95 (black square)'
set ylabel 'seconds'
set logscale y
set format y '10^{%L}'
set yrange [*:*]
plot 'results/generalisation/figures/data/generalisation_env2-random.dat' using 1:4:xtic(2) with boxes lc rgb '#1f77b4', '' using 1:5 with points pt 5 ps 1.2 lc rgb '#000000'
unset multiplot

unset output
