#!/usr/bin/env bash
# The soak (docs/reliability.md, "Soak"): a scripted `littoral fly` of MINUTES (default 10) at
# 300 m/s, circling (radius 2.9 km) over the benchmark's large package (the Lanjaron DTM refined
# x8 with fractal detail: 3.1 m cells, `littoral bench clipmap --packages-only`) served by nginx
# on loopback, streaming. GDAL's caches are kept small (CPL_VSIL_CURL_CACHE_SIZE 1 MB,
# GDAL_CACHEMAX 16 MB), far smaller than the package, so the flight keeps reading the server.
# Writes out/soak/flight.csv (a row a frame: fly --timings) and out/soak/summary.txt: resident
# memory after the first minute against the rest, frame and level-update times, frames over 3x
# the median and whether a read on the render thread (a blocking fill) coincided, the counters.
# Usage: scripts/soak.sh [MINUTES] [LITTORAL]   (SOAK_ENV="VAR=value ..." adds to the flight's
# environment, e.g. MALLOC_ARENA_MAX=1)
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=${1:-10}
littoral=${2:-}
[ -n "$littoral" ] || littoral=$(scripts/release-littoral.sh)
out=$PWD/out/soak
mkdir -p "$out"
"$littoral" -q bench clipmap --packages-only --out "$out" >/dev/null
large=$out/packages/large
[ -f "$large/manifest.json" ] || { echo "soak: no large package at $large" >&2; exit 1; }

port=$((20000 + RANDOM % 30000))
mkdir -p "$out/nginx"
cat > "$out/nginx/nginx.conf" <<CONF
daemon off; master_process off; worker_processes 1;
error_log $out/nginx/error.log; pid $out/nginx/nginx.pid;
events { worker_connections 64; }
http {
  access_log off;
  client_body_temp_path $out/nginx/body; proxy_temp_path $out/nginx/proxy;
  fastcgi_temp_path $out/nginx/fastcgi; uwsgi_temp_path $out/nginx/uwsgi; scgi_temp_path $out/nginx/scgi;
  server { listen 127.0.0.1:$port; root $out/packages; }
}
CONF
/usr/sbin/nginx -p "$out/nginx/" -e "$out/nginx/startup.log" -c "$out/nginx/nginx.conf" &
nginx_pid=$!
trap 'kill $nginx_pid 2>/dev/null || true' EXIT
sleep 0.5

# The circle's start: west of the package's centre by its radius, heading north, turning right.
start=$(python3 - "$large/manifest.json" <<'PY'
import json, math, sys
g = json.load(open(sys.argv[1]))["grid"]["extent_geodetic"]
lat = (g["south_deg"] + g["north_deg"]) / 2
lon = (g["west_deg"] + g["east_deg"]) / 2
radius_m = 10.0 / math.radians(0.2)   # 10 m and 0.2 degrees a frame
print(f"{lat:.6f} {lon - radius_m / (111320.0 * math.cos(math.radians(lat))):.6f}")
PY
)
read -r lat lon <<< "$start"
cat > "$out/soak.toml" <<SCENE
# The soak's scene: one 96 x 72 camera over the served large package (scripts/soak.sh).
[scene]
name = "soak"
anchor = { lat_deg = 36.958, lon_deg = -3.459, height_m = 0.0 }
[terrain]
package = "http://127.0.0.1:$port/large"
[[sensor]]
name = "camera"
width_px = 96
height_px = 72
fov_x_deg = 50.0
position = { lat_deg = $lat, lon_deg = $lon, height_m = 2200.0 }
orientation = { heading_deg = 0.0, pitch_deg = -25.0 }
[output]
images = ["visual"]
SCENE
printf 'press H\nspeed 300\nhold W 100000 2 0\n' > "$out/circle.script"   # level; 10 m and 0.2 degrees a frame

export no_proxy=127.0.0.1 CPL_VSIL_CURL_CACHE_SIZE=1048576 GDAL_CACHEMAX=16 ${SOAK_ENV:-}
# SIGTERM ends the flight as Esc does (the summary is printed).
run=(timeout --foreground -s TERM --kill-after=60 "${minutes}m"
     "$littoral" fly "$out/soak.toml" --script "$out/circle.script" --timings "$out/flight.csv")
