#!/usr/bin/env bash
# README's test command: installs what is missing, builds, runs the whole suite,
# then checks the installed package (test-install.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
cd "$root/build"
ctest --output-on-failure -j"$(nproc)"
"$root/scripts/test-install.sh" "$root/build"
