#!/usr/bin/env bash
# Start-up time and peak memory per command (docs/bench/README.md, "Start-up"): each command
# run RUNS times (default 7) in turn with the others, wall time and peak resident set from GNU
# time, medians; the shared libraries each binary loads at start. With BASELINE (another
# littoral binary) both binaries run each command in turn, side by side (this VM's speed drifts
# by tens of per cent over an hour). Writes docs/bench/startup.csv.
# Usage: scripts/bench-startup.sh [RUNS] [LITTORAL] [BASELINE]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-7}
littoral=${2:-}
baseline=${3:-}
[ -n "$littoral" ] || littoral=$(scripts/release-littoral.sh)
work=$(mktemp -d /tmp/littoral-startup.XXXXXX)
trap 'rm -rf "$work"' EXIT
scene=data/demo/lanjaron.toml
# The package and its cache are made once, so that every run below opens them ready.
"$littoral" -q render "$scene" --frames 0:1 --out "$work/warm" >/dev/null

binaries=(littoral)
[ -n "$baseline" ] && binaries+=(baseline)
declare -A path=([littoral]=$littoral [baseline]=$baseline)
order=(version help plan info render_one_frame)
arguments() {   # the command line of a case after the binary; render writes to a fresh directory
  case $1 in
    version) echo "--version" ;;
    help) echo "--help" ;;
    plan) echo "-q plan $scene" ;;
    info) echo "-q info" ;;
    render_one_frame) echo "-q render $scene --frames 0:1 --out $work/render_$2_$3" ;;
  esac
}
declare -A times rss
for ((run = 0; run < runs; ++run)); do
  for name in "${order[@]}"; do
    for binary in "${binaries[@]}"; do
      # shellcheck disable=SC2046
      /usr/bin/time -o "$work/time" -f "%e %M" "${path[$binary]}" $(arguments "$name" "$binary" "$run") >/dev/null 2>&1
      line=$(tail -1 "$work/time")
      times[$binary.$name]+="${line%% *} "
      rss[$binary.$name]+="${line##* } "
    done
  done
done
out=docs/bench/startup.csv
{
  echo "# littoral start-up per command: $runs runs each in turn, medians; $(nproc) cores, $(uname -m)"
  for binary in "${binaries[@]}"; do
    echo "# $binary: ${path[$binary]}, $(ldd "${path[$binary]}" | wc -l) shared libraries loaded at start (ldd)"
  done
  echo "binary,command,median_s,min_s,peak_rss_mib"
  for binary in "${binaries[@]}"; do
    for name in "${order[@]}"; do
      python3 - "$binary" "$name" "${times[$binary.$name]}" "${rss[$binary.$name]}" <<'PY'
import statistics, sys
binary, name = sys.argv[1], sys.argv[2]
times, rss = [float(t) for t in sys.argv[3].split()], [int(k) for k in sys.argv[4].split()]
print(f"{binary},{name},{statistics.median(times):.3f},{min(times):.3f},{max(rss) / 1024:.1f}")
PY
    done
  done
} > "$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
