#!/usr/bin/env bash
# The binary reading the demo's terrain package from a real nginx on loopback while the server
# fails (docs/reliability.md, "Faults"). GDAL's caches are made small (CPL_VSIL_CURL_CACHE_SIZE,
# GDAL_CACHEMAX) so that, as with a package larger than the caches, every frame goes back to
# the server. Faults are switched by flag files the server's configuration tests on each request.
#   render-killed  the server killed after the third frame of a synchronous render: exit 1, one
#                  message naming the URL and the package level, the frames committed kept and
#                  complete, no temporaries; the server back, --resume gives the served run's bytes;
#                  a streamed render (render.clipmap_streaming) goes on to the last frame instead
#   render-errors  the same with every request answered 500 (GDAL retries 3 times), then 404
#   render-slow    a server throttled to 100 kB/s and 10 requests a second: the same bytes, slower
#   fly            a scripted streamed flight: the server killed for 8 s and started again, then
#                  throttled; the flight never stops, draws coarser while reads fail (one warning),
#                  says when reads work again, and counts the failures (needs an X display: CI runs
#                  the GL tests under Xvfb)
# Usage: stream_faults_test.sh LITTORAL SOURCE_DIR WORK_DIR CASE   (run by CTest, one test per case)
set -euo pipefail
source "$(dirname "$0")/frame_set_checks.sh"   # same_files, no_temporaries, frames_complete, passed
littoral=$1 source_dir=$2 work=$3 case=$4
flight="$source_dir/data/demo/lanjaron_flight.toml"
packages="$work/../stream-packages"   # the prepared package, shared by the cases
rm -rf "$work" && mkdir -p "$work" && cd "$work"
export no_proxy=127.0.0.1 CPL_VSIL_CURL_CACHE_SIZE=32768 GDAL_CACHEMAX=1

fail() { echo "FAIL ($case): $*" >&2; exit 1; }

if [ ! -f "$packages/lanjaron/manifest.json" ]; then
  rm -rf "$packages.tmp" && mkdir -p "$packages.tmp"
  "$littoral" -q prep --dem "$source_dir/data/lanjaron/cnig_mdt_lanjaron_25m.tif" \
    --lcc "$source_dir/data/lanjaron/clc2018_lanjaron_25m.tif" --legend corine --scene "$flight" \
    --out "$packages.tmp/lanjaron" >/dev/null
  rm -rf "$packages" && mv "$packages.tmp" "$packages"
fi

free_port() {
  local port
  for _ in $(seq 1 50); do
    port=$((20000 + RANDOM % 30000))
    (echo > /dev/tcp/127.0.0.1/$port) 2>/dev/null || { echo $port; return; }
  done
  fail "no free port"
}
port=$(free_port)
slow_port=$(free_port)
mkdir -p nginx
cat > nginx/nginx.conf <<CONF
daemon off; master_process off; worker_processes 1;
error_log $work/nginx/error.log; pid $work/nginx/nginx.pid;
events { worker_connections 64; }
http {
  access_log $work/nginx/access.log;
  client_body_temp_path $work/nginx/body; proxy_temp_path $work/nginx/proxy;
  fastcgi_temp_path $work/nginx/fastcgi; uwsgi_temp_path $work/nginx/uwsgi; scgi_temp_path $work/nginx/scgi;
  limit_req_zone \$server_port zone=slow:1m rate=10r/s;
  server {
    listen 127.0.0.1:$port; root $packages;
    location / {
      if (-f $work/fail-500) { return 500; }
      if (-f $work/fail-404) { return 404; }
    }
  }
  server {
    listen 127.0.0.1:$slow_port; root $packages;
    location / { limit_rate 100k; limit_req zone=slow burst=1000; }
  }
}
CONF
nginx_pid=
start_nginx() {
  /usr/sbin/nginx -p "$work/nginx/" -e "$work/nginx/startup.log" -c "$work/nginx/nginx.conf" &
  nginx_pid=$!
  for _ in $(seq 1 100); do (echo > /dev/tcp/127.0.0.1/$port) 2>/dev/null && return; sleep 0.05; done
  fail "nginx did not start (is Debian's nginx installed? scripts/setup.sh installs it): $(cat nginx/startup.log nginx/error.log 2>/dev/null)"
}
stop_nginx() { [ -z "$nginx_pid" ] || { kill "$nginx_pid" 2>/dev/null || true; wait "$nginx_pid" 2>/dev/null || true; nginx_pid=; }; }
trap stop_nginx EXIT
start_nginx

# The flight's scene on the served package (a package scene names no DEM or land cover).
served_scene() {
  sed -e '/^dem = /d;/^vertical_datum = /d;/^resampling = /d;/^lcc = /d;/^legend = /d' \
      -e "s|^\[terrain\]|[terrain]\npackage = \"http://127.0.0.1:$1/lanjaron\"|" "$flight" > "$2"
}
served_scene "$port" served.toml
served_scene "$slow_port" slow.toml

