#!/usr/bin/env bash
# What a ladar frame's LAS / PLY point clouds add to its output time (bench/points_bench.cpp):
# CSV to out/bench/points.csv (median ms of 7 runs per case, all in one run).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset release
cmake --build --preset release --target bench_points
mkdir -p out/bench
build/release/bench/bench_points out/bench/points_files | tee out/bench/points.csv
