#!/usr/bin/env bash
# The Curling speed ratio, SoA backend over Box2D, as bench/README.md, "Curling", reports it: runs
# the documented serene_bench command RUNS times (both backends in one process, their
# repetitions interleaved) and prints one line per run with the medians and the ratios
# on 1 and 2 threads. This machine's speed drifts for minutes at a time, so a single
# run says little; several show its range.
#
#   scripts/bench-curling-ratio.sh RUNS [SERENE_BENCH]
#   scripts/bench-curling-ratio.sh 6
set -euo pipefail

if [[ $# -lt 1 || $# -gt 2 ]]; then
  echo "usage: $0 RUNS [SERENE_BENCH]" >&2
  exit 2
fi
runs=$1
bench=${2:-build/bench/serene_bench}
[[ $runs =~ ^[1-9][0-9]*$ ]] || { echo "$0: error: RUNS must be a positive integer, got '$runs'" >&2; exit 2; }
[[ -x $bench ]] || { echo "$0: error: not an executable: $bench (build it with scripts/build.sh)" >&2; exit 2; }

echo "run  soa_1t  box2d_1t  ratio_1t  soa_2t  box2d_2t  ratio_2t  (episodes/s)"
for ((run = 1; run <= runs; ++run)); do
  "$bench" --benchmark_filter=Curling --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
    --benchmark_report_aggregates_only=true 2>/dev/null |
    awk -v run="$run" '
      # A median line: BM_CurlingSoaEpisodes/threads:1/real_time_median ... episodes/s=4.94k/s
      /^BM_Curling.*_median/ {
        backend = ($1 ~ /Soa/) ? "soa" : "box2d"
        threads = ($1 ~ /threads:1\//) ? 1 : 2
        for (i = 2; i <= NF; ++i) if ($i ~ /^episodes\/s=/) {
          value = substr($i, 12); scale = 1
          if (value ~ /k\/s$/) scale = 1e3
          sub(/k?\/s$/, "", value)
          rate[backend, threads] = value * scale
        }
      }
      END {
        for (t = 1; t <= 2; ++t)
          if (!((("soa", t) in rate) && (("box2d", t) in rate))) { print "error: a Curling benchmark did not report" > "/dev/stderr"; exit 1 }
        printf "%3d  %6.0f  %8.0f  %7.1fx  %6.0f  %8.0f  %7.1fx\n", run,
          rate["soa", 1], rate["box2d", 1], rate["soa", 1] / rate["box2d", 1],
          rate["soa", 2], rate["box2d", 2], rate["soa", 2] / rate["box2d", 2]
      }'
done