[ -n "${DISPLAY:-}" ] || run=(xvfb-run -a -s "-screen 0 640x480x24" "${run[@]}")
echo "soak: flying for $minutes minutes over $large (served on port $port)"
"${run[@]}" > "$out/fly.txt" 2> "$out/fly.log" || true
grep -q "^flew" "$out/fly.txt" || { echo "soak: the flight did not end cleanly:" >&2; tail -5 "$out/fly.log" >&2; exit 1; }

python3 - "$out/flight.csv" "$out/fly.txt" > "$out/summary.txt" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
f = lambda r, k: float(r[k])
after_minute = [r for r in rows if f(r, "wall_s") >= 60.0]
# Memory by minute of the flight: the highest and lowest resident set and the highest heap in
# use (malloc's bytes) in each. The heap rises and falls by tens of MiB within a minute with the
# strips in flight, so growth compares like with like: each later minute's peak against the
# second minute's (the first fills the caches).
minutes = {}
for r in rows:
    minutes.setdefault(int(f(r, "wall_s") // 60), []).append(r)
rss_peaks = {m: max(f(r, "rss_mb") for r in rs) for m, rs in minutes.items()}
rss_lows = {m: min(f(r, "rss_mb") for r in rs) for m, rs in minutes.items()}
heap_peaks = {m: max(f(r, "heap_mb") for r in rs) for m, rs in minutes.items()} if "heap_mb" in rows[0] else {}
later = [m for m in sorted(minutes) if m >= 1]
rss_second = rss_peaks.get(1, float("nan"))
rss_max = max((rss_peaks[m] for m in later), default=float("nan"))
frame = [f(r, "frame_ms") for r in rows[1:]]
update = [f(r, "update_ms") for r in rows[1:]]
med_frame, med_update = statistics.median(frame), statistics.median(update)
slow = [r for r in rows[1:] if f(r, "frame_ms") > 3 * med_frame]
fills = 0
for i, r in enumerate(rows[1:], 1):
    if f(r, "frame_ms") > 3 * med_frame and int(r["blocking_fills"]) > int(rows[i - 1]["blocking_fills"]):
        fills += 1
last = rows[-1]
dist_km = 10.0 * len(rows) / 1000.0
print(open(sys.argv[2]).read().strip())
print(f"flight: {len(rows)} frames, {dist_km:.0f} km at 300 m/s of scene time in {f(last, 'wall_s'):.0f} s of wall time "
      f"({dist_km * 1000 / f(last, 'wall_s'):.0f} m/s of wall time)")
print(f"resident memory: peak {rss_second:.1f} MiB in the second minute, {rss_max:.1f} MiB at most after it "
      f"(growth {100 * (rss_max - rss_second) / rss_second:.1f} %), {f(last, 'rss_mb'):.1f} MiB at the end; "
      f"GDAL's block cache {f(after_minute[0], 'gdal_cache_mb') if after_minute else 0:.1f} MiB after the first minute, "
      f"{max(f(r, 'gdal_cache_mb') for r in rows):.1f} MiB at most")
print("resident memory by minute, lowest-highest (MiB): " +
      ", ".join(f"{rss_lows[m]:.0f}-{rss_peaks[m]:.0f}" for m in sorted(minutes)))
if heap_peaks:
    print("malloc's bytes in use by minute, highest (MiB): " + ", ".join(f"{heap_peaks[m]:.0f}" for m in sorted(minutes)) +
          f"; the rest of the resident set at the end {f(last, 'rss_mb') - f(last, 'heap_mb'):.0f} MiB")
print(f"frame ms: median {med_frame:.1f}, max {max(frame):.1f}; {len(slow)} frames over 3x the median, "
      f"{fills} of them with a blocking fill")
print(f"level update ms: median {med_update:.2f}, p99 {sorted(update)[int(0.99 * (len(update) - 1))]:.2f}, max {max(update):.1f}")
print(f"streaming: {last['strips_served']} strips, {int(last['bytes_read']) / 2**20:.0f} MiB read, "
      f"{last['blocking_fills']} blocking fills, {last['levels_waiting']} level updates waited, "
      f"{last['levels_deferred']} put off by the budget, {last['read_failures']} reads failed, "
      f"latency max {f(last, 'latency_ms_max'):.0f} ms")
PY
cat "$out/summary.txt"
