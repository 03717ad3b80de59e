#!/usr/bin/env bash
# Frame time of the reference renderer on the demo (20 frames per sensor, 640 x 480), written to
# out/bench/reference_renderer.csv with the machine and GL renderer recorded beside it, and the
# peak memory of the demo render (quick start (a)) to out/bench/demo_peak_memory.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release --target bench_reference_renderer littoral
mkdir -p out/bench
build/release/bench/bench_reference_renderer --benchmark_out=out/bench/reference_renderer.csv \
  --benchmark_out_format=csv | tee out/bench/reference_renderer.txt
{
  echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
  /usr/bin/time -f "demo render: %e s wall, peak resident memory %M KiB" \
    build/release/src/app/littoral -q render data/demo/lanjaron.toml --out out/bench/demo 2>&1 >/dev/null
} | tee out/bench/demo_peak_memory.txt
# Plot: frame time of every repetition per sensor, with each sensor's median.
awk -F, '/manual_time",/ { gsub(/"/, "", $8); n[$8]++; print $8, n[$8], $3 }' \
  out/bench/reference_renderer.csv > out/bench/reference_renderer.dat
gnuplot <<GNUPLOT
set terminal pngcairo size 800,480 noenhanced
set output "out/bench/reference_renderer.png"
set title "reference renderer, demo scene, 640 x 480: frame time per repetition"
set xlabel "repetition"
set ylabel "frame time (ms)"
set logscale y
set key outside right
plot for [sensor in "oblique nadir"] "out/bench/reference_renderer.dat" \
  using (stringcolumn(1) eq sensor ? \$2 : NaN):3 with linespoints title sensor
GNUPLOT
echo "plot: out/bench/reference_renderer.png"
