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

from serene_plots import draw_task, legend, plt, save, scatter_archives
from serene_results import (budget_shares, budget_shares_by_phase, curve_mean_std, mean_std, read_campaign,
                            released_max_reward, summary_csv, summary_markdown, summary_rows, write_atomically)

FORMATS = ("png", "pdf")
# The metrics.csv columns each --metric plots: coverage, and area %d's max reward.
METRICS = {
    "paper": ("coverage_exploration", "max_reward_archive_area_%d"),
    "all-evaluations": ("coverage", "max_reward_area_%d"),
}


def colour(grid, algorithm):
    return plt.get_cmap("tab10")(grid["algorithms"].index(algorithm) % 10)


def column_of(name):
    """A metrics column's value at a row, for band."""
    return lambda run, row: float(row[name])


def band(ax, runs, value, label, c):
    """The mean over runs of `value(run, metrics row)`, with a ± one std band."""
    evaluations, means, stds = curve_mean_std(runs, value)
    ax.plot(evaluations, means, color=c, label=label, marker="o" if len(evaluations) == 1 else None)
    ax.fill_between(evaluations, [m - s for m, s in zip(means, stds)], [m + s for m, s in zip(means, stds)],
                    color=c, alpha=0.2, linewidth=0)


def algorithms_of(grid, runs, task):
    return [a for a in grid["algorithms"] if (task, a) in runs]


def plot_coverage(grid, runs, out, metric):
    column = METRICS[metric][0]
    tasks = grid["tasks"]
    fig, axes = plt.subplots(1, len(tasks), figsize=(4.5 * len(tasks), 3.6), squeeze=False)
    for ax, task in zip(axes[0], tasks):
        for algorithm in algorithms_of(grid, runs, task):
            band(ax, runs[(task, algorithm)], column_of(column), algorithm, colour(grid, algorithm))
        ax.set_title(task)
        ax.set_xlabel("evaluations")
        ax.set_ylim(0, 1)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0][0].set_ylabel("coverage (50 x 50 grid)")
    return save(fig, out, "coverage", FORMATS)


def areas_of(runs, task):
    return next(r for (t, _), rs in runs.items() if t == task for r in rs)["config"]["problem"]["reward_areas"]


def plot_max_reward(grid, runs, out, name, value_of, reading):
    """One panel per (task, area) of the max reward, `value_of(area)` giving band's value."""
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
                band(ax, runs[(task, algorithm)], value_of(a), algorithm, colour(grid, algorithm))
            ax.set_title("%s, area %d (%s)" % (task, a, reading), fontsize=9)
            ax.set_xlabel("evaluations")
            ax.set_ylim(0, 1.05)
            ax.grid(alpha=0.3)
        row[0].set_ylabel("max reward")
        row[0].legend(fontsize=8)
    return save(fig, out, name, FORMATS)


def plot_budget_split(grid, runs, out):
    tasks = [t for t in grid["tasks"] if any(key[0] == t for key in runs)]
    width = max(4.5, 1.0 * (len(grid["algorithms"]) + 1) + 1.5)
    fig, axes = plt.subplots(1, len(tasks), figsize=(width * len(tasks), 3.8), squeeze=False)
    for ax, task in zip(axes[0], tasks):
        areas = areas_of(runs, task)
        # (label, algorithm, shares of one run) for each bar.
        bars = [(a, a, budget_shares) for a in algorithms_of(grid, runs, task)]
        if (task, "serene") in runs:
            bars.append(("serene\n(released\nanalysis)", "serene", budget_shares_by_phase))
        labels = [label for label, _, _ in bars]
        shares = [[mean_std(list(parts))[0] for parts in zip(*[share(run, areas) for run in runs[(task, algorithm)]])]
                  for _, algorithm, share in bars]
        bottoms = [0.0] * len(bars)
        for p, part in enumerate(["exploration"] + ["area %d" % a for a in range(areas)]):
            heights = [bar[p] for bar in shares]
            ax.bar(labels, heights, bottom=bottoms, label=part,
                   color="0.75" if p == 0 else plt.get_cmap("Set1")(p - 1))
            bottoms = [b + h for b, h in zip(bottoms, heights)]
        ax.set_title("%s: by reward (paper's text); SERENE by phase (released analysis)" % task, fontsize=9)
        ax.set_ylim(0, 1)
        ax.set_ylabel("share of the evaluations (mean over seeds)")
        ax.legend(fontsize=8, loc="lower right")
        ax.tick_params(axis="x", labelsize=8)
    return save(fig, out, "budget_split", FORMATS)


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
            draw_task(ax, run["config"])
            scatter_archives(ax, run)
            ax.set_title("%s %s, seed %s" % (task, algorithm, run["config"]["seed"]), fontsize=9)
            legend(ax, fontsize=6, loc="upper right")
    return save(fig, out, "archives", FORMATS)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("campaign", help="campaign folder (with campaign.json)")
    parser.add_argument("--metric", choices=sorted(METRICS), default="paper",
                        help="coverage and max reward as the paper reads them (default), or over all evaluations")
    args = parser.parse_args()
    try:
        grid, runs, missing = read_campaign(args.campaign)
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
    paths += plot_max_reward(grid, runs, figures, "max_reward", lambda a: column_of(column % a),
                             "paper's text" if args.metric == "paper" else "every evaluation")
    paths += plot_max_reward(grid, runs, figures, "max_reward_released",
                             lambda a: lambda run, row: released_max_reward(run, a, float(row["evaluations"])),
                             "released analysis")
    paths += plot_budget_split(grid, runs, figures) + plot_archives(grid, runs, figures)
    rows = summary_rows([run["summary"] for group in runs.values() for run in group])
    for name, text in (("summary.md", summary_markdown(rows)), ("summary.csv", summary_csv(rows))):
        path = os.path.join(args.campaign, name)
        write_atomically(path, text)
        paths.append(path)
    for path in paths:
        print(path)


if __name__ == "__main__":
    main()
