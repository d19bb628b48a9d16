#!/usr/bin/env python3
"""Statistical agreement of the ant maze's shipped model with the original geometry.

Replays two independent sets of random genomes (N(0, 1) genes, clipped to [-5, 5]) for full
episodes, one set on the original's box walls and one on the shipped model (border planes,
predefined contact pairs), and compares what the algorithms see: the coverage of a BD grid,
the share of ants rewarded in each area, and the final torso positions (per-axis two-sample
Kolmogorov-Smirnov tests and a 2-D energy-distance permutation test).

    scripts/antmaze_agreement.py BUILD_DIR [--genomes 200] [--threads 2]
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy import stats

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = {
    "box walls (original geometry)": os.path.join(HERE, "..", "tasks", "antmaze", "assets", "ant_maze_box_walls.xml"),
    "shipped (planes, pairs)": os.path.join(HERE, "..", "tasks", "antmaze", "assets", "ant_maze.xml"),
}
GENOME_SIZE = 574
GRID = 50  # cells a side over the BD's [-0.5, 0.5]^2
AREAS = 2


def replay(binary, model, genomes, threads, folder, name):
    genome_file = os.path.join(folder, name + "-genomes.csv")
    result_file = os.path.join(folder, name + "-results.csv")
    np.savetxt(genome_file, genomes, delimiter=",", fmt="%.17g")
    subprocess.run([binary, "--eval", genome_file, "--out", result_file, "--model", model, "--threads", str(threads)],
                   check=True)
    with open(result_file) as f:
        rows = list(csv.DictReader(f))
    return {key: np.array([float(r[key]) for r in rows]) for key in ("bd_x", "bd_y", "area", "x", "y")}


def coverage(result):
    cells = {(min(int((x + 0.5) * GRID), GRID - 1), min(int((y + 0.5) * GRID), GRID - 1))
             for x, y in zip(result["bd_x"], result["bd_y"])}
    return len(cells) / GRID**2


def energy_permutation_p(a, b, permutations, rng):
    def energy(p, q):
        cross = np.linalg.norm(p[:, None] - q[None], axis=2).mean()
        return 2 * cross - np.linalg.norm(p[:, None] - p[None], axis=2).mean() - \
            np.linalg.norm(q[:, None] - q[None], axis=2).mean()
    observed = energy(a, b)
    pooled = np.vstack([a, b])
    exceed = 0
    for _ in range(permutations):
        order = rng.permutation(len(pooled))
        exceed += energy(pooled[order[:len(a)]], pooled[order[len(a):]]) >= observed
    return observed, (exceed + 1) / (permutations + 1)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("build")
    parser.add_argument("--genomes", type=int, default=200)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    binary = os.path.join(args.build, "tasks", "antmaze", "serene_antmaze")
    rng = np.random.default_rng(2021)
    results = {}
    with tempfile.TemporaryDirectory() as folder:
        for k, (label, model) in enumerate(MODELS.items()):
            genomes = np.clip(rng.standard_normal((args.genomes, GENOME_SIZE)), -5, 5)
            results[label] = replay(binary, model, genomes, args.threads, folder, "set%d" % k)
    (label_a, a), (label_b, b) = results.items()
    print("%d genomes a model, 3000 control steps, reset noise of seed 1" % args.genomes)
    for label, r in results.items():
        shares = ", ".join("area %d %.3f" % (area, np.mean(r["area"] == area)) for area in range(AREAS))
        print("%-32s coverage %.4f of %dx%d cells; rewarded: %s; final x median %.3f, y median %.3f" %
              (label, coverage(r), GRID, GRID, shares, np.median(r["x"]), np.median(r["y"])))
    for axis in ("x", "y"):
        test = stats.ks_2samp(a[axis], b[axis])
        print("final %s: Kolmogorov-Smirnov D = %.4f, p = %.3f" % (axis, test.statistic, test.pvalue))
    distance, p = energy_permutation_p(np.column_stack([a["x"], a["y"]]), np.column_stack([b["x"], b["y"]]), 999,
                                       np.random.default_rng(7))
    print("final (x, y): energy distance %.5f, permutation p = %.3f (999 permutations)" % (distance, p))


if __name__ == "__main__":
    sys.exit(main())
