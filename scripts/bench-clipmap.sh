#!/usr/bin/env bash
# Clipmap error against run time on the demo scene (bench/clipmap_bench.cpp): CSV to
# out/bench/clipmap.csv, a plot of range error against frame time to out/bench/clipmap.png, and
# a 100 m/s flight with toroidal and full-refresh updates to out/bench/clipmap_flight.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release --target bench_clipmap
mkdir -p out/bench
rm -rf out/bench/clipmap-package
LITTORAL_SHADER_DIR="$PWD/shaders" build/release/bench/bench_clipmap out/bench/clipmap-package \
  | tee out/bench/clipmap_all.csv
# The error table (first block) and the flight table (after the blank line).
sed '/^$/,$d' out/bench/clipmap_all.csv > out/bench/clipmap.csv
sed '1,/^$/d' out/bench/clipmap_all.csv > out/bench/clipmap_flight.csv
gnuplot <<'GNUPLOT'
set terminal pngcairo size 800,480 noenhanced
set output "out/bench/clipmap.png"
set datafile separator ","
set title "clipmap vs reference (demo, 640 x 480): pixels off by > 1 m"
set xlabel "frame time (ms, median of 5)"
set ylabel "share of pixels with |range error| > 1 m"
set logscale x
set key outside right
plot for [s in "oblique nadir"] "out/bench/clipmap.csv" \
  using (strcol(1) eq s && strcol(2) eq "clipmap" && $5 == 1 ? $7 : NaN):12:(sprintf("n=%s", strcol(3))) \
  with labels point pt 7 offset char 1,0.5 title s." clipmap (culled)", \
  for [s in "oblique nadir"] "out/bench/clipmap.csv" \
  using (strcol(1) eq s && strcol(2) eq "clipmap" && $5 == 0 ? $7 : NaN):12 with points pt 6 ps 1.5 \
  title s." clipmap (no culling)", \
  for [s in "oblique nadir"] "out/bench/clipmap.csv" \
  using (strcol(1) eq s && strcol(2) eq "reference" ? $7 : NaN):12 with points pt 5 ps 2 \
  title s." reference"
GNUPLOT
echo "plot: out/bench/clipmap.png"
