#!/usr/bin/env python3
"""Plots of one or more run folders written by a serene_<task> binary.

Writes to --out: coverage.png (coverage against evaluations), max_reward.png
(running max reward of each area) and <run>_archive.png (the final archives'
BDs, unrewarded vs rewarded, over the task's picture), and prints their paths.
For a campaign (mean ± std over seeds), use plot_campaign.py.
Usage: plot_runs.py --out PLOTS_DIR RUN_DIR [RUN_DIR ...]
"""
import argparse
import os
import sys

import serene_checkout  # noqa: F401 (first: the checkout's serene, matplotlib's backend)
import matplotlib.pyplot as plt  # noqa: E402
from serene.plots import archive_scatter, coverage_curve, metric_curve, save_figure, task_map, task_picture
from serene.results import load_run


def plot_coverage(runs, out):
    fig, ax = plt.subplots(figsize=(6, 4))
    for run in runs:
        coverage_curve(run, ax)
    ax.set_ylabel("coverage (50 x 50 grid)")
    ax.legend()
    return save_figure(fig, out, "coverage")


def plot_max_reward(runs, out):
    areas = runs[0].reward_areas
    fig, axes = plt.subplots(1, areas, figsize=(4 * areas, 3.5), squeeze=False)
    for a, ax in enumerate(axes[0]):
        for run in runs:
            metric_curve(run, "max_reward_area_%d" % a, ax)
        ax.set_title("area %d" % a)
        ax.set_ylim(0, 1.05)
    axes[0][0].set_ylabel("max reward")
    axes[0][0].legend(fontsize=8)
    return save_figure(fig, out, "max_reward")


def plot_archives(run, out):
    fig, ax = plt.subplots(figsize=(5, 5))
    task_picture(run.config, ax)
    archive_scatter(run.archives, ax)
    ax.set_title("final archive: " + run.label)
    return save_figure(fig, out, "%s_archive" % os.path.basename(os.path.normpath(run.folder)))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True, help="folder for the PNG files")
    parser.add_argument("runs", nargs="+", help="run folders (each with config.json and metrics.csv)")
    args = parser.parse_args()
    try:
        runs = [load_run(path, frames=False, genes=False) for path in args.runs]
        for run in runs:
            task_map(run.config)  # before any figure: a run's map that is gone is an error
    except (OSError, ValueError, KeyError) as error:
        sys.exit("plot_runs.py: error: cannot read run: %s" % error)
    os.makedirs(args.out, exist_ok=True)
    paths = plot_coverage(runs, args.out) + plot_max_reward(runs, args.out)
    for run in runs:
        paths += plot_archives(run, args.out)
    for path in paths:
        print(path)


if __name__ == "__main__":
    main()
