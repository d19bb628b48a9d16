#!/usr/bin/env bash
# The paper's experiment at its budget (docs/results/paper_budget/README.md):
# the 100 000-evaluation runs of the rule variants beside the defaults, then
# Curling, the arm and HardMaze at 500 000 evaluations, all six algorithms,
# seeds SEEDS (1-5). Resumable: run it again to continue, complete runs are
# skipped. Then the figures, the tables and the claims into
# docs/results/paper_budget/. Campaign folders go under OUT (runs/campaigns).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
campaign="$root/build/apps/campaign/serene_campaign"
out=${OUT:-$root/runs/campaigns}
grid="--tasks curling,redarm,hardmaze --seeds ${SEEDS:-1-5}"
variants="$out/variants_100k"
"$campaign" $grid --algos serene,cmame --budget 100000 --out "$variants/default"
"$campaign" $grid --algos cmame --budget 100000 --out "$variants/cmame_released" -- --cmame-ranking released
"$campaign" $grid --algos cmame --budget 100000 --out "$variants/cmame_entered_first" -- --cmame-ranking entered-first
"$campaign" $grid --algos serene --budget 100000 --out "$variants/serene_sigma_at_bootstrap" -- --emitter-sigma-at bootstrap
"$campaign" $grid --algos serene --budget 100000 --out "$variants/serene_bootstrap_released" -- --bootstrap-rule released
"$campaign" $grid --algos serene --budget 100000 --out "$variants/parallel_emitters_4" -- --parallel-emitters 4
"$campaign" $grid --algos serene,ns,nsga2,me,cmame,rnd --budget 500000 --checkpoint-every 50000 \
  --out "$out/paper_budget"
results="$root/docs/results/paper_budget"
mkdir -p "$results"
/usr/bin/python3 "$root/scripts/plot_campaign.py" "$out/paper_budget"
/usr/bin/python3 "$root/scripts/paper_claims.py" "$out/paper_budget" --variants "$variants" --out "$results"
cp "$out/paper_budget/summary.csv" "$out/paper_budget/summary.md" "$out/paper_budget/figures/"*.png "$results/"
