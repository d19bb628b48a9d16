"""serene.tasks: outcomes bit-identical to the binaries' --eval, checked inputs, the GIL released."""
import re
import threading
import time

import numpy as np
import pytest
from conftest import random_genomes, requires_task, run_binary, run_python

import serene
from serene._tables import parse_table

TASKS = [
    ("redarm", serene.tasks.RedundantArm, {}),
    ("redarm", serene.tasks.RedundantArm, {"reward_mode": "stop"}),
    ("hardmaze", serene.tasks.HardMaze, {}),
    ("curling", serene.tasks.Curling, {}),
    ("curling", serene.tasks.Curling, {"backend": "box2d"}),
    ("redarm", serene.tasks.RedundantArm, {"math": "fast"}),
    ("hardmaze", serene.tasks.HardMaze, {"math": "fast"}),
    ("curling", serene.tasks.Curling, {"math": "fast"}),
    pytest.param("antmaze", serene.tasks.AntMaze, {"episode_steps": 100}, marks=requires_task("antmaze")),
    pytest.param("antmaze", serene.tasks.AntMaze, {"episode_steps": 100, "backend": "soa"},
                 marks=requires_task("antmaze")),
]


@pytest.mark.parametrize("task_name, task_class, settings", TASKS)
def test_evaluate_is_the_binarys_replay_bit_for_bit(tmp_path, task_name, task_class, settings):
    task = task_class(threads=2, **settings)
    genomes = random_genomes(task.problem, 24, seed=len(settings) + 7)
    genome_file = tmp_path / "genomes.csv"
    genome_file.write_text("\n".join(",".join(repr(gene) for gene in genome) for genome in genomes) + "\n")
    flags = []
    for keyword, value in settings.items():
        flags += ["--" + keyword.replace("_", "-"), value]
    run_binary(task_name, "--eval", genome_file, "--out", tmp_path / "replay.csv", "--threads", 1, "--quiet", *flags)
    replay = parse_table((tmp_path / "replay.csv").read_text(), frames=False)

    outcomes = task.evaluate(genomes)
    assert outcomes.bd.shape == (24, task.problem.bd_dims) and outcomes.bd.dtype == np.float64
    assert np.array_equal(outcomes.bd[:, 0], replay["bd_x"]) and np.array_equal(outcomes.bd[:, 1], replay["bd_y"])
    assert np.array_equal(outcomes.reward, replay["reward"])
    assert np.array_equal(outcomes.area, replay["area"])
    assert list(replay) == ["bd_x", "bd_y", "reward", "area"] + task.extra_columns
    assert sorted(outcomes.extra) == sorted(task.extra_columns)
    for column in task.extra_columns:
        assert np.array_equal(getattr(outcomes, column), replay[column]), column


def test_results_do_not_depend_on_threads(arm):
    genomes = random_genomes(arm.problem, 50, seed=3)
    one, two = arm.evaluate(genomes, threads=1), arm.evaluate(genomes, threads=2)
    for name in ("bd", "reward", "area", "stop_step"):
        assert np.array_equal(getattr(one, name), getattr(two, name))


def test_math_fast_is_the_projects_inexact_functions_not_the_c_librarys():
    genomes = random_genomes(serene.tasks.RedundantArm().problem, 200, seed=5)
    exact = serene.tasks.RedundantArm(threads=1).evaluate(genomes)
    fast = serene.tasks.RedundantArm(threads=1, math="fast").evaluate(genomes)
    assert not np.array_equal(exact.bd, fast.bd)  # the arm's double state keeps the last ulps
    assert np.max(np.abs(exact.bd - fast.bd)) < 1e-9


def test_problem_gives_genome_size_bd_bounds_and_reward_areas(tmp_path):
    run_binary("hardmaze", "--algo", "rnd", "--budget", 10, "--out", tmp_path / "run", "--quiet")
    stored = serene.results.load_run(str(tmp_path / "run"), frames=False).config["problem"]
    problem = serene.tasks.HardMaze(threads=1).problem
    assert problem.genome_size == stored["genome_size"]
    assert problem.bd_bounds == tuple(zip(stored["bd_lower"], stored["bd_upper"]))
    assert problem.reward_areas == stored["reward_areas"] and problem.bd_dims == 2


