"""The project's tasks: each evaluates a batch of genomes as its binary's --eval does.

A task's settings are its binary's flags as keywords (``--reward-mode stop`` is
``reward_mode="stop"``); a setting left out keeps the binary's default. Every task
also takes ``threads`` (default: all cores; results do not depend on it),
``episode_steps`` (default: the task's), ``seed`` (the binary's ``--seed``, for
tasks with random draws of their own: the ant's reset noise) and ``math`` (the
binary's ``--math``: "exact", the default, or the inexact "fast").
"""
import json
import os
from typing import TYPE_CHECKING, Any, Dict, List, Optional

import numpy as np

from serene import _core
from serene._arguments import INT32_MAX, UINT64_MAX, text, whole_number
from serene._assets import SHIPPED_ANT_MODEL, SHIPPED_MAZE, asset_path
from serene._seam import Evaluations, Problem
from serene._settings_docs import REFERENCE, document

if TYPE_CHECKING:  # each task's keyword settings, typed by the stubs of _core (scripts/settings_reference.py)
    from typing import Unpack

    from serene._core import AntmazeSettings, CurlingSettings, HardmazeSettings, RedarmSettings


class Task:
    """A task of the project, by its binary's name (serene_<name>)."""

    name = ""

    def __init__(self, *, threads: Optional[int] = None, episode_steps: Optional[int] = None,
                 seed: int = _core.default_seed, math: str = "exact", **settings: Any):
        seed = whole_number("seed", seed, 0, UINT64_MAX)
        steps = 0 if episode_steps is None else whole_number("episode_steps", episode_steps, 1, INT32_MAX)
        self.threads = (min(os.cpu_count() or 1, _core.max_threads) if threads is None
                        else whole_number("threads", threads, 1, _core.max_threads))
        given = {key: value for key, value in settings.items() if value is not None}
        self._task = _core.Task(self.name, self.threads, steps, seed, text("math", math), given)
        genome_size, bd_bounds, reward_areas = self._task.problem
        self.problem = Problem(genome_size, bd_bounds, reward_areas)

    @property
    def extra_columns(self) -> List[str]:
        """Names of the task's extra outcome columns (Evaluations.extra)."""
        return list(self._task.state_columns)

    @property
    def settings(self) -> Dict[str, Any]:
        """The task's settings and constants, as config.json's "task_settings"."""
        return json.loads(self._task.settings_json)

    def evaluate(self, genomes: np.ndarray, threads: Optional[int] = None) -> Evaluations:
        """Outcomes of genomes float64[n, genome_size] (finite reals), bit-identical to --eval.

        The GIL is released while the batch is simulated. ValueError for a bad
        shape, dtype or a non-finite gene.
        """
        threads = self.threads if threads is None else whole_number("threads", threads, 1, _core.max_threads)
        arrays = self._task.evaluate(genomes, threads)
        return Evaluations(arrays["bd"], arrays["reward"], arrays["area"], arrays["extra"])

    __call__ = evaluate

    def __repr__(self) -> str:
        return "%s(%r)" % (type(self).__name__, self.problem)


class HardMaze(Task):
    """The libfastsim-compatible HardMaze; ``map`` defaults to the package's copy of the
    shipped maze."""

    name = "hardmaze"

    if TYPE_CHECKING:
        def __init__(self, *, threads: Optional[int] = ..., episode_steps: Optional[int] = ..., seed: int = ...,
                     math: str = ..., **settings: Unpack[HardmazeSettings]) -> None: ...
    else:
        def __init__(self, *, map: Optional[str] = None, **runtime: Any):
            super().__init__(map=map or asset_path(SHIPPED_MAZE), **runtime)


class Curling(Task):
    """Curling (docs/tasks/curling.md)."""

    name = "curling"

    if TYPE_CHECKING:
        def __init__(self, *, threads: Optional[int] = ..., episode_steps: Optional[int] = ..., seed: int = ...,
                     math: str = ..., **settings: Unpack[CurlingSettings]) -> None: ...


class RedundantArm(Task):
    """The 20-DoF redundant arm."""

    name = "redarm"

    if TYPE_CHECKING:
        def __init__(self, *, threads: Optional[int] = ..., episode_steps: Optional[int] = ..., seed: int = ...,
                     math: str = ..., **settings: Unpack[RedarmSettings]) -> None: ...


class AntMaze(Task):
    """The ant maze (built only with MuJoCo); ``model`` defaults to the package's copy of
    the shipped one; ``reset_noise`` is drawn from ``seed``."""

    name = "antmaze"

    if TYPE_CHECKING:
        def __init__(self, *, threads: Optional[int] = ..., episode_steps: Optional[int] = ..., seed: int = ...,
                     math: str = ..., **settings: Unpack[AntmazeSettings]) -> None: ...
    else:
        def __init__(self, *, model: Optional[str] = None, **runtime: Any):
            if self.name not in _core.task_names():
                raise RuntimeError("this build of serene has no ant maze (it needs MuJoCo: libmujoco-dev)")
            super().__init__(model=model or asset_path(SHIPPED_ANT_MODEL), **runtime)


for _task in (HardMaze, Curling, RedundantArm, AntMaze):
    if _task.name in REFERENCE["tasks"]:
        document(_task, "Settings", REFERENCE["tasks"][_task.name])

__all__ = ["Task", "HardMaze", "Curling", "RedundantArm", "AntMaze"]
