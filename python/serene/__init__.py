"""SERENE and its baselines on the project's robot tasks, from Python.

- ``serene.tasks``: HardMaze, Curling, RedundantArm, AntMaze; ``evaluate(genomes)``
  returns ``serene.Evaluations``, bit-identical to the task binary's ``--eval``.
- ``serene.algorithms``: Serene, NoveltySearch, Nsga2, MapElites, CmaMe, RandomSearch
  with ``ask()`` / ``tell(evaluations)``; a run told what the task computes is the
  run its task binary makes with the same seed.
- ``serene.results.load_run(folder)``: the tables of a run folder.
- ``serene.Problem``, ``serene.Evaluations``: what a task written in Python gives.

The full reference is docs/python.md.
"""
from serene._seam import Evaluations, Problem
from serene import algorithms, results, tasks

__all__ = ["Problem", "Evaluations", "tasks", "algorithms", "results"]
