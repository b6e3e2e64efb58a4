#!/usr/bin/env bash
# End-to-end test of `fairway sweep slurm-script` on a real one-node Slurm
# Installs slurm-wlm and munge if they are missing, starts munged,
# slurmctld and slurmd on localhost, submits the generated script for a small
# study, checks that the merged runs.csv and summary.csv are byte-identical
# to a local unsharded run, and stops the daemons it started by their pids.
# Every wait is bounded; a daemon that does not start fails with its log.
set -euo pipefail
cd "$(dirname "$0")/.."
FAIRWAY="$PWD/target/release/fairway"
[ -x "$FAIRWAY" ] || cargo build --release --quiet
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}
trap cleanup EXIT
fail() { echo "slurm-e2e: $*" >&2; for f in "$work"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }; done >&2; exit 1; }

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  echo "== installing slurm-wlm and munge"
  timeout 600 apt-get update -qq || fail "apt-get update failed"
  DEBIAN_FRONTEND=noninteractive timeout 900 apt-get install -y -qq slurm-wlm munge >"$work/apt.log" 2>&1 \
    || fail "cannot install slurm-wlm and munge"
fi

echo "== starting munged"
mkdir -p /etc/munge /run/munge /var/log/munge /var/lib/munge
if [ ! -s /etc/munge/munge.key ]; then
  mungekey --create --keyfile=/etc/munge/munge.key 2>/dev/null || dd if=/dev/urandom of=/etc/munge/munge.key bs=1 count=1024 2>/dev/null
fi
chown -R munge:munge /etc/munge /run/munge /var/log/munge /var/lib/munge 2>/dev/null || true
chmod 0700 /etc/munge; chmod 0600 /etc/munge/munge.key
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  munged --force --foreground --socket="$work/munge.socket" --pid-file="$work/munged.pid" \
    --log-file="$work/munged.log" --key-file=/etc/munge/munge.key >"$work/munged.out.log" 2>&1 &
  pids+=($!)
  export MUNGE_SOCKET="$work/munge.socket"
  for _ in $(seq 50); do munge -n -S "$MUNGE_SOCKET" 2>/dev/null | unmunge -S "$MUNGE_SOCKET" >/dev/null 2>&1 && break; sleep 0.2; done
  munge -n -S "$MUNGE_SOCKET" | unmunge -S "$MUNGE_SOCKET" >/dev/null 2>&1 || fail "munged did not start"
  socket_line="AuthInfo=socket=$MUNGE_SOCKET"
else
  socket_line=""
fi

echo "== starting slurmctld and slurmd"
host=$(hostname)
mkdir -p "$work/state" "$work/spool"
cat >"$work/slurm.conf" <<CONF
ClusterName=fairway
SlurmctldHost=${host}(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
${socket_line}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
NodeName=${host} NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -D -f "$SLURM_CONF" >"$work/slurmctld.out.log" 2>&1 & pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$work/slurmd.out.log" 2>&1 & pids+=($!)
for _ in $(seq 60); do
  sinfo -h -o '%t' 2>/dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o '%t' 2>/dev/null | grep -q idle || fail "the Slurm node did not come up"

echo "== a small study, locally and on Slurm"
cp tests/fixtures/tiny-sweep.toml "$work/study.toml"
start=$(date +%s%N)
"$FAIRWAY" sweep "$work/study.toml" --out "$work/local" --threads 2 >/dev/null 2>&1 || fail "local sweep failed"
local_ms=$(( ($(date +%s%N) - start) / 1000000 ))
"$FAIRWAY" sweep slurm-script "$work/study.toml" --out "$work/cluster" --shards 3 --cpus-per-task 1 \
  --time 00:10:00 >"$work/submit.sh"
start=$(date +%s%N)
timeout 300 bash "$work/submit.sh" --wait >"$work/submit.log" 2>&1 || fail "the Slurm jobs did not finish"
slurm_ms=$(( ($(date +%s%N) - start) / 1000000 ))
"$FAIRWAY" sweep status "$work/cluster" >"$work/status.log" || fail "shards incomplete: $(cat "$work/status.log")"
for f in runs.csv summary.csv; do
  cmp "$work/local/$f" "$work/cluster/$f" || fail "$f differs between Slurm and the local run"
done
echo "slurm-e2e: runs.csv and summary.csv byte-identical; local run ${local_ms} ms, Slurm ${slurm_ms} ms (3 shards + merge)"
