#!/usr/bin/env bash
# pip install . (docs/python.md, "Install") as a user does it offline: a venv over Debian's
# packages (--system-site-packages: NumPy, setuptools, wheel), the checkout installed into it
# with --no-build-isolation, then the package imported from another folder, where it must take
# the shipped maze from the installed package and run a search on it.
# Usage: test-pip-install.sh [CMAKE_BUILD_DIR]: with a build tree (ctest passes its own), pip
# builds the module there, which takes seconds when it is up to date; without, pip's own
# Release build of everything the module links (minutes). PYTHON: the interpreter of the venv.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"${PYTHON:-/usr/bin/python3}" -m venv --system-site-packages "$work/venv"
SERENE_CMAKE_BUILD_DIR=${1:-} "$work/venv/bin/python" -m pip install --no-build-isolation --no-index --no-cache-dir \
  "$root" > "$work/pip.log" 2>&1 || { cat "$work/pip.log" >&2; echo "test-pip-install: pip install failed" >&2; exit 1; }
mkdir "$work/elsewhere"
cd "$work/elsewhere"
"$work/venv/bin/python" - "$work/venv" <<'PYTHON'
import os
import sys

import numpy as np

import serene

venv = sys.argv[1]
installed = os.path.dirname(serene.__file__)
assert installed.startswith(venv), "serene was imported from %s, not the venv" % installed
maze = serene.tasks.HardMaze(threads=1)
assert maze.settings["map"] == os.path.join(installed, "assets", "maze_hard.pbm"), maze.settings["map"]
outcomes = maze.evaluate(np.zeros((3, maze.problem.genome_size)))
assert outcomes.bd.shape == (3, 2) and np.all((outcomes.bd >= 0) & (outcomes.bd <= 1))
search = serene.algorithms.NoveltySearch(maze, seed=2, budget=400).run(maze)
assert search.done and len(search.archives["novelty"]) > 0
PYTHON
echo "test-pip-install: pip installed serene, which runs from another folder with its own assets"
