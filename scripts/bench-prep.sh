#!/usr/bin/env bash
# littoral prep against the equivalent GDAL command lines (gdalwarp into the same grid, then
# gdal_translate -of COG), run alternately, 5 times each, on
#   lanjaron: the bundled 25 m DTM and its CORINE raster (two warps and two COGs either way);
#   stress:   a VRT of the DTM resampled x10 (4740 x 7450 px, 2.5 m), elevation only;
#   stress20: the same resampled x20 (9480 x 14900 px, 1.25 m), to show that memory stays flat.
# Writes out/bench/prep.csv (one row per run: wall seconds and peak resident KiB), the medians
# and ratios to out/bench/prep_summary.txt, and a plot to out/bench/prep.png.
set -euo pipefail
cd "$(dirname "$0")/.."
littoral=$(scripts/release-littoral.sh)
work=out/bench/prep-work
rm -rf "$work" && mkdir -p "$work"
dem=data/lanjaron/cnig_mdt_lanjaron_25m.tif
clc=data/lanjaron/clc2018_lanjaron_25m.tif
gdal_translate -q -of VRT -outsize 1000% 1000% -r bilinear "$dem" "$work/stress.vrt"
gdal_translate -q -of VRT -outsize 2000% 2000% -r bilinear "$dem" "$work/stress20.vrt"
anchor=36.958,-3.459
runs=${RUNS:-5}
csv=out/bench/prep.csv
echo "case,tool,run,wall_s,peak_kib" > "$csv"

measure() {  # case tool run command...
  local case=$1 tool=$2 run=$3; shift 3
  /usr/bin/time -f "%e %M" -o "$work/time.txt" "$@" > /dev/null 2>&1
  read -r wall peak < "$work/time.txt"
  echo "$case,$tool,$run,$wall,$peak" | tee -a "$csv"
}

# The package grid of a first prep run fixes the gdalwarp parameters.
grid_args() {  # manifest.json -> -t_srs ... -te ... -ts ...
  python3 - "$1" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
e, g = m["grid"]["extent_local_m"], m["grid"]
print(f'{m["crs"]["proj"]}|{e["x_min"]!r} {e["y_min"]!r} {e["x_max"]!r} {e["y_max"]!r}|{g["width_px"]} {g["height_px"]}')
PY
}

gdal_pipeline() {  # out_dir srs te ts source [class_source]
  local out=$1 srs=$2 te=$3 ts=$4 source=$5 classes=${6:-}
  # The same memory caps as prep: 128 MB warp buffer, 128 MB block cache.
  local warp=(-q -overwrite --config GDAL_CACHEMAX 128 -t_srs "$srs" -te $te -ts $ts -et 0 -multi
              -wo NUM_THREADS=ALL_CPUS -wm 128 -co TILED=YES -co BIGTIFF=IF_SAFER)
  local cog=(-q --config GDAL_CACHEMAX 128 -of COG -co BLOCKSIZE=256 -co COMPRESS=DEFLATE
             -co PREDICTOR=YES -co BIGTIFF=IF_SAFER -co NUM_THREADS=ALL_CPUS)
  rm -rf "$out" && mkdir -p "$out"
  gdalwarp "${warp[@]}" -r bilinear -ot Float32 -dstnodata nan "$source" "$out/dem.tif"
  gdal_translate "${cog[@]}" -co RESAMPLING=AVERAGE "$out/dem.tif" "$out/elevation.tif"
  if [ -n "$classes" ]; then
    gdalwarp "${warp[@]}" -r near "$classes" "$out/lcc.tif"
    gdal_translate "${cog[@]}" -co RESAMPLING=MODE "$out/lcc.tif" "$out/classes.tif"
  fi
}
export -f gdal_pipeline

for case in lanjaron stress stress20; do
  case_runs=$runs
  if [ "$case" = lanjaron ]; then
    prep_args=(--dem "$dem" --lcc "$clc" --legend corine); classes=$clc
  else
    prep_args=(--dem "$work/$case.vrt"); classes=""
  fi
  [ "$case" = stress20 ] && case_runs=${RUNS20:-3}
  $littoral -q prep -q "${prep_args[@]}" --anchor $anchor --out "$work/$case-probe"
  IFS='|' read -r srs te ts < <(grid_args "$work/$case-probe/manifest.json")
  for run in $(seq 1 "$case_runs"); do
    rm -rf "$work/$case-prep" "$work/$case-gdal"
    measure "$case" prep "$run" $littoral -q prep -q "${prep_args[@]}" --anchor $anchor \
      --out "$work/$case-prep"
    measure "$case" gdal "$run" bash -c 'gdal_pipeline "$@"' _ "$work/$case-gdal" "$srs" "$te" \
      "$ts" "${prep_args[1]}" "$classes"
  done
done

python3 - "$csv" <<'PY' | tee out/bench/prep_summary.txt
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
import os
print(f"machine: {os.cpu_count()} cores; medians over the runs of each case")
for case in ("lanjaron", "stress", "stress20"):
    med = {t: (statistics.median(float(r["wall_s"]) for r in rows if r["case"] == case and r["tool"] == t),
               statistics.median(int(r["peak_kib"]) for r in rows if r["case"] == case and r["tool"] == t))
           for t in ("prep", "gdal")}
    print(f'{case}: prep {med["prep"][0]:.2f} s, {med["prep"][1]/1024:.0f} MiB; '
          f'gdalwarp+COG {med["gdal"][0]:.2f} s, {med["gdal"][1]/1024:.0f} MiB; '
          f'time ratio {med["prep"][0]/med["gdal"][0]:.2f}, memory ratio {med["prep"][1]/med["gdal"][1]:.2f}')
PY

gnuplot <<'GNUPLOT'
set terminal pngcairo size 800,480 noenhanced
set output "out/bench/prep.png"
set datafile separator ","
set title "littoral prep vs gdalwarp + gdal_translate -of COG (each run)"
set ylabel "wall time (s)"
set xlabel "run"
set logscale y
set key outside right
plot for [c in "lanjaron stress stress20"] for [t in "prep gdal"] "out/bench/prep.csv" \
  using (strcol(1) eq c && strcol(2) eq t ? $3 : NaN):4 with points pointsize 1.5 title c." ".t
GNUPLOT
echo "plot: out/bench/prep.png"
