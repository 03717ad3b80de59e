#!/usr/bin/env bash
# Boat dynamics error against run time (bench/vessel_bench.cpp): CSV to out/bench/vessel.csv and
# a plot of trajectory error against CPU time per simulated second to out/bench/vessel.png.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release --target bench_vessel
mkdir -p out/bench
build/release/bench/bench_vessel | tee out/bench/vessel.csv
gnuplot <<'GNUPLOT'
set terminal pngcairo size 900,600 noenhanced
set output "out/bench/vessel.png"
set datafile separator ","
set title "10 m Wigley hull, 10 s under way: final-position error vs CPU time per simulated second"
set xlabel "CPU ms per simulated second (one thread)"
set ylabel "final position error (m)"
set logscale xy
set key below
f = "out/bench/vessel.csv"
plot f using (strcol(1) eq "dt" && strcol(2) eq "calm" ? $6 : NaN):7:(sprintf("1/%.0f s", 1/$4)) \
       with labels point pt 7 lc rgb "#1f77b4" tc rgb "#1f77b4" offset char 1,0.5 title "time step, calm", \
     f using (strcol(1) eq "dt" && strcol(2) eq "waves" ? $6 : NaN):7:(sprintf("1/%.0f s", 1/$4)) \
       with labels point pt 7 lc rgb "#d62728" tc rgb "#d62728" offset char 1,0.5 title "time step, waves", \
     f using (strcol(1) eq "facets" && strcol(2) eq "calm" ? $6 : NaN):7:(sprintf("%s facets", strcol(3))) \
       with labels point pt 5 lc rgb "#2ca02c" tc rgb "#2ca02c" offset char 1,-0.5 title "facets, calm", \
     f using (strcol(1) eq "facets" && strcol(2) eq "waves" ? $6 : NaN):7:(sprintf("%s facets", strcol(3))) \
       with labels point pt 5 lc rgb "#9467bd" tc rgb "#9467bd" offset char 1,-0.5 title "facets, waves", \
     f using (strcol(1) eq "water_grid_1khz" ? $6 : NaN):7:(sprintf("grid %.3g m", $9)) \
       with labels point pt 9 lc rgb "#ff7f0e" tc rgb "#ff7f0e" offset char 1,0.5 \
       title "water grid, waves, 1 kHz, 4,220 facets (error vs the per-vertex query)"
GNUPLOT
echo "plot: out/bench/vessel.png"
