#!/usr/bin/env bash
# The sky-irradiance precomputation's error against run time (bench/sky_irradiance_bench.cpp):
# CSV to out/bench/sky_irradiance.csv and a plot to out/bench/sky_irradiance.png (the lookup's
# largest error over 2,000 normals against the precomputation's time, by the normals' map size).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release --target bench_sky_irradiance
mkdir -p out/bench
build/release/bench/bench_sky_irradiance | tee out/bench/sky_irradiance.csv
gnuplot <<'GNUPLOT'
set terminal pngcairo size 800,480 noenhanced
set output "out/bench/sky_irradiance.png"
set datafile separator ","
set title "sky irradiance by normal: cube map of M x M a face against direct quadrature"
set xlabel "precomputation (ms, median of 5, one thread)"
set ylabel "|E_map - E_direct| / E_level"
set logscale xy
set key top right
f = "out/bench/sky_irradiance.csv"
plot f using (strcol(1) eq "lwir_clear" ? $4 : NaN):6:(sprintf("M=%d", $2)) every ::1 \
       with labels point pt 7 lc rgb "#0072b2" offset char 1,0.5 title "clear LWIR sky, max", \
     f using (strcol(1) eq "lwir_clear" ? $4 : NaN):7 every ::1 with linespoints pt 6 lc rgb "#0072b2" \
       title "clear LWIR sky, mean", \
     f using (strcol(1) eq "aureole" ? $4 : NaN):6:(sprintf("M=%d", $2)) every ::1 \
       with labels point pt 7 lc rgb "#d55e00" offset char 1,0.5 title "aureole sky, max", \
     f using (strcol(1) eq "aureole" ? $4 : NaN):7 every ::1 with linespoints pt 6 lc rgb "#d55e00" \
       title "aureole sky, mean"
GNUPLOT
echo "plot: out/bench/sky_irradiance.png"
