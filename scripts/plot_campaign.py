#!/usr/bin/env python3
"""The paper's figures (§6, docs/spec.md §5) and the summary table of a campaign folder
written by serene_campaign.

Writes, and prints the paths of:
  CAMPAIGN_DIR/figures/coverage.{png,pdf}      coverage against evaluations, mean ± std over
                                               seeds, one panel per task, one line per algorithm
  CAMPAIGN_DIR/figures/max_reward.{png,pdf}    max reward against evaluations, one row of panels
                                               per task, one panel per reward area
These two read the paper's metrics by default: coverage of the exploration
evaluations (SERENE's NS phase) and max reward over the returned archives as they stood;
--metric all-evaluations reads them over every evaluation instead.
  CAMPAIGN_DIR/figures/max_reward_released.{png,pdf}
                                               the same max reward as the released analysis read
                                               it: over the final archives, restricted to the
                                               policies evaluated by then (run_readings.py)
  CAMPAIGN_DIR/figures/budget_split.{png,pdf}  a stacked bar per algorithm: the share of the
                                               budget unrewarded (exploration), then in each area,
                                               as the paper's text counts it; "serene (released
                                               analysis)": SERENE's exploration phase, then its
                                               emitters' evaluations by ancestor area
  CAMPAIGN_DIR/figures/archives.{png,pdf}      the final archives of the first seed, one panel
                                               per (task, algorithm), over the task's picture
  CAMPAIGN_DIR/summary.md, summary.csv         final coverage and max reward per area, both
                                               readings, mean ± std, per (task, algorithm)
Runs without summary.json (unfinished) are left out, and named on stderr.
Usage: plot_campaign.py [--metric paper|all-evaluations] CAMPAIGN_DIR
"""
import argparse
import os
import sys

import serene_checkout  # noqa: F401 (first: the checkout's serene, matplotlib's backend)
import matplotlib.pyplot as plt  # noqa: E402
from atomic_write import write_atomically
from serene.plots import archive_scatter, budget_split, metric_curve, save_figure, task_map, task_picture
from serene.results import budget_shares_by_phase, load_campaign, released_max_reward
from summary_tables import summary_csv, summary_markdown, summary_rows

FORMATS = ("png", "pdf")
# The metrics.csv columns each --metric plots: coverage, and area %d's max reward.
METRICS = {
    "paper": ("coverage_exploration", "max_reward_archive_area_%d"),
    "all-evaluations": ("coverage", "max_reward_area_%d"),
}


def colour(grid, algorithm):
    return plt.get_cmap("tab10")(grid["algorithms"].index(algorithm) % 10)


def algorithms_of(grid, runs, task):
    return [a for a in grid["algorithms"] if (task, a) in runs]


def plot_coverage(grid, runs, out, metric):
    column = METRICS[metric][0]
    tasks = grid["tasks"]
    fig, axes = plt.subplots(1, len(tasks), figsize=(4.5 * len(tasks), 3.6), squeeze=False)
    for ax, task in zip(axes[0], tasks):
        for algorithm in algorithms_of(grid, runs, task):
            metric_curve(runs[(task, algorithm)], column, ax, label=algorithm, color=colour(grid, algorithm))
        ax.set_title(task)
        ax.set_ylim(0, 1)
        ax.legend(fontsize=8)
    axes[0][0].set_ylabel("coverage (50 x 50 grid)")
    return save_figure(fig, out, "coverage", FORMATS)


def areas_of(runs, task):
    return next(r for (t, _), rs in runs.items() if t == task for r in rs).reward_areas


def plot_max_reward(grid, runs, out, name, value_of, reading):
    """One panel per (task, area) of the max reward, `value_of(area)` giving metric_curve's column."""
    tasks = [t for t in grid["tasks"] if any(key[0] == t for key in runs)]
    columns = max(areas_of(runs, t) for t in tasks)
    fig, axes = plt.subplots(len(tasks), columns, figsize=(4 * columns, 3.2 * len(tasks)), squeeze=False)
    for row, task in zip(axes, tasks):
        areas = areas_of(runs, task)
        for a, ax in enumerate(row):
            if a >= areas:
                ax.axis("off")
                continue
            for algorithm in algorithms_of(grid, runs, task):
                metric_curve(runs[(task, algorithm)], value_of(a), ax, label=algorithm, color=colour(grid, algorithm))
            ax.set_title("%s, area %d (%s)" % (task, a, reading), fontsize=9)
            ax.set_ylim(0, 1.05)
        row[0].set_ylabel("max reward")
        row[0].legend(fontsize=8)
    return save_figure(fig, out, name, FORMATS)