# Renders the served scene into $1 while `$2` (a command) breaks the server after frame 2 is
# committed; expects exit 1 with the message, then mends the server with `$3` and resumes.
render_broken() {
  local out=$1 break_it=$2 mend_it=$3 code=0
  "$littoral" render served.toml --out "$out" >/dev/null 2>"$out.log" &
  local pid=$!
  for _ in $(seq 1 600); do [ -e "$out/camera_000002.json" ] && break; sleep 0.05; done
  eval "$break_it"
  wait $pid || code=$?
  [ "$code" -eq 1 ] || fail "exit code $code with the server broken ($break_it), not 1: $(tail -2 "$out.log")"
  grep -q "^failure: /vsicurl/http://127.0.0.1:$port/lanjaron/[a-z]*\.tif: reading package level [0-9] failed: .*; [1-9][0-9]* of 20 frames written, each one's files complete; the first frame not written is [0-9]* (render again with --resume to finish)" "$out.log" ||
    fail "no message naming the URL, the level and the frames kept ($break_it): $(tail -1 "$out.log")"
  no_temporaries "$out"
  frames_complete "$out"
  [ "$(ls "$out" | wc -l)" -lt 200 ] || fail "the render was not stopped by the server ($break_it)"
  eval "$mend_it"
  "$littoral" -q render served.toml --out "$out" --resume >/dev/null || fail "resume failed"
  same_files whole "$out"
  grep -o "^failure: [^;]*failed" "$out.log" | head -c 300; echo
}

case "$case" in
render-killed)
  "$littoral" -q render served.toml --out whole >/dev/null
  render_broken killed stop_nginx start_nginx
  { cat served.toml; printf '\n[render]\nclipmap_streaming = true\n'; } > streamed.toml
  "$littoral" render streamed.toml --out streamed >/dev/null 2>streamed.log &
  pid=$!
  for _ in $(seq 1 600); do [ -e streamed/camera_000002.json ] && break; sleep 0.05; done
  stop_nginx
  code=0; wait $pid || code=$?
  start_nginx
  [ "$code" -eq 0 ] || fail "the streamed render stopped with exit $code: $(tail -2 streamed.log)"
  [ "$(ls streamed | wc -l)" -eq 200 ] || fail "the streamed render wrote $(ls streamed | wc -l) files, not 200"
  [ "$(grep -c "streaming: the terrain package cannot be read" streamed.log)" -le 1 ] || fail "more than one warning"
  ;;
render-errors)
  "$littoral" -q render served.toml --out whole >/dev/null
  render_broken answered-500 "touch $work/fail-500" "rm $work/fail-500"
  grep -q "HTTP error code: 500.*Retrying again" answered-500.log || fail "GDAL did not retry the 500s: $(tail -1 answered-500.log)"
  render_broken answered-404 "touch $work/fail-404" "rm $work/fail-404"
  ;;
render-slow)
  "$littoral" -q render served.toml --frames 0:4 --out whole >/dev/null
  start=$(date +%s.%N)
  "$littoral" -q render slow.toml --frames 0:4 --out slow >/dev/null
  echo "4 frames from the throttled server in $(echo "$(date +%s.%N) - $start" | bc) s"
  # The sidecars name the scene file and the package's URL (its port), which differ.
  for name in $(ls whole); do
    if [[ "$name" == *.json ]]; then
      sed -e "s/:$slow_port\//:$port\//g" -e 's/slow\.toml/served.toml/' "slow/$name" | cmp -s "whole/$name" - || fail "$name differs"
    else
      cmp -s "whole/$name" "slow/$name" || fail "$name differs"
    fi
  done
  ;;
fly)
  if [ -z "${DISPLAY:-}" ]; then echo "skipped: no X display (CI runs this under Xvfb)"; exit 0; fi
  printf 'speed 300\nhold W 240 2 0\n' > flight.script   # a 40-degree arc, 10 m a frame
  # The faulted flight circles until it is told to stop (SIGTERM ends a flight as Esc does),
  # so that it outlasts the outage at any frame rate.
  printf 'speed 300\nhold W 100000 2 0\n' > circle.script
  "$littoral" fly served.toml --script circle.script --timings killed.csv >killed.out 2>killed.log &
  pid=$!
  rows() { [ -f killed.csv ] && wc -l < killed.csv || echo 0; }
  # The server goes away once the flight has flown 30 frames, for 8 s.
  for _ in $(seq 1 1200); do [ "$(rows)" -gt 30 ] && break; sleep 0.1; done
  stop_nginx; sleep 8; start_nginx
  # Then the flight goes on until the outage has ended and every level is back, and 20 frames more.
  for _ in $(seq 1 1200); do
    grep -q "streaming: the terrain package reads again after" killed.log && [ "$(tail -1 killed.csv | cut -d, -f6)" = 0 ] && break
    sleep 0.1
  done
  back=$(rows)
  for _ in $(seq 1 600); do [ "$(rows)" -gt $((back + 20)) ] && break; sleep 0.1; done
  kill -TERM $pid
  code=0; wait $pid || code=$?
  [ "$code" -eq 0 ] || fail "the flight stopped with exit $code: $(tail -3 killed.log)"
  grep -q "^flew [0-9]* frames" killed.out || fail "the flight did not finish: $(cat killed.out)"
  [ "$(grep -c "streaming: the terrain package cannot be read" killed.log)" -eq 1 ] || fail "not one warning: $(grep streaming killed.log)"
  grep -q "streaming: the terrain package reads again after" killed.log || fail "no recovery: $(grep streaming killed.log)"
  grep -q "reads failed in 1 outages" killed.out || fail "the failures were not counted: $(cat killed.out)"
  [ "$(tail -1 killed.csv | cut -d, -f6)" = 0 ] || fail "the last frame still lacks streamed levels: $(tail -1 killed.csv)"
  cat killed.out
  "$littoral" fly slow.toml --script flight.script >slow.out 2>slow.log || fail "the throttled flight failed: $(tail -3 slow.log)"
  grep -q "flew 240 frames" slow.out || fail "the throttled flight did not finish"
  grep -q "reads failed in 0 outages" slow.out || fail "reads failed on the throttled server: $(cat slow.out)"
  cat slow.out
  ;;
*) fail "unknown case" ;;
esac
stop_nginx
passed
