set terminal pngcairo size 3860,460 font 'Sans,10'
set output 'results/generalisation/figures/.query_paths_env2-random.tmp.png'
set multiplot layout 1,10 title 'First 20 queries, env2-random, top view: blue lands clean, grey does not; green squares: landing squares, black dots: starts'
set size ratio -1
set grid
set xlabel 'x [m]'
set ylabel 'y [m]'
set xrange [-5:25]
set yrange [-5:25]
set object 1 circle at 5,5 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 2 circle at 5,5 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 3 circle at 5,10 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 4 circle at 5,10 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 5 circle at 5,15 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 6 circle at 5,15 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 7 circle at 10,5 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 8 circle at 10,5 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 9 circle at 10,10 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 10 circle at 10,10 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 11 circle at 10,15 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 12 circle at 10,15 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 13 circle at 15,5 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 14 circle at 15,5 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 15 circle at 15,10 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 16 circle at 15,10 size 1.09545 fs empty border lc rgb '#e06060' dt 2
set object 17 circle at 15,15 size 1 fc rgb '#e06060' fs solid 0.6 noborder
set object 18 circle at 15,15 size 1.09545 fs empty border lc rgb '#e06060' dt 2
unset key
set title 'sacher (seed 1): 0 of 20 clean'
set ylabel 'y [m]'
plot 'results/generalisation/figures/data/query_paths_env2-random_sacher_other.dat' using 1:2 with lines lw 1 lc rgb '#a0a0a0', 'results/generalisation/figures/data/query_paths_env2-random_sacher_clean.dat' using 1:2 with lines lw 1.2 lc rgb '#1f77b4', 'results/generalisation/figures/data/query_paths_env2-random_sacher_goals.dat' using 1:2:(0.2):(0.2) with boxxyerror fs solid 0.8 noborder lc rgb '#40a040', 'results/generalisation/figures/data/query_paths_env2-random_sacher_goals.dat' using 3:4 with points pt 7 ps 0.5 lc rgb '#000000'
set title 'sac (seed 1): 0 of 20 clean'
unset ylabel
plot 'results/generalisation/figures/data/query_paths_env2-random_sac_other.dat' using 1:2 with lines lw 1 lc rgb '#a0a0a0', 'results/generalisation/figures/data/query_paths_env2-random_sac_clean.dat' using 1:2 with lines lw 1.2 lc rgb '#1f77b4', 'results/generalisation/figures/data/query_paths_env2-random_sac_goals.dat' using 1:2:(0.2):(0.2) with boxxyerror fs solid 0.8 noborder lc rgb '#40a040', 'results/generalisation/figures/data/query_paths_env2-random_sac_goals.dat' using 3:4 with points pt 7 ps 0.5 lc rgb '#000000'
set title 'sacher-future-gf (seed 1): 8 of 20 clean'
unset ylabel
plot 'results/generalisation/figures/data/query_paths_env2-random_sacher-future-gf_other.dat' using 1:2 with lines lw 1 lc rgb '#a0a0a0', 'results/generalisation/figures/data/query_paths_env2-random_sacher-future-gf_clean.dat' using 1:2 with lines lw 1.2 lc rgb '#1f77b4', 'results/generalisation/figures/data/query_paths_env2-random_sacher-future-gf_goals.dat' using 1:2:(0.2):(0.2) with boxxyerror fs solid 0.8 noborder lc rgb '#40a040', 'results/generalisation/figures/data/query_paths_env2-random_sacher-future-gf_goals.dat' using 3:4 with points pt 7 ps 0.5 lc rgb '#000000'
set title 'sacher+nlopt-slsqp-normalized-critics (seed 1): 0 of 20 clean'
unset ylabel
plot 'results/generalisation/figures/data/query_paths_env2-random_sacher+nlopt-slsqp-normalized-critics_other.dat' using 1:2 with lines lw 1 lc rgb '#a0a0a0', 'results/generalisation/figures/data/query_paths_env2-random_sacher+nlopt-slsqp-normalized-critics_clean.dat' using 1:2 with lines lw 1.2 lc rgb '#1f77b4', 'results/generalisation/figures/data/query_paths_env2-random_sacher+nlopt-slsqp-normalized-critics_goals.dat' using 1:2:(0.2):(0.2) with boxxyerror fs solid 0.8 noborder lc rgb '#40a040', 'results/generalisation/figures/data/query_paths_env2-random_sacher+nlopt-slsqp-normalized-critics_goals.dat' using 3:4 with points pt 7 ps 0.5 lc rgb '#000000'
set title 'nlopt-slsqp (seed 1): 7 of 20 clean'
unset ylabel
plot 'results/generalisation/figures/data/query_paths_env2-random_nlopt-slsqp_other.dat' using 1:2 with lines lw 1 lc rgb '#a0a0a0', 'results/generalisation/figures/data/query_paths_env2-random_nlopt-slsqp_clean.dat' using 1:2 with lines lw 1.2 lc rgb '#1f77b4', 'results/generalisation/figures/data/query_paths_env2-random_nlopt-slsqp_goals.dat' using 1:2:(0.2):(0.2) with boxxyerror fs solid 0.8 noborder lc rgb '#40a040', 'results/generalisation/figures/data/query_paths_env2-random_nlopt-slsqp_goals.dat' using 3:4 with points pt 7 ps 0.5 lc rgb '#000000'
set title 'ompl-sst (seed 1): 20 of 20 clean'
unset ylabel
plot 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst_other.dat' using 1:2 with lines lw 1 lc rgb '#a0a0a0', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst_clean.dat' using 1:2 with lines lw 1.2 lc rgb '#1f77b4', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst_goals.dat' using 1:2:(0.2):(0.2) with boxxyerror fs solid 0.8 noborder lc rgb '#40a040', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst_goals.dat' using 3:4 with points pt 7 ps 0.5 lc rgb '#000000'
set title 'dubins-bitstar (seed 1): 16 of 20 clean'
unset ylabel
plot 'results/generalisation/figures/data/query_paths_env2-random_dubins-bitstar_other.dat' using 1:2 with lines lw 1 lc rgb '#a0a0a0', 'results/generalisation/figures/data/query_paths_env2-random_dubins-bitstar_clean.dat' using 1:2 with lines lw 1.2 lc rgb '#1f77b4', 'results/generalisation/figures/data/query_paths_env2-random_dubins-bitstar_goals.dat' using 1:2:(0.2):(0.2) with boxxyerror fs solid 0.8 noborder lc rgb '#40a040', 'results/generalisation/figures/data/query_paths_env2-random_dubins-bitstar_goals.dat' using 3:4 with points pt 7 ps 0.5 lc rgb '#000000'
set title 'ompl-sst-0.05 (seed 1): 14 of 20 clean'
unset ylabel
plot 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-0.05_other.dat' using 1:2 with lines lw 1 lc rgb '#a0a0a0', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-0.05_clean.dat' using 1:2 with lines lw 1.2 lc rgb '#1f77b4', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-0.05_goals.dat' using 1:2:(0.2):(0.2) with boxxyerror fs solid 0.8 noborder lc rgb '#40a040', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-0.05_goals.dat' using 3:4 with points pt 7 ps 0.5 lc rgb '#000000'
set title 'ompl-sst-0.2 (seed 1): 18 of 20 clean'
unset ylabel
plot 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-0.2_other.dat' using 1:2 with lines lw 1 lc rgb '#a0a0a0', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-0.2_clean.dat' using 1:2 with lines lw 1.2 lc rgb '#1f77b4', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-0.2_goals.dat' using 1:2:(0.2):(0.2) with boxxyerror fs solid 0.8 noborder lc rgb '#40a040', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-0.2_goals.dat' using 3:4 with points pt 7 ps 0.5 lc rgb '#000000'
set title 'ompl-sst-1 (seed 1): 19 of 20 clean'
unset ylabel
plot 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-1_other.dat' using 1:2 with lines lw 1 lc rgb '#a0a0a0', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-1_clean.dat' using 1:2 with lines lw 1.2 lc rgb '#1f77b4', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-1_goals.dat' using 1:2:(0.2):(0.2) with boxxyerror fs solid 0.8 noborder lc rgb '#40a040', 'results/generalisation/figures/data/query_paths_env2-random_ompl-sst-1_goals.dat' using 3:4 with points pt 7 ps 0.5 lc rgb '#000000'
unset multiplot

unset output
