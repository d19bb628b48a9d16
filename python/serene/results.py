"""Reading a run folder a task binary or serene_campaign wrote (docs/cli.md, "Run folder")."""
import json
import os
from typing import Any, Dict, Optional

from serene._tables import archive_key, parse_table


class Run:
    """A run folder's files: ``config`` (config.json), ``summary`` (summary.json,
    None until the run is finished), ``metrics`` (metrics.csv), ``archives`` by
    name ("novelty", "reward", "elites": their *_archive.csv) and the algorithm's
    own ``tables`` (e.g. "emitters"). Tables are {column: NumPy array}, or pandas
    DataFrames where pandas is installed (or with frames=True)."""

    def __init__(self, folder: str, config: Dict[str, Any], summary: Optional[Dict[str, Any]], metrics: Any,
                 archives: Dict[str, Any], tables: Dict[str, Any]):
        self.folder = folder
        self.config = config
        self.summary = summary
        self.metrics = metrics
        self.archives = archives
        self.tables = tables

    def __repr__(self) -> str:
        return "Run(%r, archives=%s, tables=%s)" % (self.folder, sorted(self.archives), sorted(self.tables))


def _read_text(path: str) -> str:
    with open(path) as file:
        return file.read()


def _read_table(path: str, frames: Optional[bool]) -> Any:
    return parse_table(_read_text(path), frames, source=path)


def load_run(folder: str, frames: Optional[bool] = None) -> Run:
    """The run in ``folder``; frames: True for DataFrames (needs pandas), False
    for NumPy columns, None (default) for DataFrames only where pandas is installed."""
    config_path = os.path.join(folder, "config.json")
    if not os.path.exists(config_path):
        raise FileNotFoundError("%s is not a run folder (no config.json)" % folder)
    config = json.loads(_read_text(config_path))
    summary_path = os.path.join(folder, "summary.json")
    summary = json.loads(_read_text(summary_path)) if os.path.exists(summary_path) else None
    metrics = _read_table(os.path.join(folder, "metrics.csv"), frames)
    archives, tables = {}, {}
    for name in sorted(os.listdir(folder)):
        stem, extension = os.path.splitext(name)
        if extension != ".csv" or stem == "metrics":
            continue
        table = _read_table(os.path.join(folder, name), frames)
        if stem.endswith("_archive"):
            archives[archive_key(stem)] = table
        else:
            tables[stem] = table
    return Run(folder, config, summary, metrics, archives, tables)


__all__ = ["Run", "load_run"]
