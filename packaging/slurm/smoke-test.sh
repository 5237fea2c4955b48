#!/bin/bash
# Single-node Slurm smoke test of passage-cli batch: munged, slurmctld and
# slurmd on this machine, a 4-task job array (passage-batch.sbatch) over a
# manifest of 8 plans, then a check that every job has exactly one "ok"
# result line across the 4 parts and that they equal a run without Slurm.
#
#   sudo packaging/slurm/smoke-test.sh [PASSAGE_CLI] [WORK_DIR]
#
# PASSAGE_CLI defaults to build/release/app/passage-cli. Needs root (it
# installs slurm-wlm and munge with apt-get when missing, and starts the
# daemons, which it stops again on exit; it uses its own slurm.conf in
# WORK_DIR, so /etc/slurm is not touched). Debian 12 (Slurm 22.05).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
cli=$(realpath "${1:-$source_dir/build/release/app/passage-cli}")
work=$(realpath -m "${2:-$(mktemp -d /tmp/passage-slurm.XXXXXX)}")
tasks=4
start=$(date +%s)

say() { echo "smoke-test: $*"; }
fail() { echo "smoke-test: FAILED: $*" >&2; exit 1; }

[[ -x $cli ]] || fail "no passage-cli at $cli (build it, or give its path)"
[[ $(id -u) -eq 0 ]] || fail "run as root (it starts slurmctld, slurmd and munged)"
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    say "installing slurm-wlm and munge"
    apt-get update -q >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge >/dev/null
fi
mkdir -p "$work"/{state,spool,log,results}
node=$(hostname -s)
cpus=$(nproc)

cat >"$work/slurm.conf" <<CONF
ClusterName=passage-smoke
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
SchedulerType=sched/backfill
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=smoke Nodes=$node Default=YES MaxTime=30 State=UP
CONF
export SLURM_CONF=$work/slurm.conf

# Daemons this script started, stopped on exit (by their own pid files).
munged_pid=/run/munge/passage-smoke-munged.pid # munged runs as munge: not in $work
cleanup() {
    for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$munged_pid"; do
        [[ -s $pidfile ]] && kill "$(cat "$pidfile")" 2>/dev/null || true
    done
}
trap cleanup EXIT

if ! munge -n </dev/null >/dev/null 2>&1; then
    [[ -s /etc/munge/munge.key ]] || { mungekey --create 2>/dev/null || dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 2>/dev/null; }
    chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key
    mkdir -p /run/munge && chown munge:munge /run/munge
    runuser -u munge -- munged --pid-file="$munged_pid" 2>/dev/null || munged --force --pid-file="$munged_pid"
    for _ in $(seq 50); do munge -n </dev/null >/dev/null 2>&1 && break; sleep 0.1; done
    munge -n </dev/null >/dev/null 2>&1 || fail "munged does not answer"
fi
slurmctld -c || fail "slurmctld did not start; see $work/log/slurmctld.log"
slurmd || fail "slurmd did not start; see $work/log/slurmd.log"
for _ in $(seq 100); do
    sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)' && break
    sleep 0.2
done
sinfo -h -o %t | grep -qE '^(idle|mix|alloc)' || fail "node $node not idle: $(sinfo -h -o '%t %E'); see $work/log"
say "slurm up after $(( $(date +%s) - start )) s"

# 8 plans: the paper voyage on a coarse grid over the shipped GFS wind, 8 departures.
cp "$source_dir/tests/data/forecast/gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2" "$work/"
"$cli" preset paper >"$work/paper.json"
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
v = json.load(open(f"{work}/paper.json"))
v["environment"] = {"source": "files", "files": ["gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2"], "outside_forecast": "hold"}
v["speed_loss"].update(weather_direction="data", cform_k=22)
v["grid"] = {"stages": 10, "lateral_nodes": 3, "lateral_spacing_nm": 60, "max_lateral_step": 1}
v.update(land="none", strategies=["fixed-rpm", "variable-rpm"])
departures = [f"2011-01-{15 + h // 24:02d}T{h % 24:02d}:00:00Z" for h in range(12, 12 + 8 * 6, 6)]
with open(f"{work}/manifest.jsonl", "w") as f:
    f.write(json.dumps({"id": "tokyo-sf", "voyage": v, "departures": departures}) + "\n")
PY

cd "$work"
PASSAGE_CLI=$cli sbatch --wait --array=0-$((tasks - 1)) --output="$work/log/task-%a.log" \
    "$here/passage-batch.sbatch" "$work/manifest.jsonl" "$work/results" >/dev/null ||
    fail "the array did not finish cleanly: $(cat "$work"/log/task-*.log 2>/dev/null)"
"$cli" batch "$work/manifest.jsonl" --out "$work/serial.jsonl" >/dev/null || fail "the serial run failed"

python3 - "$work" "$tasks" <<'PY' || exit 1
import glob, json, sys
work, tasks = sys.argv[1], int(sys.argv[2])
parts = sorted(glob.glob(f"{work}/results/part.*.jsonl"))
assert len(parts) == tasks, f"expected {tasks} parts, got {parts}"
lines = [l for p in parts for l in open(p).read().splitlines()]
ids = [json.loads(l)["id"] for l in lines]
expected = [f"tokyo-sf/d{i}" for i in range(8)]
assert sorted(ids) == sorted(expected), f"ids {sorted(ids)}; expected each of {expected} once"
assert all(json.loads(l)["status"] == "ok" for l in lines), "a job is not ok"
serial = open(f"{work}/serial.jsonl").read().splitlines()
assert sorted(lines) == sorted(serial), "the array's lines differ from a run without Slurm"
print(f"smoke-test: {len(lines)} result lines in {tasks} parts, each job once, equal to the serial run")
PY
say "passed in $(( $(date +%s) - start )) s (work dir $work)"
