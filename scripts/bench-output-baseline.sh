#!/usr/bin/env bash
# littoral render end to end against an older build side by side (docs/bench/README.md, "Output
# off the critical path"): BASELINE (a littoral binary built from the tree SOURCE, whose shaders
# it reads) renders the Lanjaron flight and its 128 x 128 and 256 x 256 ladar scenes
# (scripts/bench_output_scenes.py) with its own output defaults, then this tree's release binary
# renders them with its defaults (one writer thread), with the lean outputs (EXR `none`, no
# PNG) and with the lean outputs and the land cover filtered trilinearly
# (land_cover.anisotropy = 1), in turn, RUNS times (default 3). Frames/s are the frames over
# the progress bar's time (first frame to the last file; printed to 0.1 s by both binaries). Each binary keeps its own
# package cache. CSV to out/bench/output_baseline.csv.
# Usage: scripts/bench-output-baseline.sh BASELINE SOURCE [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
baseline=$1
source_tree=$2
runs=${3:-3}
littoral=$(scripts/release-littoral.sh)
work=$(mktemp -d /tmp/littoral-output-baseline.XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/scenes"
python3 scripts/bench_output_scenes.py data/demo/lanjaron_flight.toml "$work/scenes"
for s in flight ladar128 ladar256; do  # the older binary knows no writer threads
  grep -v '^writer_threads' "$work/scenes/${s}_render_thread.toml" > "$work/${s}_baseline.toml"
done
frames_per_s() {  # frames over the progress bar's "done in" time
  tr '\r' '\n' | grep -o 'render [0-9]* frames.*done in [0-9.]* s' | tail -1 | awk '{ printf "%.2f", $2 / $(NF - 1) }'
}
run_baseline() {
  LITTORAL_CACHE_DIR="$work/cache_baseline" LITTORAL_SHADER_DIR="$source_tree/shaders" \
    "$baseline" render "$1" --out "$work/out" 2>&1 | frames_per_s
  rm -rf "$work/out"
}
run_new() {
  LITTORAL_CACHE_DIR="${LITTORAL_CACHE_DIR:-$PWD/out/cache}" "$littoral" render "$1" --out "$work/out" 2>&1 | frames_per_s
  rm -rf "$work/out"
}
run_baseline "$work/flight_baseline.toml" > /dev/null  # each cache prepared once
run_new "$work/scenes/flight_writer.toml" > /dev/null
mkdir -p out/bench
out=out/bench/output_baseline.csv
echo "# $(date -u +%F) $(nproc) cores; $("$littoral" info 2>/dev/null | grep -m1 'GL renderer' | tr -s ' '); baseline $("$baseline" --version 2>&1 | head -1)" > "$out"
echo "scene,run,baseline_frames_per_s,default_frames_per_s,lean_frames_per_s,trilinear_lean_frames_per_s" >> "$out"
for run in $(seq "$runs"); do
  for s in flight ladar128 ladar256; do
    old=$(run_baseline "$work/${s}_baseline.toml")
    default=$(run_new "$work/scenes/${s}_writer.toml")
    lean=$(run_new "$work/scenes/${s}_writer_lean.toml")
    trilinear=$(run_new "$work/scenes/${s}_trilinear_lean.toml")
    echo "$s,$run,$old,$default,$lean,$trilinear" | tee -a "$out"
  done
done
