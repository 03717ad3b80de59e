#!/usr/bin/env bash
# The flash ladar's signal model per frame (docs/bench/README.md, "Output off the critical
# path"): `littoral render SCENE --no-write --timings`, the median of `ladar_signal_ms` over the
# ladar's frames and the run's frames/s, on the ladar128 flight (128 x 128, one sample a
# detector, 120 frames) and on data/demo/lanjaron_flight.toml (2 x 2 subsamples). RUNS runs
# (default 3); with BASELINE (another littoral binary) both binaries run each scene in turn,
# side by side. CSV to out/bench/signal_model.csv.
# Usage: scripts/bench-signal.sh [RUNS] [LITTORAL] [BASELINE]
set -euo pipefail
cd "$(dirname "$0")/.."
export LITTORAL_CACHE_DIR="${LITTORAL_CACHE_DIR:-$PWD/out/cache}"
runs=${1:-3}
littoral=${2:-}
baseline=${3:-}
[ -n "$littoral" ] || littoral=$(scripts/release-littoral.sh)
work=$(mktemp -d /tmp/littoral-signal.XXXXXX)
trap 'rm -rf "$work"' EXIT
python3 scripts/bench_output_scenes.py data/demo/lanjaron_flight.toml "$work"
declare -A path=([littoral]=$littoral [baseline]=$baseline)
binaries=(littoral)
[ -n "$baseline" ] && binaries+=(baseline)
mkdir -p out/bench
out=out/bench/signal_model.csv
echo "# $(date -u +%F) $(nproc) cores; $("$littoral" info 2>/dev/null | grep -m1 'GL renderer' | tr -s ' ')" > "$out"
echo "scene,binary,run,frames_per_s,signal_ms_median" >> "$out"
for scene in ladar128_nothing flight_nothing; do
  for run in $(seq "$runs"); do
    for binary in "${binaries[@]}"; do
      fps=$("${path[$binary]}" render "$work/$scene.toml" --no-write --timings "$work/t.csv" 2>&1 |
              grep -o '[0-9.]* frames/s' | cut -d' ' -f1)
      median=$(python3 -c "
import csv, statistics, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r['sensor'] == 'ladar']
print(round(statistics.median(float(r['ladar_signal_ms']) for r in rows), 3))" "$work/t.csv")
      echo "$scene,$binary,$run,$fps,$median" | tee -a "$out"
    done
  done
done
