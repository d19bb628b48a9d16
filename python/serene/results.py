"""Reading what the binaries write: run folders (docs/cli.md, "Run folder"), the run records
docs/results keeps of them (scripts/run_records.py) and campaign folders (serene_campaign).

The scripts in scripts/ read through this module too, so there is one reader of these files.
"""
import gzip
import json
import math
import os
import re
from typing import Any, Dict, List, Optional, Tuple

from serene._seam import Problem, recorded_problem
from serene._tables import archive_key, parse_table

# An archive's gene columns, g0..g<P-1>: what genes=False leaves out (a 500 000-evaluation
# campaign's archives hold about 10^8 genes, which the figures and claims never read).
GENE_COLUMN = re.compile(r"g\d+$")
# A run record's stand-in for the archives: the archived policies that raised their area's
# maximum reward, in the order they were evaluated.
REWARD_RECORDS = "reward_records.csv"


class Run:
    """A run folder's files: ``config`` (config.json), ``summary`` (summary.json,
    None until the run is finished), ``metrics`` (metrics.csv), ``archives`` by
    name ("novelty", "reward", "elites": their *_archive.csv; none in a run record)
    and the algorithm's own ``tables`` (e.g. "emitters"). Tables are {column: NumPy
    array}, or pandas DataFrames where pandas is installed (or with frames=True).
    ``records``: the reward records (reward_records()), read from a run record's file
    or from the archives."""

    def __init__(self, folder: str, config: Dict[str, Any], summary: Optional[Dict[str, Any]], metrics: Any,
                 archives: Dict[str, Any], tables: Dict[str, Any], records: List[Dict[str, Any]]):
        self.folder = folder
        self.config = config
        self.summary = summary
        self.metrics = metrics
        self.archives = archives
        self.tables = tables
        self.records = records

    @property
    def label(self) -> str:
        return "%s %s (seed %s)" % (self.config["task"], self.config["algorithm"], self.config["seed"])

    @property
    def problem(self) -> Problem:
        """The run's problem, from config.json: its BD bounds bound archive_heatmap's grid."""
        return recorded_problem(self.config)

    @property
    def reward_areas(self) -> int:
        return self.config["problem"]["reward_areas"]

    def __repr__(self) -> str:
        return "Run(%r, archives=%s, tables=%s)" % (self.folder, sorted(self.archives), sorted(self.tables))


def read_text(path: str) -> str:
    """A text file, gzip-compressed if its name ends in .gz."""
    with (gzip.open(path, "rt") if path.endswith(".gz") else open(path)) as file:
        return file.read()


def read_json(path: str) -> Any:
    return json.loads(read_text(path))


def load_run(folder: str, frames: Optional[bool] = None, genes: bool = True) -> Run:
    """The run in ``folder`` (a run folder, or a run record: metrics.csv.gz and
    reward_records.csv in place of the archives); frames: True for DataFrames (needs
    pandas), False for NumPy columns, None (default) for DataFrames only where pandas
    is installed; genes=False leaves the archives' gene columns out."""
    config_path = os.path.join(folder, "config.json")
    if not os.path.exists(config_path):
        raise FileNotFoundError("%s is not a run folder (no config.json)" % folder)
    config = read_json(config_path)
    summary_path = os.path.join(folder, "summary.json")
    summary = read_json(summary_path) if os.path.exists(summary_path) else None
    metrics_path = os.path.join(folder, "metrics.csv")
    if not os.path.exists(metrics_path):
        metrics_path += ".gz"
    metrics = parse_table(read_text(metrics_path), frames, name=metrics_path)
    archives, tables = {}, {}
    for name in sorted(os.listdir(folder)):
        stem, extension = os.path.splitext(name)
        if extension != ".csv" or stem == "metrics" or name == REWARD_RECORDS:
            continue
        path = os.path.join(folder, name)
        if stem.endswith("_archive"):
            archives[archive_key(stem)] = parse_table(read_text(path), frames, name=path,
                                                      skip=None if genes else GENE_COLUMN)
        else:
            tables[stem] = parse_table(read_text(path), frames, name=path)
    records_path = os.path.join(folder, REWARD_RECORDS)
    records = read_records(records_path) if os.path.exists(records_path) else reward_records(archives)
    return Run(folder, config, summary, metrics, archives, tables, records)


