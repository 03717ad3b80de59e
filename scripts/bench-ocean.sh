#!/usr/bin/env bash
# FFT ocean error against run time (bench/ocean_bench.cpp): CSV to out/bench/ocean.csv and a plot
# to out/bench/ocean.png (left: spectrum error against update time per frame, for N and cascade
# count; right: the cascades' work per frame over the bare FFTW transforms it needs).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release --target bench_ocean
mkdir -p out/bench
build/release/bench/bench_ocean | tee out/bench/ocean.csv
gnuplot <<'GNUPLOT'
set terminal pngcairo size 1100,480 noenhanced
set output "out/bench/ocean.png"
set datafile separator ","
set multiplot layout 1,2 title "FFT ocean, JONSWAP 10 m/s, 2-core VM (labels: N/cascades)"
set xlabel "update time per frame, 2 threads (ms, median)"
set ylabel "spectrum error vs continuous (0.25 .. 100 kp)"
set logscale xy
set key top right
plot "out/bench/ocean.csv" every ::2 using ($3 == 1 ? $9 : NaN):13:(sprintf("%d/%d", $1, $2)) \
       with labels point pt 7 offset char 1.5,0.5 title "with velocities", \
     "" every ::2 using ($3 == 0 && $15 == 0 ? $9 : NaN):13 with points pt 6 ps 1.5 title "render fields only"
set xlabel "N"
set ylabel "cascade work / bare FFTW transforms (1 thread)"
set logscale x 2
unset logscale y
set yrange [0:2.5]
plot for [c=1:3] "out/bench/ocean.csv" every ::2 using ($2 == c && $3 == 1 ? $1 : NaN):8 \
       with linespoints pt 7 title sprintf("%d cascade(s)", c), \
     2 title "target 2x" dt 2
unset multiplot
GNUPLOT
echo "plot: out/bench/ocean.png"
