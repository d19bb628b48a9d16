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

from serene_plots import draw_task, legend, plt, save, scatter_archives
from serene_results import column, read_run


def plot_coverage(runs, out):
    fig, ax = plt.subplots(figsize=(6, 4))
    for run in runs:
        ax.plot(column(run["metrics"], "evaluations"), column(run["metrics"], "coverage"), label=run["label"])
    ax.set_xlabel("evaluations")
    ax.set_ylabel("coverage (50 x 50 grid)")
    ax.set_ylim(0, 1)
    ax.grid(alpha=0.3)
    ax.legend()
    return save(fig, out, "coverage")


def plot_max_reward(runs, out):
    areas = runs[0]["config"]["problem"]["reward_areas"]
    fig, axes = plt.subplots(1, areas, figsize=(4 * areas, 3.5), squeeze=False)
    for a, ax in enumerate(axes[0]):
        for run in runs:
            ax.plot(column(run["metrics"], "evaluations"), column(run["metrics"], "max_reward_area_%d" % a),
                    label=run["label"])
        ax.set_title("area %d" % a)
        ax.set_xlabel("evaluations")
        ax.set_ylim(0, 1.05)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("max reward")
    axes[0][0].legend(fontsize=8)
    return save(fig, out, "max_reward")


def plot_archives(run, out):
    fig, ax = plt.subplots(figsize=(5, 5))
    draw_task(ax, run["config"])
    scatter_archives(ax, run)
    ax.set_title("final archive: " + run["label"])
    legend(ax, fontsize=7, loc="upper right")
    return save(fig, out, "%s_archive" % os.path.basename(os.path.normpath(run["path"])))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True, help="folder for the PNG files")
    parser.add_argument("runs", nargs="+", help="run folders (each with config.json and metrics.csv)")
    args = parser.parse_args()
    try:
        runs = [read_run(path) for path in args.runs]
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