def reward_records(archives: Dict[str, Any]) -> List[Dict[str, Any]]:
    """The archived policies that raised their area's maximum reward, in the order they were
    evaluated: [{"area", "evaluation", "reward"}]. From these the maximum reward of the final
    archives over the policies evaluated by any point is read, as the released analysis read
    it, without the archives."""
    rewarded = sorted((evaluation, area, reward) for table in archives.values()
                      for evaluation, area, reward in zip(list(table["evaluation"]), list(table["area"]),
                                                          list(table["reward"])) if area >= 0)
    best: Dict[int, float] = {}
    records = []
    for evaluation, area, reward in rewarded:
        if reward > best.get(area, -math.inf):
            best[area] = reward
            records.append({"area": int(area), "evaluation": int(evaluation), "reward": float(reward)})
    return records


def read_records(path: str) -> List[Dict[str, Any]]:
    table = parse_table(read_text(path), frames=False, name=path)
    return [{"area": int(area), "evaluation": int(evaluation), "reward": float(reward)}
            for area, evaluation, reward in zip(table["area"], table["evaluation"], table["reward"])]


def records_csv(records: List[Dict[str, Any]]) -> str:
    """The reward records as reward_records.csv; repr keeps every reward exact."""
    return "area,evaluation,reward\n" + "".join(
        "%d,%d,%r\n" % (r["area"], r["evaluation"], r["reward"]) for r in records)


def campaign_folders_in(folder: str) -> List[str]:
    """The names of the campaign folders (each with its campaign.json) inside `folder`: the
    variants of a budget, or a campaign nested in the grid's folder."""
    return sorted(name for name in os.listdir(folder) if os.path.isfile(os.path.join(folder, name, "campaign.json")))


def load_campaign(folder: str, frames: Optional[bool] = None,
                  genes: bool = True) -> Tuple[Dict[str, Any], Dict[Tuple[str, str], List[Run]], List[str]]:
    """campaign.json's grid, the complete runs {(task, algorithm): [Run, ...]} in seed order,
    and the paths of the runs not complete (no summary.json)."""
    grid = read_json(os.path.join(folder, "campaign.json"))
    runs: Dict[Tuple[str, str], List[Run]] = {}
    missing = []
    for task in grid["tasks"]:
        for algorithm in grid["algorithms"]:
            for seed in grid["seeds"]:
                path = os.path.join(folder, task, algorithm, "seed_%d" % seed)
                if os.path.exists(os.path.join(path, "summary.json")):
                    runs.setdefault((task, algorithm), []).append(load_run(path, frames, genes))
                else:
                    missing.append(path)
    return grid, runs, missing


def budget_shares(run: Run) -> List[float]:
    """Shares of a run's evaluations: unrewarded, then rewarded in each area (docs/spec.md §5)."""
    s = run.summary
    return [s["evals_exploration"] / s["evaluations"]] + [
        s["evals_per_area"][a] / s["evaluations"] for a in range(run.reward_areas)]


def budget_shares_by_phase(run: Run) -> List[float]:
    """SERENE's shares as the released code counted them: the exploration phase, then every
    emitter evaluation (bootstrap and emitter steps) under its ancestor's area."""
    s = run.summary
    emitters = s["algorithm_summary"]
    return [s["evals_per_phase"]["exploration"] / s["evaluations"]] + [
        emitters["emitter_evaluations_area_%d" % a] / s["evaluations"] for a in range(run.reward_areas)]


def released_budget_shares(run: Run) -> List[float]:
    """A run's shares as the released analysis counted them: by phase where the algorithm has
    phases (SERENE), by reward otherwise (its baselines logged each evaluation's area)."""
    return (budget_shares_by_phase if "evals_per_phase" in run.summary else budget_shares)(run)


def released_max_reward(run: Run, area: int, evaluations: float) -> float:
    """The maximum reward in `area` over the final archives' policies evaluated among the first
    `evaluations` (0 if none): the released analysis's reading of the reward over time."""
    return max((r["reward"] for r in run.records if r["area"] == area and r["evaluation"] < evaluations),
               default=0.0)


def released_first_reaching(run: Run, area: int, level: float) -> float:
    """The evaluations done when the first of the final archives' policies with a reward of at
    least `level` in `area` was evaluated; inf if none."""
    return next((r["evaluation"] + 1.0 for r in run.records if r["area"] == area and r["reward"] >= level),
                math.inf)


__all__ = ["Run", "load_run", "load_campaign", "campaign_folders_in", "reward_records", "records_csv",
           "budget_shares", "budget_shares_by_phase", "released_budget_shares", "released_max_reward",
           "released_first_reaching", "read_json"]
