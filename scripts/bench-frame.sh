#!/usr/bin/env bash
# The coastal frame's cost before and after a change, side by side on one machine: builds the
# release binary of BASE (default 8c06357: the frame before it was rebuilt on the plan, the
# world and one level set for land and sea) in a worktree beside this tree's own, then renders
# with each in turn, RUNS times (default 3), the coastal demo (data/demo/kilauea_coast.toml: 3
# sensors, frame 0, whose update fills every level) and the water pass's flight
# (bench/scenes/coast_flight.toml: 20 frames at 10 Hz, 640 x 360, medians of frames 1-19), with
# --timings. Writes out/bench/frame.csv: per scene, sensor and binary the medians of update_ms,
# draw_ms and their sum, and the after/before ratio of the sum.
#   scripts/bench-frame.sh [BASE]
set -euo pipefail
cd "$(dirname "$0")/.."
base=${1:-8c06357}
runs=${RUNS:-3}
out=out/bench/frame
scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target littoral
worktree=out/bench/frame-base
[ -d "$worktree" ] || git worktree add -f "$worktree" "$base"
(cd "$worktree" && cmake --preset release >/dev/null && cmake --build --preset release --target littoral)
export LITTORAL_CACHE_DIR=$PWD/out/bench/frame-cache
rm -rf "$out"
mkdir -p "$out"
for run in $(seq "$runs"); do
  for which in before after; do
    if [ "$which" = before ]; then bin=$worktree/build/release/src/app/littoral; shaders=$worktree/shaders
    else bin=build/release/src/app/littoral; shaders=$PWD/shaders; fi
    for scene in data/demo/kilauea_coast.toml bench/scenes/coast_flight.toml; do
      name=$(basename "$scene" .toml)
      LITTORAL_SHADER_DIR=$shaders "$bin" -q render "$scene" --out "$out/$which-$run-$name" \
        --timings "$out/$which-$run-$name.csv" >/dev/null
    done
  done
done
python3 - "$out" "$runs" <<'PY'
import csv, statistics, sys
out, runs = sys.argv[1], int(sys.argv[2])
rows = {}
for which in ("before", "after"):
    for run in range(1, runs + 1):
        for name in ("kilauea_coast", "coast_flight"):
            with open(f"{out}/{which}-{run}-{name}.csv") as f:
                for r in csv.DictReader(f):
                    if name == "coast_flight" and int(r["frame"]) == 0:
                        continue  # the first frame fills every level: the demo's row has it
                    key = (name, r["sensor"], which)
                    rows.setdefault(key, []).append((float(r["update_ms"]), float(r["draw_ms"])))
with open(f"{out}/../frame.csv", "w") as f:
    f.write("scene,sensor,binary,samples,update_ms,draw_ms,update_draw_ms,ratio_after_before\n")
    for (name, sensor, which) in sorted(rows, key=lambda k: (k[0], k[1], k[2] != "before")):
        values = rows[(name, sensor, which)]
        up = statistics.median(v[0] for v in values)
        dr = statistics.median(v[1] for v in values)
        total = statistics.median(v[0] + v[1] for v in values)
        before = rows.get((name, sensor, "before"))
        ratio = total / statistics.median(v[0] + v[1] for v in before) if which == "after" and before else ""
        f.write(f"{name},{sensor},{which},{len(values)},{up:.2f},{dr:.2f},{total:.2f},"
                f"{ratio if ratio == '' else format(ratio, '.3f')}\n")
print(open(f"{out}/../frame.csv").read())
PY
