#!/usr/bin/env bash
# The paper's Fig. 7 for one tracked path: the reference (red, dotted) and
# the hexarotor (blue, solid) in x, y, z and yaw over time, and the tracking
# errors beside them. Reads tracking.csv written by `uavbench eval`.
#
#   eval/tracking_figure.sh EVAL_DIR [OUT_STEM] [TITLE]
#
# writes OUT_STEM.png and OUT_STEM.svg (default EVAL_DIR/tracking_fig7),
# each rendered to a temporary file beside it and renamed into place, so an
# interrupted run never leaves a half-written figure. Needs gnuplot
# (Debian gnuplot-nox, scripts/install-deps.sh).
set -euo pipefail

if [ $# -lt 1 ] || [ $# -gt 3 ]; then
  echo "usage: $0 EVAL_DIR [OUT_STEM] [TITLE]" >&2
  exit 2
fi
dir=$1
csv=$dir/tracking.csv
stem=${2:-$dir/tracking_fig7}
if [ ! -s "$csv" ]; then
  echo "$0: error: $csv: missing or empty (run uavbench eval --out $dir first)" >&2
  exit 2
fi
title=${3:-"Tracking of $(basename "$(cd "$dir" && pwd)")"}
if ! head -1 "$csv" | grep -q '^t,x_ref,y_ref,z_ref,yaw_ref,x,y,z,yaw,'; then
  echo "$0: error: $csv: not a tracking.csv of uavbench eval (unexpected header)" >&2
  exit 2
fi
command -v gnuplot >/dev/null || { echo "$0: error: gnuplot not found (bash scripts/install-deps.sh)" >&2; exit 2; }

# Single quotes inside gnuplot strings are doubled.
gp_quote() { printf "'%s'" "$(printf '%s' "$1" | sed "s/'/''/g")"; }
csv_q=$(gp_quote "$csv")
title_q=$(gp_quote "$title")

render() {  # terminal, extension
  local out=$stem.$2
  local tmp
  tmp=$(mktemp "$out.XXXXXX.tmp")
  gnuplot <<GNUPLOT
set terminal $1
set output $(gp_quote "$tmp")
set datafile separator ','
set grid
set key top right font ',9' samplen 2
set multiplot layout 4,2 columnsfirst title $title_q noenhanced font ',12'
set lmargin 10
ref = 'with lines dt 2 lw 2 lc rgb "#d62728" title "reference"'
act = 'with lines lw 1.2 lc rgb "#1f77b4" title "hexarotor"'
set format x ''
set ylabel 'x [m]'
plot $csv_q using 't':'x_ref' @ref, '' using 't':'x' @act
set ylabel 'y [m]'
plot $csv_q using 't':'y_ref' @ref, '' using 't':'y' @act
set ylabel 'z [m]'
plot $csv_q using 't':'z_ref' @ref, '' using 't':'z' @act
set format x '%g'
set xlabel 'time [s]'
set ylabel 'yaw [rad]'
plot $csv_q using 't':'yaw_ref' @ref, '' using 't':'yaw' @act
unset xlabel
set format x ''
# Errors are reference minus vehicle; millimetres read better than metres.
set ylabel 'e_x [mm]'
plot $csv_q using 't':(1000*column('ex')) with lines lw 1.2 lc rgb "#1f77b4" notitle
set ylabel 'e_y [mm]'
plot $csv_q using 't':(1000*column('ey')) with lines lw 1.2 lc rgb "#1f77b4" notitle
set ylabel 'e_z [mm]'
plot $csv_q using 't':(1000*column('ez')) with lines lw 1.2 lc rgb "#1f77b4" notitle
set format x '%g'
set xlabel 'time [s]'
set ylabel 'e_{yaw} [mrad]'
plot $csv_q using 't':(1000*column('yaw_error')) with lines lw 1.2 lc rgb "#1f77b4" notitle
unset multiplot
set output
GNUPLOT
  chmod "$(printf '%o' $((0666 & ~$(umask))))" "$tmp"  # mktemp makes it private
  mv -f "$tmp" "$out"
}

trap 'rm -f "$stem".png.*.tmp "$stem".svg.*.tmp' EXIT
render "pngcairo size 1100,900 font ',10'" png
render "svg size 1100,900 dynamic font ',10'" svg
echo "$stem.png"
echo "$stem.svg"
