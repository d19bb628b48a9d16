#!/usr/bin/env bash
# The paper's experiment at its budget (docs/results/paper_budget/README.md):
# the 100 000-evaluation runs of the rule variants beside the defaults (seeds
# 1-5), then Curling, the arm and HardMaze at 500 000 evaluations, all six
# algorithms, seeds SEEDS (1-15), and SERENE with --emitter-sigma-scale
# distance beside them. Resumable: run it again to continue, complete runs are skipped. On a
# machine without the campaign folders, the runs whose records are committed
# are restored first, so that they are not run again. Then the run records, the
# tables and the claims (rebuilt from the records) and the figures into
# docs/results/paper_budget/. Campaign folders go under OUT (runs/campaigns).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
campaign="$root/build/apps/campaign/serene_campaign"
out=${OUT:-$root/runs/campaigns}
results="$root/docs/results/paper_budget"
tasks="--tasks curling,redarm,hardmaze"
five="$tasks --seeds 1-5"
grid="$tasks --seeds ${SEEDS:-1-15}"
variants="$out/variants_100k"
if [[ ! -e $out/paper_budget && -e $results/inputs ]]; then
  /usr/bin/python3 "$root/scripts/run_records.py" restore "$results" --into "$out"
fi
"$campaign" $five --algos serene,cmame --budget 100000 --out "$variants/default"
"$campaign" $five --algos cmame --budget 100000 --out "$variants/cmame_released" -- --cmame-ranking released
"$campaign" $five --algos cmame --budget 100000 --out "$variants/cmame_entered_first" -- --cmame-ranking entered-first
"$campaign" $five --algos serene --budget 100000 --out "$variants/serene_sigma_at_bootstrap" -- --emitter-sigma-at bootstrap
"$campaign" $five --algos serene --budget 100000 --out "$variants/serene_bootstrap_released" -- --bootstrap-rule released
"$campaign" $five --algos serene --budget 100000 --out "$variants/parallel_emitters_4" -- --parallel-emitters 4
# --extend: the 5-seed grid of before grows to SEEDS in place.
"$campaign" $grid --algos serene,ns,nsga2,me,cmame,rnd --extend --budget 500000 --checkpoint-every 50000 \
  --out "$out/paper_budget"
# Inside the grid's folder (after it, which must hold campaign.json first), so that
# paper_claims.py reads it as paper_budget/serene_sigma_distance.
"$campaign" $grid --algos serene --budget 500000 --checkpoint-every 50000 \
  --out "$out/paper_budget/serene_sigma_distance" -- --emitter-sigma-scale distance
mkdir -p "$results"
/usr/bin/python3 "$root/scripts/run_records.py" collect "$out/paper_budget" --variants "$variants" --into "$results"
/usr/bin/python3 "$root/scripts/paper_claims.py" --from "$results" --out "$results"
/usr/bin/python3 "$root/scripts/plot_campaign.py" "$out/paper_budget"
cp "$out/paper_budget/summary.csv" "$out/paper_budget/summary.md" "$out/paper_budget/figures/"*.png "$results/"
