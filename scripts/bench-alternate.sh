#!/usr/bin/env bash
# Compares two serene_bench builds under the same machine load: runs them in
# turn, ROUNDS times each, one repetition a run, and prints for every
# benchmark the mean and the best of its rate counter (episodes/s, items/s).
# This machine's speed drifts for minutes at a time (bench/README.md), so
# only runs interleaved like this compare two builds.
#
#   scripts/bench-alternate.sh ROUNDS FILTER BENCH_BEFORE BENCH_AFTER
#   scripts/bench-alternate.sh 6 CurlingSoa /tmp/before/build/bench/serene_bench build/bench/serene_bench
set -euo pipefail

if [[ $# -ne 4 ]]; then
  echo "usage: $0 ROUNDS FILTER BENCH_BEFORE BENCH_AFTER" >&2
  exit 2
fi
rounds=$1 filter=$2
binaries=("$3" "$4")
[[ $rounds =~ ^[1-9][0-9]*$ ]] || { echo "$0: error: ROUNDS must be a positive integer, got '$rounds'" >&2; exit 2; }
for binary in "${binaries[@]}"; do
  [[ -x $binary ]] || { echo "$0: error: not an executable: $binary" >&2; exit 2; }
done

for ((round = 1; round <= rounds; ++round)); do
  for binary in "${binaries[@]}"; do
    # A benchmark line ends in counters such as episodes/s=4.94k/s or items_per_second=3.2M/s.
    "$binary" --benchmark_filter="$filter" --benchmark_repetitions=1 2>/dev/null |
      awk -v binary="$binary" '/^BM_/ {
        for (i = 2; i <= NF; ++i) if ($i ~ /=/) {
          split($i, pair, "="); value = pair[2]; scale = 1
          if (value ~ /k\/s$/) scale = 1e3; else if (value ~ /M\/s$/) scale = 1e6; else if (value ~ /G\/s$/) scale = 1e9
          sub(/[kMG]?\/s$/, "", value)
          print binary, $1, pair[1], value * scale
        }
      }'
  done
done | awk '{
  key = $1 " " $2 " " $3; sum[key] += $4; ++n[key]
  if (!(key in best) || $4 > best[key]) best[key] = $4
} END {
  for (key in sum) printf "%s  mean %.4g  best %.4g  (%d runs)\n", key, sum[key] / n[key], best[key], n[key]
}' | sort
