"""Runs you keep: ``serene.run`` makes a whole run with the task binaries' run folder, and
``serene.load`` continues a saved one (``Algorithm.save``), bit for bit as if it had never
stopped. A saved run is its config.json and checkpoint.bin, the journal of every outcome
told: loading rebuilds the algorithm from config.json and replays the journal through it
(docs/python.md, "Runs you keep")."""
import json
import os
from typing import Any, Callable, Dict, Optional, Union

from serene.algorithms import BY_NAME, Algorithm, Evaluator, rebuild


def load(folder: str) -> Algorithm:
    """The algorithm saved in ``folder``, at the batch it was saved after: its next
    ``ask()`` is the batch an uninterrupted run would ask next. ValueError for a folder
    whose checkpoint is not its config.json's run or not this build's."""
    folder = os.fspath(folder)
    config_path, checkpoint_path = os.path.join(folder, "config.json"), os.path.join(folder, "checkpoint.bin")
    for path in (config_path, checkpoint_path):
        if not os.path.isfile(path):
            raise FileNotFoundError("%s holds no saved run (no %s)" % (folder, os.path.basename(path)))
    with open(config_path) as file:
        config_text = file.read()
    config = json.loads(config_text)
    if "keywords" not in config or config.get("algorithm") not in BY_NAME:
        raise ValueError("%s was not saved from Python (its config.json has no keywords): "
                         "resume it with its binary's --resume" % config_path)
    algorithm = BY_NAME[config["algorithm"]].__new__(BY_NAME[config["algorithm"]])
    rebuild(algorithm, config)
    with open(checkpoint_path, "rb") as file:
        checkpoint = file.read()
    try:
        algorithm._run.resume(checkpoint, json.dumps(config))
    except ValueError as error:
        raise ValueError("%s: %s" % (folder, error)) from None
    return algorithm


def run(task: Evaluator, algorithm: Algorithm, out: Optional[str] = None, *, overwrite: bool = False,
        progress: Union[bool, float] = False,
        callback: Optional[Callable[[Dict[str, Any]], None]] = None) -> Algorithm:
    """Runs ``algorithm`` on ``task`` (one of serene.tasks, or any callable from genomes to
    Evaluations) to the end of its budget and, with ``out``, saves it there: the files of
    a task binary's run folder. ``progress`` and ``callback`` as in ``Algorithm.run``."""
    algorithm.run(task, progress=progress, callback=callback)
    if out is not None:
        algorithm.save(out, overwrite=overwrite)
    return algorithm


__all__ = ["load", "run"]
