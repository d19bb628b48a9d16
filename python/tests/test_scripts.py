"""The scripts read and draw through the checkout's serene package, with no install and no
PYTHONPATH: scripts/plot_runs.py on a HardMaze run whose task file's map is then gone."""
import os
import shutil
import subprocess
import sys

import pytest
from conftest import run_binary

pytest.importorskip("matplotlib")
SCRIPTS = os.path.join(os.path.dirname(__file__), "..", "..", "scripts")
MAZE = os.path.join(os.path.dirname(__file__), "..", "..", "tasks", "hardmaze", "assets", "maze_hard.pbm")


def plot_runs(*arguments):
    environment = {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}
    return subprocess.run([sys.executable, os.path.join(SCRIPTS, "plot_runs.py")] + [str(a) for a in arguments],
                          capture_output=True, text=True, env=environment, timeout=120)


def test_plot_runs_draws_a_run_and_refuses_one_whose_task_file_map_is_gone(tmp_path):
    shutil.copyfile(MAZE, tmp_path / "my_maze.pbm")
    (tmp_path / "my_task.json").write_text('{"map": "my_maze.pbm"}')
    run_binary("hardmaze", "--algo", "ns", "--budget", 300, "--task-file", tmp_path / "my_task.json",
               "--out", tmp_path / "run", "--quiet")
    drawn = plot_runs("--out", tmp_path / "plots", tmp_path / "run")
    assert drawn.returncode == 0, drawn.stderr
    assert sorted(os.listdir(tmp_path / "plots")) == ["coverage.png", "max_reward.png", "run_archive.png"]

    os.remove(tmp_path / "my_maze.pbm")
    refused = plot_runs("--out", tmp_path / "later", tmp_path / "run")
    assert refused.returncode == 1 and not os.path.exists(tmp_path / "later")
    assert refused.stderr.splitlines() == ["plot_runs.py: error: cannot read run: the map %s of the task file %s is "
                                           "not found" % (tmp_path / "my_maze.pbm", tmp_path / "my_task.json")]
