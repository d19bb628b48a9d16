"""Runs you keep: ``serene.run`` makes a whole run with the task binaries' run folder, and
``serene.load`` continues a saved one (``Algorithm.save``, ``serene.run``'s checkpoints, or a
task binary's ``--checkpoint-every``), bit for bit as if it had never stopped. A saved run is
its config.json and checkpoint.bin, the journal of every outcome told: loading rebuilds the
algorithm from config.json and replays the journal through it (docs/python.md, "Runs you
keep")."""
import json
import os
from typing import Any, Callable, Dict, Optional, Union

from serene import tasks
from serene._arguments import INT64_MAX, whole_number
from serene._settings_docs import REFERENCE
from serene.algorithms import BY_NAME, Algorithm, Evaluator, rebuild


def read_config(folder: str) -> Dict[str, Any]:
    path = os.path.join(folder, "config.json")
    if not os.path.isfile(path):
        raise FileNotFoundError("%s holds no saved run (no config.json)" % folder)
    with open(path) as file:
        return json.load(file)


def load(folder: str) -> Algorithm:
    """The algorithm saved in ``folder`` (by Python or by a task binary's
    ``--checkpoint-every``), at the batch it was saved after: its next ``ask()`` is the
    batch an uninterrupted run would ask next. ValueError for a folder whose checkpoint is
    not its config.json's run or not this build's."""
    folder = os.fspath(folder)
    config = read_config(folder)
    checkpoint_path = os.path.join(folder, "checkpoint.bin")
    if not os.path.isfile(checkpoint_path):
        raise FileNotFoundError("%s holds no saved run (no checkpoint.bin; a task binary writes it only with "
                                "--checkpoint-every)" % folder)
    if config.get("algorithm") not in BY_NAME:
        raise ValueError("%s/config.json records no algorithm of this package (algorithm: %s)"
                         % (folder, json.dumps(config.get("algorithm"))))
    algorithm = BY_NAME[config["algorithm"]].__new__(BY_NAME[config["algorithm"]])
    rebuild(algorithm, config)
    with open(checkpoint_path, "rb") as file:
        checkpoint = file.read()
    try:
        algorithm._run.resume(checkpoint, json.dumps(config))
    except ValueError as error:
        raise ValueError("%s: %s" % (folder, error)) from None
    return algorithm


TASKS = {task.name: task for task in (tasks.HardMaze, tasks.Curling, tasks.RedundantArm, tasks.AntMaze)}


def load_task(folder: str, **runtime: Any) -> tasks.Task:
    """The project's task the run in ``folder`` ran on, rebuilt from its config.json: the
    task's settings from "task_settings", and, for a task binary's run, "episode_steps",
    "seed" and "math", which a run saved from Python does not record (``runtime`` keywords,
    e.g. ``threads`` or ``episode_steps``, are added or replace them).
    ValueError for a run on a task of one's own, or a task whose settings now differ from
    the recorded ones (a map edited since, a task file changed or gone)."""
    folder = os.fspath(folder)
    config = read_config(folder)
    if config.get("task") not in TASKS:
        raise ValueError("%s/config.json records no task of the project (task: %s)"
                         % (folder, json.dumps(config.get("task"))))
    recorded = config.get("task_settings", {})
    settings = {} if "keywords" in config else {key: config[key] for key in ("episode_steps", "seed", "math")
                                                  if key in config}
    for entry in REFERENCE["tasks"].get(config["task"], []):
        if entry["key"] in recorded:
            value = recorded[entry["key"]]
            settings[entry["keyword"]] = value["path"] if entry["keyword"] == "task_file" else value
    settings.update(runtime)
    task = TASKS[config["task"]](**settings)
    differing = sorted(key for key in set(recorded) | set(task.settings) if recorded.get(key) != task.settings.get(key))
    if differing:
        raise ValueError("%s: the task rebuilt from config.json differs from the run's: task_settings/%s"
                         % (folder, ", task_settings/".join(differing)))
    return task


def run(task: Evaluator, algorithm: Algorithm, out: Optional[str] = None, *, overwrite: bool = False,
        checkpoint_every: Optional[int] = None, progress: Union[bool, float] = False,
        callback: Optional[Callable[[Dict[str, Any]], None]] = None) -> Algorithm:
    """Runs ``algorithm`` on ``task`` (one of serene.tasks, or any callable from genomes to
    Evaluations) to the end of its budget and, with ``out``, saves it there: the files of
    a task binary's run folder. A folder with files in it is refused before the run starts
    (FileExistsError) unless ``overwrite``, or unless it holds this run (its config.json is
    this run's: a run loaded from it, or saved there before). ``checkpoint_every=N`` also
    saves the run there after the batch that reaches each multiple of N evaluations, so
    that ``serene.load(out)`` continues a run that was stopped. ``progress`` and
    ``callback`` as in ``Algorithm.run``."""
    if checkpoint_every is not None:
        if out is None:
            raise ValueError("checkpoint_every needs out, the folder the checkpoints are saved to")
        checkpoint_every = whole_number("checkpoint_every", checkpoint_every, 1, INT64_MAX)
    if out is not None and not overwrite:
        algorithm._refuse_a_taken_folder(os.fspath(out))  # before the run, not after it
    passed = [algorithm.evaluations // checkpoint_every] if checkpoint_every else []

    def checkpoint(metrics: Dict[str, Any]) -> None:
        """Saves after the batch that reaches a multiple of checkpoint_every, then calls callback."""
        if algorithm.evaluations // checkpoint_every > passed[0]:
            algorithm.save(out, overwrite=overwrite)
            passed[0] = algorithm.evaluations // checkpoint_every
        if callback is not None:
            callback(metrics)

    algorithm.run(task, progress=progress, callback=checkpoint if checkpoint_every else callback)
    if out is not None:
        algorithm.save(out, overwrite=overwrite)
    return algorithm


__all__ = ["load", "load_task", "run"]
