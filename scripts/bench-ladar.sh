#!/usr/bin/env bash
# Flash-ladar frame rate and subsample error against run time on the demo scene
# (bench/ladar_bench.cpp): CSV to out/bench/ladar_frames.csv and out/bench/ladar_subsamples.csv,
# a plot of the mixed-pixel first-return error at depth edges against frame time to
# out/bench/ladar.png.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release --target bench_ladar
mkdir -p out/bench
LITTORAL_SHADER_DIR="$PWD/shaders" build/release/bench/bench_ladar out/bench/ladar \
  | tee out/bench/ladar_all.csv
grep -E '^(# |frames)' out/bench/ladar_all.csv > out/bench/ladar_frames.csv
grep -E '^(# |subsamples)' out/bench/ladar_all.csv > out/bench/ladar_subsamples.csv
gnuplot <<'GNUPLOT'
set terminal pngcairo size 800,480 noenhanced
set output "out/bench/ladar.png"
set datafile separator ","
set title "flash ladar, demo scene, 128 x 128: first-return error at depth edges vs subsamples"
set xlabel "frame time (ms, median of 5)"
set ylabel "mean |first return - nearest surface in footprint| (m)"
set logscale xy
set key top right
plot "out/bench/ladar_subsamples.csv" using 8:5:(sprintf("n=%s", strcol(3))) \
       every ::1 with labels point pt 7 offset char 1,0.5 title "mean error", \
     "out/bench/ladar_subsamples.csv" using 8:6 every ::1 with linespoints pt 6 title "median error"
GNUPLOT
echo "plot: out/bench/ladar.png"
