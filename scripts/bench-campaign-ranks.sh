#!/usr/bin/env bash
# Wall time of one campaign over 2 MPI ranks of 1 thread against the same
# campaign in one process, its runs side by side on 2 threads (bench/README.md,
# "MPI: a campaign over ranks"). Each round runs both into fresh folders, in
# alternating order, and prints a Markdown row: seconds of each and the ratio
# ranks / process. The CSV files of both are checked to be identical.
# Usage: scripts/bench-campaign-ranks.sh   (TASK, ALGOS, SEEDS, BUDGET, ROUNDS, MPIRUN override)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
binary="$root/build/apps/campaign/serene_campaign"
[[ -x "$binary" ]] || { echo "build serene_campaign first (scripts/build.sh, MPI found)" >&2; exit 1; }
grid=(--tasks "${TASK:-hardmaze}" --algos "${ALGOS:-ns}" --seeds "${SEEDS:-1-4}" --budget "${BUDGET:-10000}")
rounds=${ROUNDS:-2}
# As root (CI), Open MPI needs --allow-run-as-root; 2 ranks on a small machine need --oversubscribe.
mpirun=${MPIRUN:-"mpirun --allow-run-as-root --oversubscribe -np 2"}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

seconds() {  # wall seconds of "$@", its output dropped
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.1f", b - a }'
}

csv_files() { (cd "$1" && find . -name '*.csv' | sort | xargs cat); }

echo "| round | load before | 1 process, 2 threads (s) | 2 ranks, 1 thread (s) | ranks / process |"
echo "|---|---|---|---|---|"
for round in $(seq "$rounds"); do
  load=$(cut -d' ' -f1 /proc/loadavg)
  one() { seconds "$binary" "${grid[@]}" --parallel runs --threads 2 --out "$scratch/process_$round"; }
  two() { seconds $mpirun "$binary" "${grid[@]}" --threads 1 --out "$scratch/ranks_$round"; }
  if (( round % 2 )); then process=$(one); ranks=$(two); else ranks=$(two); process=$(one); fi
  cmp -s <(csv_files "$scratch/process_$round") <(csv_files "$scratch/ranks_$round") ||
    { echo "round $round: the two campaigns' CSV files differ" >&2; exit 1; }
  awk -v r="$round" -v l="$load" -v p="$process" -v m="$ranks" \
    'BEGIN { printf "| %s | %s | %.1f | %.1f | %.2f |\n", r, l, p, m, m / p }'
done
