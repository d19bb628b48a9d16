"""The search algorithms, each with an ask/tell interface.

``ask()`` returns the next batch of genomes the algorithm wants evaluated (None
once the budget is spent), ``tell(evaluations)`` gives their outcomes, row for row.
The algorithm keeps the loop of its task binary (it runs on a thread of its own and
waits between ask and tell), so a run told the outcomes of one of the project's
tasks is, archive for archive, the run of that task's binary with the same seed and
settings.

Settings are the binary's flags as keywords: ``--pop-size 50`` is ``pop_size=50``,
``--chunk-size 2000`` is ``chunk_size=2000``; the shared ones (pop_size,
offspring_per_parent, sigma, archive_additions, novelty_k) and the algorithm's own.
A setting left out keeps the binary's default; an unknown one or a value out of
range is a ValueError, a value of the wrong type a TypeError, each one line naming
the setting. Each class's docstring lists its settings (their entries in the
compiled core, which the flags and docs/cli.md also come from).
"""
import json
import numbers
import os
from typing import TYPE_CHECKING, Any, Callable, Dict, Optional, Tuple, Union

import numpy as np

from serene import _core
from serene._arguments import INT64_MAX, UINT64_MAX, whole_number
from serene._progress import progress_line
from serene._seam import Evaluations, Problem, recorded_problem
from serene._settings_docs import REFERENCE, document
from serene.tasks import Task
from serene._tables import archive_key, parse_table

if TYPE_CHECKING:  # each algorithm's keyword settings, typed by the stubs of _core (scripts/settings_reference.py)
    from typing import Unpack

    from serene._core import CmameSettings, MeSettings, Nsga2Settings, NsSettings, RndSettings, SereneSettings


class Archive:
    """An archive the algorithm returns: genomes[n, p], bd[n, d], reward[n],
    area[n] and evaluation[n] (the index of the evaluation that made each policy)."""

    def __init__(self, arrays: Dict[str, np.ndarray]):
        self.genomes: np.ndarray = arrays["genomes"]
        self.bd: np.ndarray = arrays["bd"]
        self.reward: np.ndarray = arrays["reward"]
        self.area: np.ndarray = arrays["area"]
        self.evaluation: np.ndarray = arrays["evaluation"]

    def __len__(self) -> int:
        return len(self.reward)

    def __repr__(self) -> str:
        return "Archive(size=%d)" % len(self)


Evaluator = Union[Callable[[np.ndarray], Evaluations], Any]


