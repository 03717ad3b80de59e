#!/usr/bin/env bash
# The installed binary in a batch (docs/batch.md, docs/reliability.md), on the bundled scenario
# data/demo/lanjaron_flight.toml:
#   determinism  the same bytes in every file for 1, 2 and 4 threads (--threads and
#                LITTORAL_THREADS) and for shard splits in 2 and in 3, against one whole run
#   resume       --resume renders exactly the frames with a file missing, truncated, or a sidecar
#                that is not the frame's, and the set is then the whole run's
#   interrupt    SIGTERM mid-run: exit 143, a message naming the first frame not written, every
#                frame on disk complete, no temporaries; --resume finishes the set; two SIGTERMs
#                at once: the same clean stop; a second one 0.6 s later: killed at once, and
#                --resume completes the set
#   disk-full    a file-size limit (ulimit -f) and, where it can be mounted, a full tmpfs: exit 1,
#                one message naming the file and the frames kept, no partial frame
# Usage: batch_runs_test.sh LITTORAL SOURCE_DIR WORK_DIR CASE   (run by CTest, one test per case)
set -euo pipefail
source "$(dirname "$0")/frame_set_checks.sh"   # same_files, no_temporaries, frames_complete, passed
littoral=$1 source_dir=$2 work=$3 case=$4
scene="$source_dir/data/demo/lanjaron_flight.toml"
export LITTORAL_CACHE_DIR="$work/../batch-cache"  # the prepared package, shared by the cases
umount "$work/small" 2>/dev/null || true  # left mounted by a run that was killed
rm -rf "$work" && mkdir -p "$work" && cd "$work"

fail() { echo "FAIL ($case): $*" >&2; exit 1; }
render() { "$littoral" -q "$@"; }

case "$case" in
determinism)
  LITTORAL_THREADS=1 render render "$scene" --frames 0:6 --out one >/dev/null
  render --threads 4 render "$scene" --frames 0:6 --out four >/dev/null
  same_files one four
  for shard in 1/2 0/2; do render --threads 2 render "$scene" --frames 0:6 --shard $shard --out halves >/dev/null; done
  same_files one halves
  for shard in 2/3 0/3 1/3; do render render "$scene" --frames 0:6 --shard $shard --out thirds >/dev/null; done
  same_files one thirds
  [ "$(ls one | wc -l)" -eq 60 ] || fail "6 frames of two sensors should be 60 files, not $(ls one | wc -l)"
  ;;
resume)
  render render "$scene" --frames 0:6 --out whole >/dev/null
  cp -r whole partial
  rm partial/camera_000001_visual.png                                  # a file missing
  head -c 1000 whole/ladar_000003.exr > partial/ladar_000003.exr       # a file cut short
  sed -i 's/"frame": 4,/"frame": 40,/' partial/camera_000004.json     # another frame's sidecar
  render render "$scene" --frames 0:6 --out partial --resume > written.txt 2>log.txt ||
    fail "resume failed: $(cat log.txt)"
  listed=$(grep -o '_00000[0-9]' written.txt | sort -u | tr '\n' ' ')
  [ "$listed" = "_000001 _000003 _000004 " ] || fail "resume rendered frames '$listed', not 1, 3 and 4"
  same_files whole partial
  render render "$scene" --frames 0:6 --out partial --resume > again.txt
  [ ! -s again.txt ] || fail "a complete set resumed renders nothing, not $(cat again.txt)"
  ;;
interrupt)
  render render "$scene" --out whole >/dev/null
  "$littoral" render "$scene" --out stopped >/dev/null 2>log.txt &
  pid=$!
  for _ in $(seq 1 600); do [ -e stopped/camera_000001.json ] && break; sleep 0.1; done
  kill -TERM $pid
  code=0; wait $pid || code=$?
  [ "$code" -eq 143 ] || fail "exit code $code after SIGTERM, not 143: $(cat log.txt)"
  grep -q "SIGTERM received; [0-9]* of 20 frames written, each one's files complete; the first frame not written is [0-9]*" log.txt ||
    fail "no message naming the first frame not written: $(cat log.txt)"
  no_temporaries stopped
  frames_complete stopped
  [ "$(ls stopped | wc -l)" -lt 200 ] || fail "the run was not stopped early"
  render render "$scene" --out stopped --resume >/dev/null
  same_files whole stopped
  # One request delivered twice at once (as `timeout` does: the command, then its process group)
  # is one request: the same clean stop.
  "$littoral" render "$scene" --out twice >/dev/null 2>log.txt &
  pid=$!
  for _ in $(seq 1 600); do [ -e twice/camera_000001.json ] && break; sleep 0.1; done
  kill -TERM $pid; kill -TERM $pid
  code=0; wait $pid || code=$?
  [ "$code" -eq 143 ] || fail "exit code $code after a doubled SIGTERM, not 143: $(cat log.txt)"
  grep -q "SIGTERM received; [0-9]* of 20 frames written" log.txt || fail "a doubled SIGTERM did not stop cleanly: $(cat log.txt)"
  no_temporaries twice
  frames_complete twice
  # A second signal half a second or more later ends the run at once, like SIGKILL (if the run
  # has not stopped by then): temporaries may remain, and a frame caught while its files were
  # being renamed is found incomplete by --resume and rendered again.
  "$littoral" render "$scene" --out killed >/dev/null 2>log.txt &
  pid=$!
  for _ in $(seq 1 600); do [ -e killed/camera_000001.json ] && break; sleep 0.1; done
  kill -TERM $pid; sleep 0.6; kill -TERM $pid 2>/dev/null || true
  code=0; wait $pid || code=$?
  [ "$code" -eq 143 ] || fail "exit code $code after two SIGTERMs, not 143: $(cat log.txt)"
  render render "$scene" --out killed --resume >/dev/null
  rm -f killed/.partial-*
  same_files whole killed
  ;;
disk-full)
  # Every file over 500 KiB refused: the first frame's EXR fails.
  code=0; (ulimit -f 500; "$littoral" -q render "$scene" --frames 0:3 --out limited >/dev/null 2>log.txt) || code=$?
  [ "$code" -eq 1 ] || fail "exit code $code at the file-size limit, not 1: $(cat log.txt)"
  grep -q "cannot write .*limited/ladar_000000.exr.*0 of 3 frames written.*the first frame not written is 0" log.txt ||
    fail "the message does not name the file and the frames kept: $(cat log.txt)"
  [ -z "$(ls -A limited)" ] || fail "files left at the limit: $(ls -A limited)"
  # A file system that fills up part way through.
  mkdir -p small
  if mount -t tmpfs -o size=12m tmpfs small 2>/dev/null; then
    trap 'umount "$work/small"' EXIT
    code=0; "$littoral" -q render "$scene" --out small/frames >/dev/null 2>log.txt || code=$?
    [ "$code" -eq 1 ] || fail "exit code $code on a full disk, not 1: $(cat log.txt)"
    grep -q "cannot write .*small/frames/[a-z]*_0000[0-9][0-9]\.[a-z]*.*KiB free); [1-9][0-9]* of 20 frames written" log.txt ||
      fail "the message does not name the file, the space and the frames kept: $(cat log.txt)"
    no_temporaries small/frames
    frames_complete small/frames
    umount "$work/small" && trap - EXIT
  else
    echo "skipped the full tmpfs: mount -t tmpfs is not permitted here (the file-size limit was tested)"
  fi
  ;;
*) fail "unknown case" ;;
esac
passed
