#!/usr/bin/env bash
# Wakes, error against run time (bench/wake_bench.cpp): CSV to out/bench/wake.csv and a plot of
# the Kelvin-angle and transverse-wavelength errors against the particles' cost per simulated
# second to out/bench/wake.png.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release --target bench_wake
mkdir -p out/bench
build/release/bench/bench_wake | tee out/bench/wake.csv
gnuplot <<'GNUPLOT'
set terminal pngcairo size 1000,600 noenhanced
set output "out/bench/wake.png"
set datafile separator ","
set multiplot layout 1,2 title "10 m slender hull, 4 m/s, 100 s, deep water: wave particles' error vs cost"
set xlabel "CPU ms per simulated second (one thread)"
set key below
f = "out/bench/wake.csv"
set ylabel "envelope angle - 19.47 deg"
plot for [d in "4 8 16 32"] f using (strcol(1) eq "particles" && $2 == d+0 ? $5 : NaN):6 \
       with linespoints pt 7 title d." directions (0.1 ... 0.8 s)"
set ylabel "transverse wavelength error (%)"
plot for [d in "4 8 16 32"] f using (strcol(1) eq "particles" && $2 == d+0 ? $5 : NaN):7 \
       with linespoints pt 7 title d." directions (0.1 ... 0.8 s)"
unset multiplot
GNUPLOT
echo "plot: out/bench/wake.png"
