#!/usr/bin/env bash
# A real Slurm cluster on this one machine (munge + slurmctld + slurmd, Debian's slurm-wlm),
# running docs/batch.md's job array on the bundled scenario data/demo/lanjaron_flight.toml:
#   1. the scenario whole, in one job, and split into 4 shards as a job array; the union of the
#      shards must be the whole run's bytes, file for file;
#   2. the array again, one shard cancelled with `scancel` once it has written a frame, and that
#      shard resubmitted with --resume: the set must again be the whole run's bytes.
# Prints the wall time of the one-job run and of the 4-shard array (first task start to last
# task end, and submission to the last task gone). Needs root (it starts the daemons); exits 0 with a "skipped" line when the
# Slurm or munge packages are missing. Everything lives under WORK_DIR (default build/slurm),
# and the daemons are stopped on exit.
#   scripts/slurm-local.sh [LITTORAL [WORK_DIR]]   (default build/test/src/app/littoral)
#
# On your own cluster: the same sbatch script (docs/batch.md) with --out and
# LITTORAL_CACHE_DIR on a shared filesystem every node mounts; prepare the terrain package once
# beforehand (`littoral prep … --scene scenario.toml`) or let the first task do it into the
# shared cache; set LITTORAL_THREADS to --cpus-per-task; resubmit a failed or cancelled task
# with --resume.
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$PWD
littoral=$(realpath "${1:-build/test/src/app/littoral}")
work=$(realpath -m "${2:-build/slurm}")
scene="$source_dir/data/demo/lanjaron_flight.toml"

for tool in slurmctld slurmd sbatch squeue scancel munged; do
  if ! command -v "$tool" >/dev/null; then
    echo "slurm-local: skipped, $tool is not installed (apt-get install slurmctld slurmd slurm-client munge)"
    exit 0
  fi
done
if [ "$(id -u)" -ne 0 ]; then
  echo "slurm-local: skipped, it needs root to start munged, slurmctld and slurmd"
  exit 0
fi
[ -x "$littoral" ] || { echo "slurm-local: no littoral binary at $littoral" >&2; exit 1; }

rm -rf "$work" && mkdir -p "$work"/{state,spool,logs,cache}
host=$(hostname -s)
cpus=$(nproc)
export SLURM_CONF="$work/slurm.conf"
cat > "$SLURM_CONF" <<EOF
ClusterName=littoral-local
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/logs/slurmctld.log
SlurmdLogFile=$work/logs/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
KillWait=30
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

stop_daemons() {
  [ -f "$work/slurmd.pid" ] && kill "$(cat "$work/slurmd.pid")" 2>/dev/null || true
  [ -f "$work/slurmctld.pid" ] && kill "$(cat "$work/slurmctld.pid")" 2>/dev/null || true
  [ -n "${munge_pid:-}" ] && kill "$munge_pid" 2>/dev/null || true
  [ -n "${munge_dir:-}" ] && rm -rf "$munge_dir" || true
}
trap stop_daemons EXIT

# munge: its own socket and key, run as the munge user as it insists, in a directory of its own
# under /tmp: the munge user cannot reach WORK_DIR when a parent of it is private (mode 700).
munge_dir=$(mktemp -d /tmp/littoral-munge.XXXXXX)
dd if=/dev/urandom of="$munge_dir/munge.key" bs=1024 count=1 status=none
chown -R munge:munge "$munge_dir" && chmod 755 "$munge_dir" && chmod 400 "$munge_dir/munge.key"
runuser -u munge -- munged --key-file="$munge_dir/munge.key" --socket="$munge_dir/munge.socket" \
  --pid-file="$munge_dir/munged.pid" --log-file="$munge_dir/munged.log" --seed-file="$munge_dir/seed"
munge_pid=$(cat "$munge_dir/munged.pid")
echo "AuthInfo=socket=$munge_dir/munge.socket" >> "$SLURM_CONF"

slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 1 60); do
  sinfo -h -o '%T' 2>/dev/null | grep -qE '^idle' && break
  sleep 1
done
sinfo -h -o '%T' | grep -qE '^idle' || { echo "slurm-local: the node never became idle" >&2; cat "$work/logs/"*.log >&2; exit 1; }
echo "slurm-local: cluster up ($host, $cpus CPUs)"

