"""SERENE and its baselines on the project's robot tasks, from Python.

- ``serene.tasks``: HardMaze, Curling, RedundantArm, AntMaze; ``evaluate(genomes)``
  returns ``serene.Evaluations``, bit-identical to the task binary's ``--eval``.
- ``serene.algorithms``: Serene, NoveltySearch, Nsga2, MapElites, CmaMe, RandomSearch
  with ``ask()`` / ``tell(evaluations)``; a run told what the task computes is the
  run its task binary makes with the same seed.
- ``serene.run(task, algorithm, out=folder)``: a whole run, saved as a task binary's run
  folder; ``algorithm.save(folder)`` and ``serene.load(folder)``: a run kept and continued;
  ``serene.load_task(folder)``: the task it ran on.
- ``serene.results.load_run(folder)``: the tables of a run folder.
- ``serene.plots``: archive heatmaps, coverage curves, budget splits (needs matplotlib).
- ``serene.Problem``, ``serene.Evaluations``: what a task written in Python gives.
- ``serene.__version__``: the version the binaries' ``--version`` print; ``serene.commit``:
  the git commit the module was built from ("" outside a checkout).

The full reference is docs/python.md.
"""
import importlib
from typing import Any

from serene._seam import Evaluations, Problem
from serene import results

# Imported on first use: tasks and algorithms need the compiled extension _core, plots
# matplotlib; results and the seam need neither (scripts/ read run folders from a checkout).
_ON_FIRST_USE = ("tasks", "algorithms", "plots")


# The version is the compiled core's, so that it is the binaries' (one definition: VERSION).
_OF_THE_CORE = {"__version__": "version", "commit": "commit"}


# Functions of serene.runs, imported on first use as tasks and algorithms are.
_OF_RUNS = ("run", "load", "load_task")


def __getattr__(name: str) -> Any:
    if name in _ON_FIRST_USE:
        return importlib.import_module("serene." + name)
    if name in _OF_RUNS:
        return getattr(importlib.import_module("serene.runs"), name)
    if name in _OF_THE_CORE:
        return getattr(importlib.import_module("serene._core"), _OF_THE_CORE[name])
    raise AttributeError("module 'serene' has no attribute %r" % name)


__all__ = ["Problem", "Evaluations", "tasks", "algorithms", "results", "plots", "run", "load", "load_task"]
