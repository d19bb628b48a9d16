"""The final metrics of runs per (task, algorithm), mean ± sample standard deviation: the
tables of docs/results.md (plot_campaign.py's summary.md and summary.csv, summarize_runs.py)."""
import statistics


def mean_std(values):
    """Mean and sample standard deviation (0 for a single value)."""
    return statistics.mean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def summary_rows(summaries):
    """One row per (task, algorithm), sorted: final metrics as (mean, std) over its runs."""
    groups = {}
    for summary in summaries:
        groups.setdefault((summary["task"], summary["algorithm"]), []).append(summary)
    rows = []
    for (task, algorithm), runs in sorted(groups.items()):
        areas = len(runs[0]["max_reward_per_area"])
        rows.append({
            "task": task,
            "algorithm": algorithm,
            "runs": len(runs),
            "coverage": mean_std([s["coverage"] for s in runs]),
            "coverage_exploration": mean_std([s["coverage_exploration"] for s in runs]),
            # The first archive by name: novelty_archive (NS, SERENE, NSGA-II, RND), elite_archive (ME, CMA-ME).
            "archive_coverage": mean_std([s["archives"][sorted(s["archives"])[0]]["coverage"] for s in runs]),
            "max_reward": [mean_std([s["max_reward_per_area"][a] for s in runs]) for a in range(areas)],
            "max_reward_archive": [mean_std([s["max_reward_archive_per_area"][a] for s in runs]) for a in range(areas)],
            "evals_per_second": statistics.mean(s["evaluations_per_second"] for s in runs),
        })
    return rows


def summary_markdown(rows):
    """The rows as the Markdown tables of docs/results.md (a campaign's summary.md)."""
    areas = max(len(row["max_reward"]) for row in rows)
    header = ["task", "algorithm", "runs", "coverage", "exploration coverage", "archive coverage"]
    header += ["max reward area %d" % a for a in range(areas)]
    header += ["archive max reward area %d" % a for a in range(areas)] + ["evals/s"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        cells = [row["task"], row["algorithm"], str(row["runs"]), "%.3f ± %.3f" % row["coverage"],
                 "%.3f ± %.3f" % row["coverage_exploration"], "%.3f ± %.3f" % row["archive_coverage"]]
        for name in ("max_reward", "max_reward_archive"):
            cells += ["%.3f ± %.3f" % row[name][a] if a < len(row[name]) else "" for a in range(areas)]
        cells += ["%.0f" % row["evals_per_second"] if row["evals_per_second"] >= 10 else "%.2f" % row["evals_per_second"]]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def summary_csv(rows):
    """The rows as CSV, mean and std in separate columns (empty for an area the task lacks)."""
    areas = max(len(row["max_reward"]) for row in rows)
    header = ["task", "algorithm", "runs", "coverage_mean", "coverage_std", "coverage_exploration_mean",
              "coverage_exploration_std", "archive_coverage_mean", "archive_coverage_std"]
    for name in ("max_reward", "max_reward_archive"):
        for a in range(areas):
            header += ["%s_area_%d_mean" % (name, a), "%s_area_%d_std" % (name, a)]
    header.append("evaluations_per_second")
    lines = [",".join(header)]
    for row in rows:
        cells = [row["task"], row["algorithm"], str(row["runs"])]
        cells += ["%.17g" % v for v in row["coverage"] + row["coverage_exploration"] + row["archive_coverage"]]
        for name in ("max_reward", "max_reward_archive"):
            for a in range(areas):
                cells += ["%.17g" % v for v in row[name][a]] if a < len(row[name]) else ["", ""]
        cells.append("%.17g" % row["evals_per_second"])
        lines.append(",".join(cells))
    return "\n".join(lines) + "\n"
