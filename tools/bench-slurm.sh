#!/usr/bin/env bash
# A Slurm array job for a large benchmark: one array task per shard, then a dependent merge.
#
#   tools/bench-slurm.sh submit SHARDS OUT [kittwin bench options, without --shard/--out/--jobs]
#       submits `sbatch --array=0-(SHARDS-1)` of this script, then the merge after all succeed.
#   (Slurm runs this script itself as `bench-slurm.sh task SHARDS OUT ...` and `... merge SHARDS OUT`.)
#   tools/bench-slurm.sh suite submit SHARDS OUT [kittwin suite options, without --shard/--out]
#       the same for a suite's sets (`kittwin suite --shard`, merged by `kittwin suite --merge`).
#
# Environment: KITTWIN (the program, default build/kittwin next to this script); extra sbatch
# options in SBATCH_ARGS (e.g. "--partition=cpu --time=01:00:00"), given last so that they win.
# Logs: OUT/logs/task-JOB_K.log (appended to when a task is requeued) and OUT/logs/merge-JOB.log.
# A task that fails cancels the merge (no merge left pending); once the task is requeued
# (`scontrol requeue JOB_K`) and done, merge by hand: tools/bench-slurm.sh merge SHARDS OUT.
# `kittwin merge` exits 4 while shards lack iterations.
#SBATCH --job-name=kittwin-bench
#SBATCH --cpus-per-task=1
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
# Under sbatch the script is a copy in the spool directory: KITTWIN must then be absolute.
kittwin=${KITTWIN:-$here/../build/kittwin}
command=bench
self=("$0")
if [ "${1:-}" = suite ]; then
  command=suite
  self=("$0" suite)
  shift
fi
mode=${1:-}
if [ $# -lt 3 ]; then
  sed -n '2,12p' "$0" >&2
  exit 2
fi
shards=$2
out=$3
shift 3
case "$shards" in '' | *[!0-9]* | 0) echo "bench-slurm: SHARDS must be a positive integer" >&2; exit 2 ;; esac
case "$mode" in
  submit)
    mkdir -p "$out/logs"
    out=$(readlink -f "$out")
    kittwin_abs=$(readlink -f "$kittwin")
    # shellcheck disable=SC2086
    array=$(sbatch --parsable --open-mode=append --output="$out/logs/task-%A_%a.log" \
      ${SBATCH_ARGS:-} --array=0-$((shards - 1)) \
      --export=ALL,KITTWIN="$kittwin_abs" "${self[@]}" task "$shards" "$out" "$@")
    array=${array%%;*}  # --parsable prints "id" or "id;cluster"
    # shellcheck disable=SC2086
    merge=$(sbatch --parsable --open-mode=append --output="$out/logs/merge-%j.log" \
      --kill-on-invalid-dep=yes ${SBATCH_ARGS:-} --dependency=afterok:"$array" \
      --export=ALL,KITTWIN="$kittwin_abs" "${self[@]}" merge "$shards" "$out")
    merge=${merge%%;*}
    echo "bench-slurm: submitted array $array ($shards shards) and its merge $merge into $out" ;;
  task)
    k=${SLURM_ARRAY_TASK_ID:?task mode runs inside a Slurm array job}
    # --resume: a requeued task continues where it was cut. Broken iterations (exit code 3) are
    # a result, not a failed task: the merge counts them and exits 3.
    rc=0
    "$kittwin" "$command" "$@" --progress lines --resume --shard "$k/$shards" --out "$out/shard-$k" ||
      rc=$?
    [ "$rc" -eq 3 ] && rc=0
    exit "$rc" ;;
  merge)
    dirs=()
    for k in $(seq 0 $((shards - 1))); do dirs+=("$out/shard-$k"); done
    if [ "$command" = suite ]; then
      exec "$kittwin" suite --merge "${dirs[@]}" --out "$out"
    fi
    exec "$kittwin" merge "${dirs[@]}" --out "$out" ;;
  *)
    echo "bench-slurm: first argument must be submit, task or merge" >&2
    exit 2 ;;
esac
