#!/usr/bin/env python3
"""Agreement of the ant maze's SoA backend with MuJoCo (docs/tasks/antmaze.md, "Agreement").

Four parts, each printing its Markdown table and writing it to OUT/<part>.md:

  trajectories  20 fixed genomes from the same start (the reset noise of seed 1) on both
                backends: how far apart the torsos are, (x, y), after 1 to 300 control steps
                (percentiles over the genomes);
  outcomes      two independent sets of random genomes (N(0, 1), clipped to [-5, 5]), one a
                backend, full episodes: coverage, rewarded shares, and the final (x, y)
                compared by Kolmogorov-Smirnov per axis and a 2-D energy-distance
                permutation test; then the SoA set on MuJoCo too, the same genomes on
                both: a Wilcoxon signed-rank test per axis for a shift between them;
  search        two serene_campaign folders of the same grid, one a backend (NS, 4000
                evaluations, seeds 1-5): final coverage and each area's best reward, two-sided
                Mann-Whitney;
  transfer      every policy of the SoA campaign's archives replayed on MuJoCo with its run's
                seed: the share that lands in the same cell of the 50 x 50 BD grid, and the
                share whose rewarded / not rewarded status holds.

    scripts/antmaze_backend_agreement.py trajectories BUILD OUT
    scripts/antmaze_backend_agreement.py outcomes BUILD OUT [--genomes 500]
    scripts/antmaze_backend_agreement.py search SOA_CAMPAIGN MUJOCO_CAMPAIGN OUT
    scripts/antmaze_backend_agreement.py transfer BUILD SOA_CAMPAIGN OUT
"""
import argparse
import csv
import glob
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy import stats

import serene_checkout  # noqa: F401 (before serene: the checkout's package)
from antmaze_agreement import GENOME_SIZE, GRID, coverage, energy_permutation_p
from serene.results import load_run, read_json

BACKENDS = ("soa", "mujoco")
TRAJECTORY_STEPS = (1, 2, 3, 5, 10, 20, 50, 100, 200, 300)
AREAS = 2


def replay(build, backend, genomes, folder, name, threads, extra=()):
    """--eval of genomes on a backend: the results' columns as arrays."""
    genome_file = os.path.join(folder, name + "-genomes.csv")
    result_file = os.path.join(folder, name + "-results.csv")
    np.savetxt(genome_file, genomes, delimiter=",", fmt="%.17g")
    binary = os.path.join(build, "tasks", "antmaze", "serene_antmaze")
    subprocess.run([binary, "--eval", genome_file, "--out", result_file, "--backend", backend, "--threads",
                    str(threads), "--quiet", *extra], check=True)
    with open(result_file) as f:
        rows = list(csv.DictReader(f))
    return {key: np.array([float(r[key]) for r in rows]) for key in ("bd_x", "bd_y", "reward", "area", "x", "y")}


def cell(bd_x, bd_y):
    """The 50 x 50 grid cell of BDs in [-0.5, 0.5]^2."""
    return (np.minimum(((np.asarray(bd_x) + 0.5) * GRID).astype(int), GRID - 1),
            np.minimum(((np.asarray(bd_y) + 0.5) * GRID).astype(int), GRID - 1))


def write(out, part, lines):
    os.makedirs(out, exist_ok=True)
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, part + ".md"), "w") as f:
        f.write(text)
    print(text, end="")


