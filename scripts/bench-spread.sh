#!/usr/bin/env bash
# Batch latency of the MPI spread against local evaluation (bench/README.md,
# "MPI: batch latency of the spread"): for each task and batch size, milliseconds per batch for
#   local2  one process, 2 threads (no MPI)
#   alone1  2 ranks, 1 thread each, rank 0 evaluating alone (what a batch
#           under kMinSpreadBatch gets)
#   spread1 2 ranks, 1 thread each, the batch spread over both
# Each figure is the best of REPEATS runs (the machine may be shared).
# Usage: scripts/bench-spread.sh   (TASKS, BATCHES, BATCHES_TIMED, REPEATS, MPIRUN override)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
binary="$root/build/bench/serene_spread_latency"
[[ -x "$binary" ]] || { echo "build serene_spread_latency first (scripts/build.sh, MPI found)" >&2; exit 1; }
tasks=${TASKS:-"hardmaze redarm"}
batch_sizes=${BATCHES:-"12 24 50 100 200"}
timed=${BATCHES_TIMED:-20}
repeats=${REPEATS:-3}
# As root (CI), Open MPI needs --allow-run-as-root; 2 ranks on a small machine need --oversubscribe.
mpirun=${MPIRUN:-"mpirun --allow-run-as-root --oversubscribe -np 2"}

best() {  # best ms_per_batch of `repeats` runs of "$@"
  local best_ms=""
  for _ in $(seq "$repeats"); do
    local ms
    ms=$("$@" | sed -n 's/.*ms_per_batch=\([0-9.]*\).*/\1/p')
    if [[ -z "$best_ms" ]] || awk -v a="$ms" -v b="$best_ms" 'BEGIN { exit !(a < b) }'; then best_ms=$ms; fi
  done
  echo "$best_ms"
}

echo "| task | batch | local2 ms | alone1 ms | spread1 ms | spread1 / alone1 | spread1 / local2 |"
echo "|---|---|---|---|---|---|---|"
for task in $tasks; do
  for batch in $batch_sizes; do
    args=(--task "$task" --batch "$batch" --batches "$timed")
    local2=$(best "$binary" "${args[@]}" --threads 2)
    alone1=$(best $mpirun "$binary" "${args[@]}" --threads 1 --spread 0)
    spread1=$(best $mpirun "$binary" "${args[@]}" --threads 1 --spread 1)
    awk -v t="$task" -v b="$batch" -v l="$local2" -v a="$alone1" -v s="$spread1" \
      'BEGIN { printf "| %s | %s | %.3f | %.3f | %.3f | %.2f | %.2f |\n", t, b, l, a, s, s / a, s / l }'
  done
done
