#!/usr/bin/env bash
# Start-up time and peak memory per command (docs/bench/README.md, "Start-up"): each command
# run RUNS times (default 7) in turn with the others, wall time and peak resident set from GNU
# time, medians; the shared libraries the binary loads at start and the dynamic loader's share.
# Writes docs/bench/startup.csv.
# Usage: scripts/bench-startup.sh [RUNS] [LITTORAL]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-7}
littoral=${2:-}
if [ -z "$littoral" ]; then
  scripts/setup.sh
  cmake --preset release >/dev/null
  cmake --build --preset release --target littoral
  littoral=build/release/src/app/littoral
fi
work=$(mktemp -d /tmp/littoral-startup.XXXXXX)
trap 'rm -rf "$work"' EXIT
scene=data/demo/lanjaron.toml
# The package and its cache are made once, so that every run below opens them ready.
"$littoral" -q render "$scene" --frames 0:1 --out "$work/warm" >/dev/null

declare -A commands=(
  [version]="$littoral --version"
  [help]="$littoral --help"
  [plan]="$littoral -q plan $scene"
  [info]="$littoral -q info"
  [render_one_frame]="$littoral -q render $scene --frames 0:1 --out"   # + a fresh directory a run
)
order=(version help plan info render_one_frame)
out=docs/bench/startup.csv
{
  echo "# littoral start-up per command: $runs runs each in turn, medians; $(nproc) cores, $(uname -m)"
  echo "# shared libraries loaded at start (ldd): $(ldd "$littoral" | wc -l)"
  echo "command,median_s,min_s,peak_rss_mib"
} > "$out.tmp"
declare -A times rss
for ((run = 0; run < runs; ++run)); do
  for name in "${order[@]}"; do
    cmd=${commands[$name]}
    [ "$name" = render_one_frame ] && cmd="$cmd $work/render_$run"
    /usr/bin/time -o "$work/time" -f "%e %M" $cmd >/dev/null 2>&1
    line=$(tail -1 "$work/time")
    times[$name]+="${line%% *} "
    rss[$name]+="${line##* } "
  done
done
for name in "${order[@]}"; do
  python3 - "$name" "${times[$name]}" "${rss[$name]}" >> "$out.tmp" <<'PY'
import statistics, sys
name, times, rss = sys.argv[1], [float(t) for t in sys.argv[2].split()], [int(k) for k in sys.argv[3].split()]
print(f"{name},{statistics.median(times):.3f},{min(times):.3f},{max(rss) / 1024:.1f}")
PY
done
mv "$out.tmp" "$out"
cat "$out"
