#!/usr/bin/env bash
# The land-cover splatting's cost: a 4 s, 20-frame flight over the Lanjaron orchards
# (bench/scenes/orchard_flight.toml, 640 x 360, visual + LWIR) rendered with splatting and
# without it ([land_cover] splat = false: hard class edges, class means), twice each in turn,
# medians over frames 1-19 of both runs. CSV to out/bench/splat.csv; per-frame timings to
# out/bench/splat_{on,off}_{1,2}.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
export LITTORAL_CACHE_DIR="${LITTORAL_CACHE_DIR:-$PWD/out/cache}"
littoral=$(scripts/release-littoral.sh)
mkdir -p out/bench
sed 's/^splat = true/splat = false/' bench/scenes/orchard_flight.toml > bench/scenes/.orchard_flight_off.toml
trap 'rm -f bench/scenes/.orchard_flight_off.toml' EXIT
for round in 1 2; do
  for run in on off; do
    scene=bench/scenes/orchard_flight.toml
    [ "$run" = off ] && scene=bench/scenes/.orchard_flight_off.toml
    rm -rf "out/bench/splat_$run"
    "$littoral" render "$scene" --out "out/bench/splat_$run" --timings "out/bench/splat_${run}_$round.csv" >/dev/null
  done
done
median() {  # column name, files: the median over frames 1.. of every file
  local name=$1; shift
  for f in "$@"; do
    awk -F, -v name="$name" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i; next }
                              $1 > 0 { print $c }' "$f"
  done | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'
}
{
  echo "# $(date -u +%F) $(nproc) cores; $("$littoral" info 2>/dev/null | grep -m1 'GL renderer' | tr -s ' ')"
  echo "run,update_ms,draw_ms,read_back_ms,triangles"
  for run in on off; do
    files=(out/bench/splat_${run}_1.csv out/bench/splat_${run}_2.csv)
    echo "$run,$(median update_ms "${files[@]}"),$(median draw_ms "${files[@]}"),$(median read_back_ms "${files[@]}"),$(median triangles "${files[@]}")"
  done
} | tee out/bench/splat.csv
awk -F, '$1 == "on" { on = $3 } $1 == "off" { off = $3 } END { printf "draw time, splat / untextured: %.2f\n", on / off }' out/bench/splat.csv