class Algorithm:
    """A search algorithm on ``problem`` (a serene.Problem, or a task: its problem)."""

    name = ""

    def __init__(self, problem: Union[Problem, Any], *, seed: int = _core.default_seed,
                 budget: int = _core.default_budget, metrics_every: int = _core.default_metrics_every,
                 **settings: Any):
        self._task = task_record(problem)
        problem = getattr(problem, "problem", problem)
        if not isinstance(problem, Problem):
            raise ValueError("problem must be a serene.Problem or a task (got %s)" % type(problem).__name__)
        seed = whole_number("seed", seed, 0, UINT64_MAX)
        budget = whole_number("budget", budget, 1, INT64_MAX)
        metrics_every = whole_number("metrics_every", metrics_every, 1, INT64_MAX)
        self.problem = problem
        self._run = _core.Run(self.name, problem.genome_size, list(problem.bd_bounds), problem.reward_areas, seed,
                              budget, metrics_every, settings)
        self._keywords = {key: json_value(value) for key, value in settings.items()}
        self._record: Optional[Dict[str, Any]] = None  # the config.json of a run loaded, kept as it was

    def ask(self) -> Optional[np.ndarray]:
        """The next genomes to evaluate, float64[n, genome_size]; the same batch
        until it is told; None once the run is done. Ctrl-C interrupts the wait."""
        return self._run.ask()

    def tell(self, evaluations: Evaluations) -> None:
        """The outcomes of the batch asked, row for row (ValueError for a wrong
        count, shape, dtype, area or a non-finite value: the batch stays pending)."""
        self._run.tell(evaluations.bd, evaluations.reward, evaluations.area)

    def run(self, task_or_callable: Evaluator, budget: Optional[int] = None, *,
            progress: Union[bool, float] = False,
            callback: Optional[Callable[[Dict[str, Any]], None]] = None) -> "Algorithm":
        """Asks, evaluates with the task (or any callable from genomes to
        Evaluations) and tells until the run is done or, with ``budget``, until
        this call has spent that many evaluations (the last batch in full).

        ``callback(metrics)`` is called after each batch with ``self.metrics``.
        ``progress``: the task binaries' progress line on stderr, redrawn in place
        on a terminal, else a line every 10 s (or every ``progress`` seconds)."""
        evaluate = getattr(task_or_callable, "evaluate", task_or_callable)
        if self._task is None:
            self._task = task_record(task_or_callable)
        line = progress_line(type(self).__name__, progress)
        stop = None if budget is None else self.evaluations + budget
        while stop is None or self.evaluations < stop:
            genomes = self.ask()
            if genomes is None:
                break
            self.tell(evaluate(genomes))
            if callback is not None:
                callback(self.metrics)
            if line is not None:
                line.update(self._run)
        if line is not None:
            line.finish()
        return self

    def save(self, folder: str, *, overwrite: bool = False) -> None:
        """Writes the run as of the last batch told into ``folder``, the files of a
        task binary's run folder (docs/cli.md): config.json, metrics.csv, the
        archives, the algorithm's tables, summary.json once done, and checkpoint.bin,
        from which ``serene.load(folder)`` continues it. A folder that is not empty is
        refused (FileExistsError) unless it holds this run (its config.json is the one
        this run writes: the folder it was loaded from or saved to), whose files are
        replaced one by one, checkpoint.bin last, or ``overwrite``, which replaces its run."""
        folder = os.fspath(folder)
        if not overwrite:
            self._refuse_a_taken_folder(folder)
        self._run.save(folder, json.dumps(self._config()), overwrite)

    def _refuse_a_taken_folder(self, folder: str) -> None:
        if os.path.isdir(folder) and os.listdir(folder) and not self._holds_this_run(folder):
            raise FileExistsError("%s is not empty (pass overwrite=True to replace its run)" % folder)

    def _holds_this_run(self, folder: str) -> bool:
        try:
            with open(os.path.join(folder, "config.json")) as file:
                return bool(json.load(file) == self._config())
        except (OSError, ValueError):
            return False

    def _config(self) -> Dict[str, Any]:
        """config.json of the run: the core's record, the task, and the keywords it is rebuilt
        from; a run loaded keeps the config.json it was loaded from, as a --resume does."""
        if self._record is not None:
            return dict(self._record)
        config = json.loads(self._run.record)
        config.update(self._task or {"task": "python"})
        config["keywords"] = self._keywords
        return config

    def __getstate__(self) -> Dict[str, Any]:
        config = json.dumps(self._config())
        return {"config": config, "checkpoint": self._run.checkpoint(config)}

    def __setstate__(self, state: Dict[str, Any]) -> None:
        rebuild(self, json.loads(state["config"]))
        self._run.resume(state["checkpoint"], state["config"])

    @property
    def done(self) -> bool:
        """True once the budget is spent and the algorithm has returned its archives."""
        return self._run.done

    @property
    def evaluations(self) -> int:
        """Evaluations told so far."""
        return self._run.evaluations

    @property
    def budget(self) -> int:
        return self._run.budget

    @property
    def settings(self) -> Dict[str, Any]:
        """Seed, budget and the algorithm's own settings, as config.json resolves them."""
        return json.loads(self._run.settings_json)

    @property
    def archives(self) -> Dict[str, Archive]:
        """The archives by name: "novelty" (NS, NSGA-II, RND, SERENE), "reward"
        (SERENE), "elites" (MAP-Elites, CMA-ME); as of the last batch told."""
        return {archive_key(name): Archive(arrays) for name, arrays in self._run.archives().items()}

    @property
    def metrics(self) -> Dict[str, Any]:
        """The run's metrics now (docs/spec.md §5): evaluations, coverage,
        coverage_exploration, uniformity, max_reward and max_reward_archive (per
        area), qd_score, evals_exploration, evals_area (per area), evals_phase (by name)."""
        return self._run.metrics()

    def metrics_history(self, frames: Optional[bool] = None) -> Any:
        """The rows of the run's metrics.csv so far (every metrics_every evaluations)."""
        return parse_table(self._run.metrics_csv(), frames)

    def tables(self, frames: Optional[bool] = None) -> Dict[str, Any]:
        """The algorithm's own tables, e.g. SERENE's "emitters"."""
        return {name: parse_table(text, frames) for name, text in self._run.tables_csv().items()}

    @property
    def summary(self) -> Dict[str, float]:
        """The algorithm's own figures of the run (summary.json's algorithm_summary)."""
        return self._run.summary()

    def __repr__(self) -> str:
        return "%s(evaluations=%d, budget=%d, done=%s)" % (type(self).__name__, self.evaluations, self.budget, self.done)