def plot_budget_split(grid, runs, out):
    tasks = [t for t in grid["tasks"] if any(key[0] == t for key in runs)]
    width = max(4.5, 1.0 * (len(grid["algorithms"]) + 1) + 1.5)
    fig, axes = plt.subplots(1, len(tasks), figsize=(width * len(tasks), 3.8), squeeze=False)
    for ax, task in zip(axes[0], tasks):
        bars = {a: runs[(task, a)] for a in algorithms_of(grid, runs, task)}
        if (task, "serene") in runs:
            bars["serene\n(released\nanalysis)"] = [
                sum(parts) / len(parts) for parts in zip(*map(budget_shares_by_phase, runs[(task, "serene")]))]
        budget_split(bars, ax)
        ax.set_title("%s: by reward (paper's text); SERENE by phase (released analysis)" % task, fontsize=9)
        ax.set_ylabel("share of the evaluations (mean over seeds)")
        ax.tick_params(axis="x", labelsize=8)
    return save_figure(fig, out, "budget_split", FORMATS)


def plot_archives(grid, runs, out):
    tasks = [t for t in grid["tasks"] if any(key[0] == t for key in runs)]
    algorithms = grid["algorithms"]
    fig, axes = plt.subplots(len(tasks), len(algorithms), figsize=(3.6 * len(algorithms), 3.8 * len(tasks)),
                             squeeze=False)
    for row, task in zip(axes, tasks):
        for ax, algorithm in zip(row, algorithms):
            if (task, algorithm) not in runs:
                ax.axis("off")
                continue
            run = runs[(task, algorithm)][0]
            task_picture(run.config, ax)
            archive_scatter(run.archives, ax)
            ax.set_title("%s %s, seed %s" % (task, algorithm, run.config["seed"]), fontsize=9)
    return save_figure(fig, out, "archives", FORMATS)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("campaign", help="campaign folder (with campaign.json)")
    parser.add_argument("--metric", choices=sorted(METRICS), default="paper",
                        help="coverage and max reward as the paper reads them (default), or over all evaluations")
    args = parser.parse_args()
    try:
        grid, runs, missing = load_campaign(args.campaign, frames=False, genes=False)
        for group in runs.values():
            task_map(group[0].config)  # before any figure: a run's map that is gone is an error
    except (OSError, ValueError, KeyError) as error:
        sys.exit("plot_campaign.py: error: cannot read campaign %s: %s" % (args.campaign, error))
    for path in missing:
        print("plot_campaign.py: not complete, left out: %s" % path, file=sys.stderr)
    if not runs:
        sys.exit("plot_campaign.py: error: %s holds no complete run" % args.campaign)
    figures = os.path.join(args.campaign, "figures")
    os.makedirs(figures, exist_ok=True)
    column = METRICS[args.metric][1]
    paths = plot_coverage(grid, runs, figures, args.metric)
    paths += plot_max_reward(grid, runs, figures, "max_reward", lambda a: column % a,
                             "paper's text" if args.metric == "paper" else "every evaluation")
    paths += plot_max_reward(grid, runs, figures, "max_reward_released",
                             lambda a: lambda run: [released_max_reward(run, a, evaluations)
                                                    for evaluations in run.metrics["evaluations"]],
                             "released analysis")
    paths += plot_budget_split(grid, runs, figures) + plot_archives(grid, runs, figures)
    rows = summary_rows([run.summary for group in runs.values() for run in group])
    for name, text in (("summary.md", summary_markdown(rows)), ("summary.csv", summary_csv(rows))):
        path = os.path.join(args.campaign, name)
        write_atomically(path, text)
        paths.append(path)
    for path in paths:
        print(path)


if __name__ == "__main__":
    main()