def trajectories(args):
    genomes = np.clip(np.random.default_rng(31).standard_normal((20, GENOME_SIZE)), -5, 5)
    lines = ["| control steps | median | 90th percentile | largest | genomes apart by > 0.01 |", "|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as folder:
        for steps in TRAJECTORY_STEPS:
            runs = {b: replay(args.build, b, genomes, folder, "%s-%d" % (b, steps), args.threads,
                              ("--episode-steps", str(steps))) for b in BACKENDS}
            apart = np.hypot(runs["soa"]["x"] - runs["mujoco"]["x"], runs["soa"]["y"] - runs["mujoco"]["y"])
            lines.append("| %d | %.2e | %.2e | %.2e | %d of 20 |" % (steps, np.median(apart), np.percentile(apart, 90),
                                                                     apart.max(), np.sum(apart > 0.01)))
    write(args.out, "trajectories", ["Torso (x, y) distance between the backends, 20 genomes, reset noise of seed 1:",
                                     ""] + lines)


def outcomes(args):
    rng = np.random.default_rng(2021)
    results = {}
    with tempfile.TemporaryDirectory() as folder:
        for backend in BACKENDS:
            genomes = np.clip(rng.standard_normal((args.genomes, GENOME_SIZE)), -5, 5)
            results[backend] = replay(args.build, backend, genomes, folder, backend, args.threads)
            if backend == "soa":
                soa_genomes = genomes
    lines = ["%d genomes a backend (independent sets), 3000 control steps, reset noise of seed 1:" % args.genomes, "",
             "| | SoA | MuJoCo |", "|---|---|---|"]
    lines.append("| coverage of the 50 x 50 BD grid | %.4f | %.4f |" % tuple(coverage(results[b]) for b in BACKENDS))
    for area in range(AREAS):
        lines.append("| rewarded in area %d | %d | %d |" % ((area,) + tuple(int(np.sum(results[b]["area"] == area))
                                                                       for b in BACKENDS)))
    for axis in ("x", "y"):
        lines.append("| final %s: median (IQR) | %s | %s |" % ((axis,) + tuple(
            "%.3f (%.3f)" % (np.median(results[b][axis]), stats.iqr(results[b][axis])) for b in BACKENDS)))
    lines.append("")
    for axis in ("x", "y"):
        test = stats.ks_2samp(results["soa"][axis], results["mujoco"][axis])
        lines.append("- final %s: Kolmogorov-Smirnov D = %.4f, p = %.3f" % (axis, test.statistic, test.pvalue))
    distance, p = energy_permutation_p(np.column_stack([results["soa"]["x"], results["soa"]["y"]]),
                                       np.column_stack([results["mujoco"]["x"], results["mujoco"]["y"]]), 999,
                                       np.random.default_rng(7))
    lines.append("- final (x, y): energy distance %.5f, permutation p = %.3f (999 permutations)" % (distance, p))
    with tempfile.TemporaryDirectory() as folder:
        same = replay(args.build, "mujoco", soa_genomes, folder, "same", args.threads)
    lines.append("")
    lines.append("The SoA set's genomes on MuJoCo too (paired):")
    lines.append("")
    for axis in ("x", "y"):
        shift = results["soa"][axis] - same[axis]
        test = stats.wilcoxon(results["soa"][axis], same[axis])
        lines.append("- final %s: median SoA - MuJoCo %.4f, Wilcoxon signed-rank p = %.3f; %d of %d genomes end within "
                     "0.01 of each other" % (axis, np.median(shift), test.pvalue, np.sum(np.abs(shift) < 0.01), len(shift)))
    lines.append("")
    lines.append("For scale, the two genome sets both on MuJoCo (what the sets alone make of the first test):")
    lines.append("")
    for axis in ("x", "y"):
        test = stats.ks_2samp(same[axis], results["mujoco"][axis])
        lines.append("- final %s: Kolmogorov-Smirnov D = %.4f, p = %.3f" % (axis, test.statistic, test.pvalue))
    write(args.out, "outcomes", lines)


def campaign_runs(folder):
    """summary.json of every complete run of a campaign folder, by seed."""
    runs = {}
    for path in sorted(glob.glob(os.path.join(folder, "antmaze", "*", "seed_*", "summary.json"))):
        runs[int(os.path.basename(os.path.dirname(path))[len("seed_"):])] = read_json(path)
    return runs


def search(args):
    runs = {"soa": campaign_runs(args.soa), "mujoco": campaign_runs(args.mujoco)}
    seeds = sorted(set(runs["soa"]) & set(runs["mujoco"]))
    if not seeds:
        sys.exit("antmaze_backend_agreement.py: error: the campaigns have no seed complete in both")
    measures = [("final coverage", lambda s: s["coverage"])]
    for area in range(AREAS):
        measures.append(("best reward, area %d" % area, lambda s, a=area: s["max_reward_per_area"][a]))
    lines = ["NS, seeds %s, both backends:" % ", ".join(map(str, seeds)), "",
             "| measure | SoA | MuJoCo | Mann-Whitney, two-sided |", "|---|---|---|---|"]
    for name, value in measures:
        soa = np.array([value(runs["soa"][s]) for s in seeds])
        mujoco = np.array([value(runs["mujoco"][s]) for s in seeds])
        p = stats.mannwhitneyu(soa, mujoco, alternative="two-sided").pvalue if np.any(soa != mujoco) else 1.0
        lines.append("| %s | %s | %s | p = %.3f |" % (name, " ".join("%.3f" % v for v in soa),
                                                    " ".join("%.3f" % v for v in mujoco), p))
    for area in range(AREAS):
        found = [sum(runs[b][s]["max_reward_per_area"][area] > 0 for s in seeds) for b in BACKENDS]
        lines.append("| runs that reached area %d | %d of %d | %d of %d | |" % (area, found[0], len(seeds), found[1],
                                                                               len(seeds)))
    write(args.out, "search", lines)


def archive_policies(run_folder):
    """Every policy of a run's archive files: genes, BD, reward, area."""
    archives = list(load_run(run_folder, frames=False).archives.values())

    def joined(name):
        return np.concatenate([np.asarray(archive[name], dtype=float) for archive in archives] or [np.zeros(0)])

    genomes = np.column_stack([joined("g%d" % g) for g in range(GENOME_SIZE)])
    return genomes, np.column_stack([joined("bd_x"), joined("bd_y")]), joined("reward"), joined("area").astype(int)


def transfer(args):
    lines = ["The SoA runs' archive policies replayed on MuJoCo with the run's seed:", "",
             "| seed | policies | same 50 x 50 cell | same rewarded status |", "|---|---|---|---|"]
    totals = np.zeros(3)
    with tempfile.TemporaryDirectory() as folder:
        for run in sorted(glob.glob(os.path.join(args.soa, "antmaze", "*", "seed_*"))):
            seed = int(os.path.basename(run)[len("seed_"):])
            genomes, bd, reward, area = archive_policies(run)
            if not len(genomes):
                continue
            replayed = replay(args.build, "mujoco", genomes, folder, "seed%d" % seed, args.threads, ("--seed", str(seed)))
            same_cell = np.all(np.array(cell(bd[:, 0], bd[:, 1])) == np.array(cell(replayed["bd_x"], replayed["bd_y"])),
                               axis=0)
            same_status = (reward > 0) == (replayed["reward"] > 0)
            totals += (len(genomes), same_cell.sum(), same_status.sum())
            lines.append("| %d | %d | %.3f | %.3f |" % (seed, len(genomes), same_cell.mean(), same_status.mean()))
    lines.append("| all | %d | %.3f | %.3f |" % (totals[0], totals[1] / totals[0], totals[2] / totals[0]))
    write(args.out, "transfer", lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parts = parser.add_subparsers(dest="part", required=True)
    for name in ("trajectories", "outcomes", "transfer"):
        part = parts.add_parser(name)
        part.add_argument("build")
        if name == "transfer":
            part.add_argument("soa")
        part.add_argument("out")
        part.add_argument("--threads", type=int, default=2)
        if name == "outcomes":
            part.add_argument("--genomes", type=int, default=500)
    part = parts.add_parser("search")
    part.add_argument("soa")
    part.add_argument("mujoco")
    part.add_argument("out")
    args = parser.parse_args()
    {"trajectories": trajectories, "outcomes": outcomes, "search": search, "transfer": transfer}[args.part](args)


if __name__ == "__main__":
    sys.exit(main())
