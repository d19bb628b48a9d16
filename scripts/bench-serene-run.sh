#!/usr/bin/env bash
# Times whole SERENE runs of one task binary, each setting in turn, ROUNDS
# times, and prints wall and CPU seconds of every run and the medians. The
# settings are extra flags, one quoted string each ("" for the defaults).
# Runs of one seed give the same files whatever the timing; the last one of
# each setting is kept in OUT_DIR (default: a temporary folder) to compare.
#
#   scripts/bench-serene-run.sh ROUNDS BINARY BUDGET SETTING...
#   scripts/bench-serene-run.sh 2 build/tasks/hardmaze/serene_hardmaze 500000 "" "--math fast" \
#       "--math fast --parallel-emitters 4"
set -euo pipefail

if [[ $# -lt 4 ]]; then
  echo "usage: $0 ROUNDS BINARY BUDGET SETTING..." >&2
  exit 2
fi
rounds=$1 binary=$2 budget=$3
shift 3
[[ $rounds =~ ^[1-9][0-9]*$ ]] || { echo "$0: error: ROUNDS must be a positive integer, got '$rounds'" >&2; exit 2; }
[[ $budget =~ ^[1-9][0-9]*$ ]] || { echo "$0: error: BUDGET must be a positive integer, got '$budget'" >&2; exit 2; }
[[ -x $binary ]] || { echo "$0: error: not an executable: $binary" >&2; exit 2; }
out_dir=${OUT_DIR:-$(mktemp -d)}
mkdir -p "$out_dir"
times=$(mktemp)
lines=$(mktemp)
trap 'rm -f "$times" "$lines"' EXIT
TIMEFORMAT='%R %U %S'  # bash's own `time`: wall, user and system seconds
for ((round = 1; round <= rounds; ++round)); do
  for ((s = 1; s <= $#; ++s)); do
    setting=${!s}
    # The binary's own stderr stays on the terminal; only the timing goes to $times.
    # shellcheck disable=SC2086  # a setting is several flags
    { time "$binary" --algo serene --budget "$budget" --seed 1 --threads 2 \
      --quiet --overwrite --out "$out_dir/setting_$s" $setting 2>&3; } 3>&2 2> "$times"
    read -r wall user system < "$times"
    cpu=$(awk -v user="$user" -v sys="$system" 'BEGIN { printf "%.2f", user + sys }')
    printf 'setting %d [%s]  round %d  wall %s s  cpu %s s  load %s\n' "$s" "$setting" "$round" "$wall" "$cpu" \
      "$(cut -d' ' -f1 /proc/loadavg)" | tee -a "$lines"
  done
done
sort -s -k2,2n "$lines" | awk '
  { key = substr($0, 1, index($0, "]"))
    for (i = 1; i <= NF; ++i) { if ($i == "wall") wall[key] = wall[key] " " $(i + 1); if ($i == "cpu") cpu[key] = cpu[key] " " $(i + 1) }
    if (!(key in seen)) { seen[key] = 1; order[++count] = key } }
  function median(list,   v, n, i, j, t) {
    n = split(list, v, " ")
    for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j) if (v[j] + 0 < v[i] + 0) { t = v[i]; v[i] = v[j]; v[j] = t }
    return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2 }
  END { for (k = 1; k <= count; ++k) printf "%s  median wall %s s, cpu %s s\n", order[k], median(wall[order[k]]), median(cpu[order[k]]) }'
echo "run folders: $out_dir"
