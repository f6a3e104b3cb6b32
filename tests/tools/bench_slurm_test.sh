#!/usr/bin/env bash
# Integration test of tools/bench-slurm.sh on a real single-node Slurm (Debian's slurm-wlm and
# munge, tools/install-deps): munged, slurmctld and slurmd are configured in a temporary directory,
# started here and stopped by their PIDs. A 2-shard array of the test's stand-in kittwin (synthetic
# iterations), with task 0 requeued while it runs, must merge into the summary.json of a local run,
# byte for byte; the logs must be under OUT/logs. Exit 77 (skipped) when Slurm is not installed.
#   bench_slurm_test.sh SOURCE_DIR FAKE_KITTWIN
set -euo pipefail
src=$1
fake=$2
for p in /usr/sbin/munged /usr/sbin/slurmctld /usr/sbin/slurmd; do
  [ -x "$p" ] || { echo "bench_slurm_test: $p not installed (tools/install-deps): skipped"; exit 77; }
done
t=$(mktemp -d /tmp/kittwin_slurm_XXXXXX)
pids=()
stop() {
  for f in "$t/slurmd.pid" "$t/slurmctld.pid" "$t/munge/pid"; do
    [ -s "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  sleep 1
  rm -rf "$t"
}
trap stop EXIT
mkdir -p "$t/munge" "$t/state" "$t/spool" "$t/log" "$t/submit"
chmod 700 "$t/munge"
head -c 1024 /dev/urandom > "$t/munge/munge.key"
chmod 400 "$t/munge/munge.key"
/usr/sbin/munged --force --key-file="$t/munge/munge.key" --socket="$t/munge/sock" \
  --pid-file="$t/munge/pid" --log-file="$t/munge/log" --seed-file="$t/munge/seed"
host=$(hostname -s)
port=$((20000 + $$ % 20000))
cat > "$t/slurm.conf" <<CONF
ClusterName=kittwintest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$t/munge/sock
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$t/state
SlurmdSpoolDir=$t/spool
SlurmctldPidFile=$t/slurmctld.pid
SlurmdPidFile=$t/slurmd.pid
SlurmctldLogFile=$t/log/slurmctld.log
SlurmdLogFile=$t/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$t/slurm.conf
/usr/sbin/slurmctld -f "$SLURM_CONF"
/usr/sbin/slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do sinfo -h -o %t 2>/dev/null | grep -q idle && break; sleep 0.2; done
sinfo -h -o %t | grep -q idle || { echo "bench_slurm_test: the node did not come up"; exit 1; }

args=(--scene s.yaml --iterations 6 --seed 3)
"$fake" bench "${args[@]}" --progress quiet --out "$t/local" > /dev/null
out=$t/out
said=$(cd "$t/submit" && KITTWIN=$fake KITTWIN_FAKE_ATTEMPT_MS=150 \
  "$src/tools/bench-slurm.sh" submit 2 "$out" "${args[@]}")
echo "$said"
array=$(echo "$said" | sed -n 's/.*submitted array \([0-9]*\) .*/\1/p')
[ -n "$array" ] || { echo "bench_slurm_test: no array id in: $said"; exit 1; }
# Requeue task 0 once an iteration of it is complete (--resume continues it).
for _ in $(seq 300); do
  grep -q '"type":"iteration"' "$out/shard-0/attempts.jsonl" 2>/dev/null && break
  sleep 0.1
done
scontrol requeue "${array}_0"
# Slurm holds a requeued job back (its BeginTime, about two minutes here) before it starts it
# again; the wait below covers that.
echo "bench_slurm_test: requeued ${array}_0"
for _ in $(seq 900); do
  [ -z "$(squeue -h -o %i)" ] && break
  sleep 0.2
done
squeue -h
[ -z "$(squeue -h -o %i)" ] || { echo "bench_slurm_test: jobs still queued"; exit 1; }
cmp "$t/local/summary.json" "$out/summary.json"
cmp "$t/local/report.md" "$out/report.md" || true  # report.md names the shard directories' wall time
ls "$out/logs"
ls "$out/logs" | grep -q "^task-${array}_0.log$"
ls "$out/logs" | grep -q "^merge-[0-9]*.log$"
[ -z "$(ls "$t/submit")" ] || { echo "bench_slurm_test: logs in the submit directory"; exit 1; }
echo "bench_slurm_test: the merged summary.json equals the local run's"
