#!/usr/bin/env bash
# README's first command: installs what is missing, builds, runs the default
# campaign (SERENE, NS and random search on the redundant arm, seeds 1-3) and
# draws its figures and summary table, printing their paths.
# BUDGET (20000 evaluations a run) and SEEDS (1-3) change the grid; results go
# to runs/default/budget_<BUDGET>/, and a second call reuses the runs already
# complete there.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
budget=${BUDGET:-20000}
out="$root/runs/default/budget_$budget"
"$root/build/apps/campaign/serene_campaign" --tasks redarm --algos serene,ns,rnd --seeds "${SEEDS:-1-3}" \
  --budget "$budget" --out "$out"
/usr/bin/python3 "$root/scripts/plot_campaign.py" "$out"