class Serene(Algorithm):
    """SERENE: novelty search and reward emitters sharing the budget chunk by chunk."""
    name = "serene"

    if TYPE_CHECKING:
        def __init__(self, problem: Union[Problem, Any], *, seed: int = ..., budget: int = ..., metrics_every: int = ...,
                     **settings: Unpack[SereneSettings]) -> None: ...


class NoveltySearch(Algorithm):
    """Novelty Search (the shared settings only)."""
    name = "ns"

    if TYPE_CHECKING:
        def __init__(self, problem: Union[Problem, Any], *, seed: int = ..., budget: int = ..., metrics_every: int = ...,
                     **settings: Unpack[NsSettings]) -> None: ...


class Nsga2(Algorithm):
    """NSGA-II on (novelty, reward) (the shared settings only)."""
    name = "nsga2"

    if TYPE_CHECKING:
        def __init__(self, problem: Union[Problem, Any], *, seed: int = ..., budget: int = ..., metrics_every: int = ...,
                     **settings: Unpack[Nsga2Settings]) -> None: ...


class MapElites(Algorithm):
    """MAP-Elites, on a regular grid (cells= per axis) or a CVT (grid="cvt", centroids=)."""
    name = "me"

    if TYPE_CHECKING:
        def __init__(self, problem: Union[Problem, Any], *, seed: int = ..., budget: int = ..., metrics_every: int = ...,
                     **settings: Unpack[MeSettings]) -> None: ...


class CmaMe(Algorithm):
    """CMA-ME, on MAP-Elites' grid (grid=, cells=, centroids=)."""
    name = "cmame"

    if TYPE_CHECKING:
        def __init__(self, problem: Union[Problem, Any], *, seed: int = ..., budget: int = ..., metrics_every: int = ...,
                     **settings: Unpack[CmameSettings]) -> None: ...


class RandomSearch(Algorithm):
    """Random search (the shared settings only; pop_size: genomes per generation)."""
    name = "rnd"

    if TYPE_CHECKING:
        def __init__(self, problem: Union[Problem, Any], *, seed: int = ..., budget: int = ..., metrics_every: int = ...,
                     **settings: Unpack[RndSettings]) -> None: ...


document(Algorithm, "Settings every algorithm takes", REFERENCE["shared"])
for _algorithm in (Serene, NoveltySearch, Nsga2, MapElites, CmaMe, RandomSearch):
    document(_algorithm, "Own settings", REFERENCE["algorithms"][_algorithm.name])

BY_NAME = {algorithm.name: algorithm for algorithm in (Serene, NoveltySearch, Nsga2, MapElites, CmaMe, RandomSearch)}


def task_record(task: Any) -> Optional[Dict[str, Any]]:
    """config.json's "task" and "task_settings" of one of the project's tasks; None for anything else."""
    if isinstance(task, Task):
        return {"task": task.name, "task_settings": task.settings}
    return None


def json_value(value: Any) -> Any:
    """A keyword setting as config.json keeps it (NumPy numbers as Python's)."""
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        return int(value)
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return float(value)
    return value


def recorded_keywords(config: Dict[str, Any]) -> Dict[str, Any]:
    """The keyword settings of a task binary's config.json: its "algorithm_settings" read back
    through the settings' entries (each names its place there); one not recorded keeps its default."""
    recorded = config["algorithm_settings"]
    keywords = {}
    for entry in REFERENCE["shared"] + REFERENCE["algorithms"][config["algorithm"]]:
        part = recorded.get(entry["section"], {}) if entry["section"] else recorded
        if entry["key"] in part:
            keywords[entry["keyword"]] = part[entry["key"]]
    return keywords


def rebuild(algorithm: Algorithm, config: Dict[str, Any]) -> None:
    """Makes ``algorithm`` (an instance not yet set up) the run config.json records, not yet
    started: from its "keywords" (saved from Python) or else its "algorithm_settings" (a task
    binary's run). The run keeps ``config`` as its config.json."""
    keywords = config["keywords"] if "keywords" in config else recorded_keywords(config)
    Algorithm.__init__(algorithm, recorded_problem(config), seed=config["seed"], budget=config["budget"],
                       metrics_every=config["metrics_every"], **keywords)
    algorithm._task = None if config["task"] == "python" else {
        "task": config["task"], "task_settings": config.get("task_settings", {})}
    algorithm._record = config


__all__ = ["Algorithm", "Archive", "Serene", "NoveltySearch", "Nsga2", "MapElites", "CmaMe", "RandomSearch"]
