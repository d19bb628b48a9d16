#!/usr/bin/env bash
# The installed package (docs/install.md): cmake --install into a prefix that
# is then moved elsewhere, tests/install_consumer built against it with
# find_package(serene), and an installed task binary run with its default
# assets, which it must find in the moved prefix. Usage: test-install.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/installed" > "$work/install.log"
mv "$work/installed" "$work/prefix"
cmake -S "$root/tests/install_consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
"$work/consumer/serene_consumer"

"$work/prefix/bin/serene_hardmaze" --algo rnd --budget 200 --out "$work/run" --quiet
grep -q "\"map\": \"$work/prefix/share/serene/maze_hard.pbm\"" "$work/run/config.json" ||
  { echo "test-install: serene_hardmaze did not take its map from the installed prefix" >&2; exit 1; }
echo "test-install: the moved prefix builds a consumer and runs its binaries"
