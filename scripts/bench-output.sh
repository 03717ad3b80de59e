#!/usr/bin/env bash
# Frames per second end to end (`littoral render`, from the first frame to the last file
# committed) on the Lanjaron flight (data/demo/lanjaron_flight.toml) and on its ladar alone at
# 128 x 128 and 256 x 256 (one sample a detector, 30 frames a second for 4 s): nothing written
# (--no-write), frames written on the render thread (writer_threads = 0, as before the frame
# queue), by one writer thread (the default), and by one writer with the lean outputs
# (exr_compression = "none", no PNG previews), the last two also with the land cover filtered
# trilinearly (land_cover.anisotropy = 1); the ladar with LAS point clouds; and each EXR
# compression's bytes per frame and writing time, and each PNG level's (output.png_compression:
# the flight's previews alone, on the render thread). Three interleaved runs per case, medians.
# CSV to out/bench/output.csv.
#   scripts/bench-output.sh [RUNS [CASES]]   CASES: a regular expression of the cases to run
set -euo pipefail
cd "$(dirname "$0")/.."
export LITTORAL_CACHE_DIR="${LITTORAL_CACHE_DIR:-$PWD/out/cache}"
runs="${1:-3}"
cases="${2:-.}"
littoral=$(scripts/release-littoral.sh)
work=out/bench/output
rm -rf "$work" && mkdir -p "$work/scenes"
python3 scripts/bench_output_scenes.py data/demo/lanjaron_flight.toml "$work/scenes"
: > "$work/runs.csv"
for run in $(seq "$runs"); do
  for scene in "$work"/scenes/*.toml; do
    case=$(basename "$scene" .toml)
    [[ "$case" =~ $cases ]] || continue
    args=(--out "$work/out_$case")
    [[ "$case" == *_nothing ]] && args=(--no-write)
    rm -rf "$work/out_$case"
    line=$("$littoral" render "$scene" "${args[@]}" --timings "$work/timings_$case.csv" 2>&1 >/dev/null | grep 'frames/s')
    exr_bytes=0 png_bytes=0
    if [ -d "$work/out_$case" ]; then
      exr_bytes=$(find "$work/out_$case" -name '*.exr' -printf '%s\n' | awk '{ s += $1 } END { print s + 0 }')
      png_bytes=$(find "$work/out_$case" -name '*.png' -printf '%s\n' | awk '{ s += $1 } END { print s + 0 }')
    fi
    echo "$case,$run,$line,$exr_bytes,$png_bytes" >> "$work/runs.csv"
  done
done
{
  echo "# $(date -u +%F) $(nproc) cores; $("$littoral" info 2>/dev/null | grep -m1 'GL renderer' | tr -s ' ')"
  python3 scripts/bench_output_scenes.py --summary "$work/runs.csv" "$work"
} | tee out/bench/output.csv
