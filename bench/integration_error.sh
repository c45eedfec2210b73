#!/bin/sh
# Speed against error of the two integrations, pre-integrated and sampled
# (bench/integration_error.cpp), for scenes/shells.toml and the blunt fin,
# step from 4x to 1/8x the default, and a plot of each (gnuplot, PNG).
#
#   bench/integration_error.sh [OUT_FOLDER] [WIDTH]     (default out/integration_error, 256)
#
# Needs build/integration_error (cmake -DHEXRAY_BUILD_BENCH=ON) and gnuplot,
# which scripts/setup does not install (apt-get install gnuplot-nox): the
# plot is not part of the tests. BUILD=folder picks another build tree;
# PLOT_ONLY=1 plots the .dat files already in OUT_FOLDER.
set -eu
build=${BUILD:-build}
out=${1:-out/integration_error}
width=${2:-256}
if [ "${PLOT_ONLY:-0}" != 1 ]; then
    "$build/integration_error" "$out" "$width" shells bluntfin
fi
if ! command -v gnuplot >/dev/null 2>&1; then
    echo "gnuplot not found: the data is in $out/*.dat, no plot made" >&2
    exit 0
fi
for dat in "$out"/*.dat; do
    name=$(basename "$dat" .dat)
    gnuplot <<PLOT
set terminal pngcairo size 900,600 font ",11"
set output "$out/$name.png"
set title "$name, ${width}²: error against the reference (sampled, 1/16 step, 4 samples per pixel)"
set xlabel "render time (ms)"
set ylabel "RMSE, % of full scale (RGB)"
set logscale xy
set grid
set key top right
plot "$dat" index 0 using 3:4 with linespoints lw 2 pt 7 title "preintegrated", \
     "" index 0 using 3:4:(sprintf("%gx", \$2)) with labels offset 1.5,0.6 notitle, \
     "" index 1 using 3:4 with linespoints lw 2 pt 5 title "sampled", \
     "" index 1 using 3:4:(sprintf("%gx", \$2)) with labels offset 1.5,-0.6 notitle
PLOT
    echo "wrote $out/$name.png"
done