# The job script of docs/batch.md, with this machine's paths.
cat > "$work/job.sh" <<EOF
#!/bin/bash
#SBATCH --cpus-per-task=1
#SBATCH --output=$work/logs/%x-%A_%a.out
set -euo pipefail
export LITTORAL_CACHE_DIR=$work/cache LITTORAL_THREADS=1 LITTORAL_SHADER_DIR=$source_dir/shaders
shards=\${SHARDS:-\$SLURM_ARRAY_TASK_COUNT}
echo "task start \$(date +%s.%N)"
"$littoral" -q render "$scene" --out "\$OUT" --shard "\${SLURM_ARRAY_TASK_ID}/\$shards" \${RESUME:-} \
  --timings "\$OUT/../timings-\${SLURM_JOB_NAME}-\${SLURM_ARRAY_TASK_ID}.csv" >/dev/null
echo "task end \$(date +%s.%N)"
EOF
chmod +x "$work/job.sh"

fail() { echo "slurm-local: FAIL: $*" >&2; exit 1; }
same_files() {
  diff <(ls -A "$1") <(ls -A "$2") >&2 || fail "$1 and $2 hold different files"
  for name in $(ls -A "$1"); do cmp -s "$1/$name" "$2/$name" || fail "$name differs between $1 and $2"; done
}
elapsed() { echo "$(( $(date +%s%N) / 1000000 - $1 ))"; }
# Submits the job script with these sbatch options and waits for every task (polling squeue
# every 0.2 s: sbatch --wait polls too slowly to time a short job).
submit_and_wait() {
  local job
  job=$(sbatch --parsable "$@" "$work/job.sh")
  while squeue -h -j "$job" 2>/dev/null | grep -q .; do sleep 0.2; done
}
# From the first task's start to the last one's end, in seconds, from the job's logs.
task_span() {
  cat "$work"/logs/"$1"-*.out | awk '/^task start/ {s = (s == "" || $3 < s) ? $3 : s} /^task end/ {e = $3 > e ? $3 : e} END {printf "%.1f", e - s}'
}

# The package is prepared once, outside the timings, as the batch docs advise.
LITTORAL_CACHE_DIR="$work/cache" "$littoral" -q plan "$scene" >/dev/null
LITTORAL_CACHE_DIR="$work/cache" LITTORAL_SHADER_DIR="$source_dir/shaders" \
  "$littoral" -q render "$scene" --frames 0:1 --no-write

start=$(( $(date +%s%N) / 1000000 ))
submit_and_wait --job-name=whole --array=0 --export=ALL,SHARDS=1,OUT="$work/whole"
whole_ms=$(elapsed "$start")
start=$(( $(date +%s%N) / 1000000 ))
submit_and_wait --job-name=shards --array=0-3 --export=ALL,OUT="$work/shards"
shards_ms=$(elapsed "$start")
same_files "$work/whole" "$work/shards"
echo "slurm-local: 4 shards as a job array = the whole run, $(ls "$work/whole" | wc -l) files byte for byte"

# A shard cancelled mid-run, then resubmitted with --resume.
job=$(sbatch --parsable --job-name=cancelled --array=0-3 --export=ALL,OUT="$work/cancelled" "$work/job.sh")
for _ in $(seq 1 600); do [ -e "$work/cancelled/camera_000010.json" ] && break; sleep 0.1; done
scancel --signal=TERM --full "${job}_2"
while squeue -h -j "$job" 2>/dev/null | grep -q .; do sleep 0.5; done
log=$(ls "$work"/logs/cancelled-*_2.out)
grep -q "SIGTERM received; .* frames written, each one's files complete; the first frame not written is" "$log" ||
  fail "the cancelled shard did not say which frames it kept: $(cat "$log")"
[ ! -e "$work/cancelled/camera_000014.json" ] || fail "shard 2 finished before it was cancelled"
submit_and_wait --job-name=resumed --array=2 --export=ALL,SHARDS=4,RESUME=--resume,OUT="$work/cancelled"
rm -f "$work"/cancelled/.partial-*
same_files "$work/whole" "$work/cancelled"
echo "slurm-local: shard 2 cancelled ($(grep -o 'SIGTERM received; [0-9]* of [0-9]* frames written' "$log")), resubmitted with --resume: the whole run's bytes"
echo "slurm-local: 20 frames on $cpus CPUs, first task start to last task end: one job $(task_span whole) s," \
  "4-shard array $(task_span shards) s; submission to the last task gone from squeue: $whole_ms ms and $shards_ms ms"
