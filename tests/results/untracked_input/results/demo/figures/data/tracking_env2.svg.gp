set terminal svg size 860,560 dynamic font 'Sans,10'
set output 'results/demo/figures/.tracking_env2.tmp.svg'
plot 'results/demo/cells/sac/env2/seed-1/eval/tracking.csv' using (column('t')):(abs(column('pos_error'))) title 'sac', 'results/demo/cells/sac/env2/seed-2/eval/tracking.csv' using (column('t')):(abs(column('pos_error'))) title 'sacher'
unset output
