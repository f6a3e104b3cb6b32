#!/usr/bin/env bash
# Runs one benchmark as N shards under GNU parallel (Debian's `parallel`), then merges them into
# OUT: the same files one `kittwin bench` run gives. Shards can also run on other machines with
# parallel's --sshlogin (the shard directories must then be copied back before the merge).
#
#   tools/bench-parallel.sh SHARDS OUT [kittwin bench options, without --shard/--out/--jobs]
#   e.g. tools/bench-parallel.sh 4 results/paper --scene scenes/paper_cell.yaml --strategy paper
#   tools/bench-parallel.sh suite SHARDS OUT [kittwin suite options, without --shard/--out]
#       a suite's sets as N shards, merged with `kittwin suite --merge` (OUT/suite.md)
#
# Environment: KITTWIN (the program, default build/kittwin), PARALLEL_JOBS (default: nproc).
set -euo pipefail
command=bench
if [ "${1:-}" = suite ]; then
  command=suite
  shift
fi
if [ $# -lt 2 ]; then
  sed -n '2,12p' "$0" >&2
  exit 2
fi
shards=$1
out=$2
shift 2
case "$shards" in '' | *[!0-9]* | 0) echo "bench-parallel: SHARDS must be a positive integer" >&2; exit 2 ;; esac
kittwin=${KITTWIN:-$(dirname "$0")/../build/kittwin}
jobs=${PARALLEL_JOBS:-$(nproc)}
mkdir -p "$out"
# --halt now,fail=1: stop at the first failing shard; its exit code is ours. A shard whose
# iterations broke (exit code 3) ran: the merge counts them and exits 3.
parallel --will-cite --halt now,fail=1 -j "$jobs" \
  "$kittwin" "$command" "$@" --progress lines --shard '{}/'"$shards" --out "$out/shard-{}" \
  '|| [ $? -eq 3 ]' ::: $(seq 0 $((shards - 1)))
shard_dirs=()
for k in $(seq 0 $((shards - 1))); do shard_dirs+=("$out/shard-$k"); done
if [ "$command" = suite ]; then
  "$kittwin" suite --merge "${shard_dirs[@]}" --out "$out"
  echo "bench-parallel: merged $shards suite shards into $out (report: $out/suite.md)"
else
  "$kittwin" merge "${shard_dirs[@]}" --out "$out"
  echo "bench-parallel: merged $shards shards into $out (report: $out/report.md)"
fi
