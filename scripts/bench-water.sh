#!/usr/bin/env bash
# The water pass's cost per frame: a 2 s flight at 100 m/s along the Kilauea coast
# (bench/scenes/coast_flight.toml), rendered with its [ocean] table and without it (the same
# flight, land only), medians over frames 1-19 (frame 0 fills every level). CSV to
# out/bench/water.csv; the per-frame timings to out/bench/water_{sea,land}_frames.csv. Then
# `littoral bench water` three times: the frame against the bare draw of its own land and sea
# triangles from a static buffer, and the first frame's level fill (out/bench/water_floor.csv).
set -euo pipefail
cd "$(dirname "$0")/.."
export LITTORAL_CACHE_DIR="${LITTORAL_CACHE_DIR:-$PWD/out/cache}"
littoral=$(scripts/release-littoral.sh)
mkdir -p out/bench
sed '/^\[ocean\]/,/^$/d' bench/scenes/coast_flight.toml > bench/scenes/.coast_flight_land.toml
trap 'rm -f bench/scenes/.coast_flight_land.toml' EXIT
for run in sea land; do
  scene=bench/scenes/coast_flight.toml
  [ "$run" = land ] && scene=bench/scenes/.coast_flight_land.toml
  rm -rf "out/bench/water_$run"
  "$littoral" render "$scene" --out "out/bench/water_$run" --timings "out/bench/water_${run}_frames.csv" >/dev/null
done
median() {  # column name, file: the median over frames 1..
  awk -F, -v name="$1" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i; next }
                         $1 > 0 { print $c }' "$2" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'
}
{
  echo "# $(date -u +%F) $(nproc) cores; $("$littoral" info 2>/dev/null | grep -m1 'GL renderer' | tr -s ' ')"
  echo "run,update_ms,draw_ms,read_back_ms,triangles,water_levels_ms,ocean_ms,ocean_upload_ms,water_triangles"
  for run in sea land; do
    f="out/bench/water_${run}_frames.csv"
    echo "$run,$(median update_ms "$f"),$(median draw_ms "$f"),$(median read_back_ms "$f"),$(median triangles "$f"),$(median water_levels_ms "$f"),$(median ocean_ms "$f"),$(median ocean_upload_ms "$f"),$(median water_triangles "$f")"
  done
} | tee out/bench/water.csv
rm -f out/bench/water_floor.csv
for run in 1 2 3; do
  "$littoral" -q bench water bench/scenes/coast_flight.toml --out out/bench >/dev/null
done
cat out/bench/water_floor.csv
