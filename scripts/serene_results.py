"""Reading the folders the serene binaries write, and their statistics.

Shared by plot_runs.py, summarize_runs.py, plot_campaign.py, paper_claims.py and
run_records.py; needs no matplotlib. A run folder holds config.json, metrics.csv, the
*_archive.csv files and, once finished, summary.json (docs/cli.md, "Run folder"). A run
record (run_records.py: what docs/results commits of a run) holds config.json,
summary.json, metrics.csv.gz and reward_records.csv in place of the archives.
"""
import csv
import gzip
import json
import math
import os
import re
import statistics

# An archive's gene columns, g0..g<P-1>: the scripts read only the BD, reward and area, and
# a 500 000-evaluation campaign's archives hold about 10^8 genes.
GENE_COLUMN = re.compile(r"g\d+$")
# A run record's stand-in for the archives: the archived policies that raised their area's
# maximum reward, in the order they were evaluated (reward_records).
REWARD_RECORDS = "reward_records.csv"


def read_json(path):
    with open(path) as f:
        return json.load(f)


def read_csv(path, skip=None):
    """The rows of a CSV file (gzip-compressed if its name ends in .gz) as dicts, without the
    columns whose name matches `skip`."""
    with (gzip.open(path, "rt") if path.endswith(".gz") else open(path)) as f:
        reader = csv.reader(f)
        header = next(reader, [])
        kept = [(i, name) for i, name in enumerate(header) if not (skip and skip.match(name))]
        rows = []
        for row in reader:
            if len(row) != len(header):
                raise ValueError("%s, line %d: %d cells where the header has %d"
                                 % (path, reader.line_num, len(row), len(header)))
            rows.append({name: row[i] for i, name in kept})
        return rows


def read_run(path):
    """A run folder or run record: its config, metrics rows, archives (none in a record),
    reward records and summary (None if unfinished)."""
    config = read_json(os.path.join(path, "config.json"))
    archives = {}
    for name in sorted(os.listdir(path)):
        if name.endswith("_archive.csv"):
            archives[name[: -len(".csv")]] = read_csv(os.path.join(path, name), skip=GENE_COLUMN)
    metrics = os.path.join(path, "metrics.csv")
    records = os.path.join(path, REWARD_RECORDS)
    summary_path = os.path.join(path, "summary.json")
    return {
        "path": path,
        "config": config,
        "metrics": read_csv(metrics if os.path.exists(metrics) else metrics + ".gz"),
        "archives": archives,
        "records": read_records(records) if os.path.exists(records) else reward_records(archives),
        "summary": read_json(summary_path) if os.path.exists(summary_path) else None,
        "label": "%s %s (seed %s)" % (config["task"], config["algorithm"], config["seed"]),
    }


def reward_records(archives):
    """The archived policies that raised their area's maximum reward, in the order they were
    evaluated: [{"area", "evaluation", "reward"}]. From these the maximum reward of the final
    archives over the policies evaluated by any point is read, as the released analysis read
    it, without the archives."""
    rewarded = sorted((int(row["evaluation"]), int(row["area"]), float(row["reward"]))
                      for rows in archives.values() for row in rows if int(row["area"]) >= 0)
    best, records = {}, []
    for evaluation, area, reward in rewarded:
        if reward > best.get(area, -math.inf):
            best[area] = reward
            records.append({"area": area, "evaluation": evaluation, "reward": reward})
    return records


def read_records(path):
    return [{"area": int(row["area"]), "evaluation": int(row["evaluation"]), "reward": float(row["reward"])}
            for row in read_csv(path)]


def records_csv(records):
    """The reward records as reward_records.csv; repr keeps every reward exact."""
    return "area,evaluation,reward\n" + "".join(
        "%d,%d,%r\n" % (r["area"], r["evaluation"], r["reward"]) for r in records)


def released_max_reward(run, area, evaluations):
    """The maximum reward in `area` over the final archives' policies evaluated among the first
    `evaluations` (0 if none): the released analysis's reading of the reward over time."""
    return max((r["reward"] for r in run["records"] if r["area"] == area and r["evaluation"] < evaluations),
               default=0.0)


def released_first_reaching(run, area, level):
    """The evaluations done when the first of the final archives' policies with a reward of at
    least `level` in `area` was evaluated; inf if none."""
    return next((r["evaluation"] + 1.0 for r in run["records"] if r["area"] == area and r["reward"] >= level),
                math.inf)


def campaign_folders_in(folder):
    """The names of the campaign folders (each with its campaign.json) inside `folder`: the
    variants of a budget, or a campaign nested in the grid's folder."""
    return sorted(name for name in os.listdir(folder) if os.path.isfile(os.path.join(folder, name, "campaign.json")))


def read_campaign(folder):
    """campaign.json's grid and the complete runs: {(task, algorithm): [run, ...]} in seed order."""
    grid = read_json(os.path.join(folder, "campaign.json"))
    runs, missing = {}, []
    for task in grid["tasks"]:
        for algorithm in grid["algorithms"]:
            for seed in grid["seeds"]:
                path = os.path.join(folder, task, algorithm, "seed_%d" % seed)
                if os.path.exists(os.path.join(path, "summary.json")):
                    runs.setdefault((task, algorithm), []).append(read_run(path))
                else:
                    missing.append(path)
    return grid, runs, missing


def budget_shares(run, areas):
    """Shares of a run's evaluations: unrewarded, then rewarded in each area (docs/spec.md §5)."""
    s = run["summary"]
    return [s["evals_exploration"] / s["evaluations"]] + [s["evals_per_area"][a] / s["evaluations"] for a in range(areas)]


def budget_shares_by_phase(run, areas):
    """SERENE's shares as the released code counted them: the exploration phase, then every
    emitter evaluation (bootstrap and emitter steps) under its ancestor's area."""
    s = run["summary"]
    emitters = s["algorithm_summary"]
    return [s["evals_per_phase"]["exploration"] / s["evaluations"]] + [
        emitters["emitter_evaluations_area_%d" % a] / s["evaluations"] for a in range(areas)]


def released_budget_shares(run, areas):
    """A run's shares as the released analysis counted them: by phase where the algorithm has
    phases (SERENE), by reward otherwise (its baselines logged each evaluation's area)."""
    return (budget_shares_by_phase if "evals_per_phase" in run["summary"] else budget_shares)(run, areas)


def column(rows, name):
    return [float(row[name]) for row in rows]


def mean_std(values):
    """Mean and sample standard deviation (0 for a single value)."""
    return statistics.mean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def curve_mean_std(runs, value):
    """(evaluations, means, stds) over runs of one budget of `value(run, row)` at each metrics row.

    Rows of runs with the same budget and --metrics-every line up; a shorter
    curve (never expected) cuts all of them to its length.
    """
    length = min(len(run["metrics"]) for run in runs)
    evaluations = column(runs[0]["metrics"][:length], "evaluations")
    curves = [[value(run, row) for row in run["metrics"][:length]] for run in runs]
    stats = [mean_std([curve[i] for curve in curves]) for i in range(length)]
    return evaluations, [m for m, _ in stats], [s for _, s in stats]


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


def write_atomically(path, content):
    """Writes `content` (text or bytes) to a temporary name, then renames it over `path`."""
    temporary = "%s.tmp-%d" % (path, os.getpid())
    with open(temporary, "wb" if isinstance(content, bytes) else "w") as f:
        f.write(content)
    os.replace(temporary, path)
