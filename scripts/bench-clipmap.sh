#!/usr/bin/env bash
# Clipmap benchmarks (release build):
#  1. the demo scene's own sensors at 640 x 480 (bench/clipmap_bench.cpp): clipmap range error
#     against the reference renderer, culling on and off -> out/bench/clipmap.csv, clipmap.png;
#  2. `littoral bench clipmap` (src/app/bench_clipmap.cpp): the n x L x altitude matrix on the
#     demo DTM and on the DTM refined x8 with fractal detail, the bare-draw floor, and flights at
#     10, 100, 300 m/s with toroidal, full-refresh and streamed updates ->
#     out/bench/clipmap_error.csv, clipmap_static.csv, clipmap_flight.csv, clipmap_matrix.png.
# Pass --quick to run only part 2's smoke matrix.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release --target bench_clipmap littoral
mkdir -p out/bench
export LITTORAL_SHADER_DIR="$PWD/shaders"
build/release/src/app/littoral -q bench clipmap --out out/bench "$@"
[ "${1:-}" = "--quick" ] && exit 0
rm -rf out/bench/clipmap-package
build/release/bench/bench_clipmap out/bench/clipmap-package | tee out/bench/clipmap.csv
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
echo "plots: out/bench/clipmap.png out/bench/clipmap_matrix.png"