@pytest.mark.parametrize("make_genomes, reason", [
    (lambda p: np.zeros(p), "2-D array (got shape (63,))"),
    (lambda p: np.zeros((2, 3, p)), "2-D array (got shape (2, 3, 63))"),
    (lambda p: np.zeros((4, p - 1)), "63 genes per row (got shape (4, 62))"),
    (lambda p: np.zeros((4, p), dtype=complex), "dtype complex128"),
    (lambda p: np.zeros((4, p), dtype=bool), "dtype bool"),
    (lambda p: np.array([["a"] * p]), "dtype <U1"),
    (lambda p: np.full((4, p), np.nan), "finite (row 0"),
    (lambda p: np.vstack([np.zeros((2, p)), np.full((1, p), np.inf)]), "finite (row 2"),
])
def test_bad_genomes_are_a_value_error_with_the_reason(make_genomes, reason):
    maze = serene.tasks.HardMaze(threads=1)
    with pytest.raises(ValueError, match=re.escape(reason)):
        maze.evaluate(make_genomes(maze.problem.genome_size))


def test_genomes_of_other_real_dtypes_and_lists_give_the_same_outcomes(arm):
    genomes = np.round(random_genomes(arm.problem, 5, seed=1) * 4)
    reference = arm.evaluate(genomes)
    for same in (genomes.astype(np.int32), genomes.tolist(), np.asfortranarray(genomes)):
        assert np.array_equal(arm.evaluate(same).bd, reference.bd)


def test_bad_settings_are_a_value_error_naming_them():
    with pytest.raises(ValueError, match="unknown setting 'bakend' for curling.*backend"):
        serene.tasks.Curling(bakend="box2d")
    with pytest.raises(ValueError, match="--backend"):
        serene.tasks.Curling(backend="bullet")
    with pytest.raises(ValueError, match="threads must be in 1..256"):
        serene.tasks.RedundantArm(threads=0)
    with pytest.raises(ValueError, match="threads must be in 1..256"):
        serene.tasks.RedundantArm(threads=1).evaluate(np.zeros((1, 228)), threads=300)
    with pytest.raises(ValueError, match=re.escape("unknown math 'quick' (expected exact, fast)")):
        serene.tasks.HardMaze(math="quick")
    with pytest.raises(ValueError, match=re.escape("episode_steps must be in 1..2147483647 (got 0)")):
        serene.tasks.RedundantArm(episode_steps=0)
    with pytest.raises(ValueError, match="cannot|open|read"):
        serene.tasks.HardMaze(map="/nonexistent/maze.pbm")


def test_a_task_file_number_at_the_double_limits_is_a_value_error_naming_it(tmp_path):
    path = tmp_path / "tiny.json"
    path.write_text('{"world_size": 1e-310}')
    with pytest.raises(ValueError, match=re.escape("world_size: must be in [24, 6000], got 1e-310")):
        serene.tasks.HardMaze(task_file=str(path))


def test_a_forked_child_evaluates_with_its_parents_task():
    """libgomp's threads are not in a child of os.fork() (multiprocessing's
    default): there a batch runs on the calling thread, with the same outcomes."""
    result = run_python("""
        import os, numpy as np, serene
        arm = serene.tasks.RedundantArm(threads=2)
        genomes = np.random.default_rng(1).uniform(-1, 1, size=(64, 228))
        parent = arm.evaluate(genomes)
        child = os.fork()
        if child == 0:
            os._exit(0 if np.array_equal(arm.evaluate(genomes).bd, parent.bd) else 1)
        print(os.waitstatus_to_exitcode(os.waitpid(child, 0)[1]))
    """, timeout=60)
    assert result.returncode == 0 and result.stdout.strip() == "0", result.stdout + result.stderr


def test_simulation_releases_the_gil(arm):
    """A second Python thread keeps running while a long batch is simulated."""
    genomes = random_genomes(arm.problem, 20000, seed=2)
    ticks, evaluating = [], threading.Event()
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            if evaluating.is_set():
                ticks.append(time.perf_counter())
            time.sleep(0.001)

    ticker = threading.Thread(target=tick)
    ticker.start()
    try:
        evaluating.set()
        start = time.perf_counter()
        arm.evaluate(genomes, threads=1)
        end = time.perf_counter()
    finally:
        stop.set()
        ticker.join()
    assert end - start > 0.05, "batch too short to tell"
    middle = [t for t in ticks if start + (end - start) / 3 < t < end - (end - start) / 3]
    assert len(middle) >= 3, "the other thread did not run during the simulation"
