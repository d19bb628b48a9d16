"""serene.algorithms: ask/tell runs that are the CLI's runs, checked tells, clean ends."""
import re

import numpy as np
import pytest
from conftest import flags_of, run_binary, run_python

import serene
from serene import algorithms

# Small runs of every algorithm: (task, algorithm, settings).
SMALL_RUNS = [
    ("redarm", algorithms.NoveltySearch, {"pop_size": 20, "sigma": 0.3}),
    ("redarm", algorithms.RandomSearch, {"pop_size": 30}),
    ("redarm", algorithms.Nsga2, {"pop_size": 20, "novelty_k": 5}),
    ("redarm", algorithms.MapElites, {"me_initial": 100, "me_batch": 40}),
    ("redarm", algorithms.CmaMe, {"cmame_emitters": 2, "cmame_population": 12, "cmame_sigma0": 0.25}),
    ("redarm", algorithms.Serene, {"pop_size": 20, "chunk_size": 300, "emitter_pop_size": 5}),
    ("hardmaze", algorithms.Serene, {"chunk_size": 300, "bootstrap_rule": "released"}),
    ("redarm", algorithms.Serene, {"pop_size": 20, "chunk_size": 300, "parallel_emitters": 4}),
    ("redarm", algorithms.Serene, {"pop_size": 20, "chunk_size": 300, "emitter_sigma_scale": "distance"}),
    ("curling", algorithms.MapElites, {"me_initial": 50}),
    ("redarm", algorithms.MapElites, {"cells": 10}),
    ("redarm", algorithms.CmaMe, {"grid": "cvt", "centroids": 60, "cmame_emitters": 2, "cmame_population": 12}),
]
TASK_CLASSES = {"redarm": serene.tasks.RedundantArm, "hardmaze": serene.tasks.HardMaze, "curling": serene.tasks.Curling}


@pytest.mark.parametrize("task_name, algorithm_class, settings", SMALL_RUNS)
def test_ask_tell_run_has_the_clis_archives_bit_for_bit(tmp_path, task_name, algorithm_class, settings):
    budget, seed = 1200, 11
    run_binary(task_name, "--algo", algorithm_class.name, "--budget", budget, "--seed", seed, "--threads", 2,
               "--metrics-every", 100, "--out", tmp_path / "cli", "--quiet", *flags_of(settings))
    cli = serene.results.load_run(str(tmp_path / "cli"), frames=False)

    task = TASK_CLASSES[task_name](threads=1)
    search = algorithm_class(task.problem, seed=seed, budget=budget, metrics_every=100, **settings)
    while not search.done:
        genomes = search.ask()
        if genomes is None:
            break
        search.tell(task.evaluate(genomes))
    assert search.done and search.ask() is None and search.evaluations == budget

    assert sorted(search.archives) == sorted(cli.archives)
    for name, archive in search.archives.items():
        stored = cli.archives[name]
        assert len(archive) == len(stored["reward"]) > 0, name
        genes = np.column_stack([stored["g%d" % g] for g in range(task.problem.genome_size)])
        assert np.array_equal(archive.genomes, genes), name
        assert np.array_equal(archive.bd, np.column_stack([stored["bd_x"], stored["bd_y"]])), name
        for column in ("reward", "area", "evaluation"):
            assert np.array_equal(getattr(archive, column), stored[column]), (name, column)
    history = search.metrics_history(frames=False)
    assert sorted(history) == sorted(cli.metrics)
    for column, values in cli.metrics.items():
        assert np.array_equal(history[column], values), column
    assert search.metrics["coverage"] == cli.summary["coverage"]
    assert search.metrics["max_reward"] == cli.summary["max_reward_per_area"]
    assert search.metrics["qd_score"] == cli.summary["qd_score"]
    for name, table in search.tables(frames=False).items():
        for column, values in cli.tables[name].items():
            assert np.array_equal(table[column], values), (name, column)


def point_robot(genomes):
    """A task in a few lines of NumPy: the genome's first two genes are where a point robot ends."""
    bd = np.clip(genomes[:, :2], -1.0, 1.0)
    goals, radius = np.array([[0.8, 0.8], [-0.8, 0.6]]), 0.15
    distance = np.linalg.norm(bd[:, None, :] - goals[None, :, :], axis=2)
    nearest = distance.argmin(axis=1)
    inside = distance[np.arange(len(bd)), nearest] < radius
    reward = np.where(inside, 1.0 - distance[np.arange(len(bd)), nearest] / radius, 0.0)
    return serene.Evaluations(bd=bd, reward=reward, area=np.where(inside, nearest, -1))


POINT = serene.Problem(genome_size=4, bd_bounds=[(-1.0, 1.0), (-1.0, 1.0)], reward_areas=2)


def test_a_python_task_runs_and_one_seed_fixes_the_run():
    runs = [algorithms.Serene(POINT, seed=seed, budget=3000, chunk_size=300).run(point_robot) for seed in (4, 4, 5)]
    assert all(run.done for run in runs)
    same, other = runs[0].archives["novelty"], runs[2].archives["novelty"]
    assert np.array_equal(same.genomes, runs[1].archives["novelty"].genomes)
    assert not np.array_equal(same.genomes[: len(other)], other.genomes[: len(same)])
    assert runs[0].metrics["evaluations"] == 3000 and runs[0].metrics["coverage"] > 0
    assert max(runs[0].metrics["max_reward"]) > 0, "SERENE found neither goal"
    assert len(runs[0].archives["reward"]) > 0


def test_run_with_a_budget_stops_early_and_continues_to_the_same_end():
    whole = algorithms.NoveltySearch(POINT, seed=2, budget=1000).run(point_robot)
    parts = algorithms.NoveltySearch(POINT, seed=2, budget=1000)
    parts.run(point_robot, budget=300)
    assert 300 <= parts.evaluations < 1000 and not parts.done
    parts.run(point_robot)
    assert parts.done and np.array_equal(parts.archives["novelty"].bd, whole.archives["novelty"].bd)


def test_parallel_emitters_put_several_emitters_children_in_one_batch():
    def batch_sizes(**settings):
        search, sizes = algorithms.Serene(POINT, seed=4, budget=6000, chunk_size=300, **settings), set()
        genomes = search.ask()
        while genomes is not None:
            sizes.add(len(genomes))
            search.tell(point_robot(genomes))
            genomes = search.ask()
        return sizes
    emitter_rounds = {24, 36, 48}  # 2 to 4 emitters' 12 children; NS asks 100 or 200, a bootstrap 6 or 12
    assert batch_sizes(parallel_emitters=4) & emitter_rounds
    assert not batch_sizes() & emitter_rounds
    with pytest.raises(ValueError, match="--parallel-emitters"):
        algorithms.Serene(POINT, parallel_emitters=0)


def test_emitter_sigma_scale_is_recorded_and_checked():
    assert "emitter_sigma_scale" not in algorithms.Serene(POINT).settings["serene"]
    assert algorithms.Serene(POINT, emitter_sigma_scale="distance").settings["serene"]["emitter_sigma_scale"] == "distance"
    with pytest.raises(ValueError, match="--emitter-sigma-scale"):
        algorithms.Serene(POINT, emitter_sigma_scale="both")


def test_settings_are_checked_by_the_algorithms_flags():
    with pytest.raises(ValueError, match="unknown setting 'chunk' for serene .*chunk_size"):
        algorithms.Serene(POINT, chunk=10)
    with pytest.raises(ValueError, match="unknown setting 'chunk_size' for ns"):
        algorithms.NoveltySearch(POINT, chunk_size=10)
    with pytest.raises(ValueError, match="--pop-size"):
        algorithms.NoveltySearch(POINT, pop_size=0)
    with pytest.raises(ValueError, match="--chunk-size must be at least 3|--chunk-size"):
        algorithms.Serene(POINT, chunk_size=2)
    with pytest.raises(ValueError, match="--cmame-ranking"):
        algorithms.CmaMe(POINT, cmame_ranking="best")
    with pytest.raises(TypeError, match=re.escape("me: me_batch must be a whole number (got list [1])")):
        algorithms.MapElites(POINT, me_batch=[1])
    with pytest.raises(ValueError, match=re.escape("budget must be in 1..9223372036854775807 (got 0)")):
        algorithms.RandomSearch(POINT, budget=0)
    assert algorithms.Serene(POINT, chunk_size=600, sigma=0.25).settings["serene"]["chunk"] == 600


def squashed_first_genes(dims):
    """A task of `dims` BD dimensions: the first genes squashed into [0, 1], rewarded near 0.5."""
    def evaluate(genomes):
        bd = 1.0 / (1.0 + np.exp(-genomes[:, :dims]))
        distance = np.linalg.norm(bd - 0.5, axis=1)
        rewarded = distance < 0.2
        return serene.Evaluations(bd, np.where(rewarded, 1.0 - distance / 0.2, 0.0), np.where(rewarded, 0, -1))
    return evaluate


@pytest.mark.parametrize("dims", [1, 3, 8])
def test_a_problem_of_any_bd_dimension_runs_and_archives_its_bds(dims):
    problem = serene.Problem(genome_size=dims + 2, bd_bounds=[(0.0, 1.0)] * dims, reward_areas=1)
    evaluate = squashed_first_genes(dims)
    for make in (algorithms.NoveltySearch, algorithms.Serene, algorithms.MapElites):
        search = make(problem, seed=3, budget=1200, **({"chunk_size": 300} if make is algorithms.Serene else {}))
        search.run(evaluate, 1200)
        assert search.done
        archive = search.archives["elites" if make is algorithms.MapElites else "novelty"]
        assert archive.bd.shape == (len(archive.genomes), dims)
        # Each archived BD is what the task gives its genome.
        np.testing.assert_array_equal(archive.bd, evaluate(archive.genomes).bd)
        assert 0 < search.metrics["coverage"] <= 1


def test_qd_score_sums_each_measured_cells_best_reward_whatever_the_archives_grid():
    problem = serene.Problem(genome_size=4, bd_bounds=[(0.0, 1.0)] * 2, reward_areas=1)
    evaluate = squashed_first_genes(2)
    for grid in ({"cells": 8}, {"grid": "cvt", "centroids": 40}):
        search = algorithms.MapElites(problem, seed=5, budget=2000, **grid)
        search.run(evaluate, 2000)
        archive = search.archives["elites"]
        assert 1 < len(archive) <= (64 if "cells" in grid else 40)
        best = {}  # on the measures' 50 x 50 grid, not the archive's own
        for bd, reward, area in zip(archive.bd, archive.reward, archive.area):
            if area >= 0 and reward > 0:
                cell = tuple(np.clip(np.floor(bd * 50), 0, 49).astype(int))
                best[cell] = max(best.get(cell, 0.0), reward)
        assert search.metrics["qd_score"] > 0
        assert search.metrics["qd_score"] == pytest.approx(sum(best.values()), rel=1e-12)
        assert search.metrics_history(frames=False)["qd_score"][-1] == search.metrics["qd_score"]


def test_grid_settings_are_checked_by_name():
    with pytest.raises(ValueError, match="grid"):
        algorithms.MapElites(POINT, grid="hexagons")
    with pytest.raises(TypeError, match="cells must be a whole number"):
        algorithms.MapElites(POINT, cells=4.5)
    with pytest.raises(ValueError, match="--cells is for --grid regular"):
        algorithms.CmaMe(POINT, grid="cvt", cells=4)
    with pytest.raises(ValueError, match="--centroids is for --grid cvt"):
        algorithms.MapElites(POINT, centroids=30)


def test_bd_dimensions_outside_the_grid_or_a_tell_of_other_dimensions_are_refused():
    for bounds in ([], [(0.0, 1.0)] * 25):
        with pytest.raises(ValueError, match="bd_bounds must have 1 to 24 dimensions"):
            algorithms.NoveltySearch(serene.Problem(genome_size=3, bd_bounds=bounds))
    search = algorithms.NoveltySearch(POINT, budget=200)
    genomes = search.ask()
    with pytest.raises(ValueError, match="bd must have 2 columns"):
        search.tell(serene.Evaluations(np.zeros((len(genomes), 3)), np.zeros(len(genomes)), np.full(len(genomes), -1)))


def test_bad_tells_are_refused_and_leave_the_batch_pending():
    search = algorithms.NoveltySearch(POINT, seed=1, budget=400)
    with pytest.raises(RuntimeError, match=re.escape("tell(): no batch is pending (ask() first)")):
        search.tell(point_robot(np.zeros((3, 4))))
    genomes = search.ask()
    good = point_robot(genomes)
    n = len(genomes)
    bad_tells = [
        (serene.Evaluations(good.bd[:-1], good.reward[:-1], good.area[:-1]), "evaluations for a batch of %d" % n),
        (serene.Evaluations(good.bd, good.reward[:-1], good.area), "one row per genome"),
        (serene.Evaluations(good.bd[:, 0], good.reward, good.area), "bd must be a 2-D array"),
        (serene.Evaluations(good.bd, good.reward, good.area.astype(float)), "area must hold whole numbers"),
        (serene.Evaluations(good.bd, np.where(np.arange(n) == 2, np.nan, good.reward), good.area), "reward must be finite \\(row 2"),
        (serene.Evaluations(np.where(np.arange(n)[:, None] == 1, np.inf, good.bd), good.reward, good.area), "bd must be finite \\(row 1"),
        (serene.Evaluations(good.bd, good.reward, np.full(n, 2)), "area must be -1 \\(none\\) or an area in 0..1"),
    ]
    for evaluations, reason in bad_tells:
        with pytest.raises(ValueError, match=reason):
            search.tell(evaluations)
        assert np.array_equal(search.ask(), genomes), "the batch is still the one pending"
    search.tell(good)
    reference = algorithms.NoveltySearch(POINT, seed=1, budget=400).run(point_robot)
    search.run(point_robot)
    assert np.array_equal(search.archives["novelty"].genomes, reference.archives["novelty"].genomes)
    with pytest.raises(RuntimeError, match=re.escape("tell(): the run is done, no batch is pending")):
        search.tell(good)


def test_a_second_tell_without_an_ask_is_refused_not_taken_as_the_next_batch():
    search = algorithms.NoveltySearch(POINT, seed=1, budget=600)
    first = search.ask()
    search.tell(point_robot(first))
    with pytest.raises(RuntimeError, match=re.escape("tell(): no batch is pending (ask() first)")):
        search.tell(point_robot(first))
    search.run(point_robot)
    reference = algorithms.NoveltySearch(POINT, seed=1, budget=600).run(point_robot)
    assert np.array_equal(search.archives["novelty"].genomes, reference.archives["novelty"].genomes)


@pytest.mark.parametrize("reward, area, dtype", [
    (5.0, 0, np.int64), (-1.0, 0, np.int64), (-0.25, -1, np.int64), (1e308, 1, np.int64), (0.5, -1, np.int64),
    (np.nan, 0, np.int64), (np.inf, 1, np.int64), (0.0, 2, np.int64), (0.0, -2, np.int64), (0.0, 2**64 - 1, np.uint64),
])
def test_a_tell_of_an_outcome_no_evaluation_gives_is_refused(reward, area, dtype):
    """Rewards are in [0, 1], and 0 outside every area (-1); an area is one of the problem's."""
    search = algorithms.NoveltySearch(POINT, seed=1, budget=400)
    genomes = search.ask()
    good = point_robot(genomes)
    rewards, areas = good.reward.copy(), np.maximum(good.area, 0 if dtype is np.uint64 else -1).astype(dtype)
    rewards[3], areas[3] = reward, area
    with pytest.raises(ValueError, match="row 3") as refused:
        search.tell(serene.Evaluations(good.bd, rewards, areas))
    assert "\n" not in str(refused.value)
    assert np.array_equal(search.ask(), genomes), "the batch is still the one pending"


def test_arguments_of_the_wrong_type_or_range_are_one_line_errors():
    refused = [
        lambda: algorithms.NoveltySearch(POINT, budget="many"),
        lambda: algorithms.NoveltySearch(POINT, seed=1.5),
        lambda: algorithms.NoveltySearch(POINT, seed=2**64),
        lambda: algorithms.NoveltySearch(POINT, budget=2**70),
        lambda: algorithms.NoveltySearch(POINT, metrics_every=None),
        lambda: algorithms.NoveltySearch(serene.Problem(genome_size=4.5, bd_bounds=[(0, 1), (0, 1)])),
        lambda: serene.tasks.RedundantArm(threads="2"),
        lambda: serene.tasks.RedundantArm(episode_steps=2.5),
        lambda: serene.tasks.RedundantArm(threads=1).evaluate(np.zeros((1, 228)), threads="x"),
        lambda: serene.tasks.RedundantArm(math=1),
    ]
    for make in refused:
        with pytest.raises((TypeError, ValueError)) as raised:
            make()
        assert "\n" not in str(raised.value), str(raised.value)


def test_empty_archives_and_batches_cross_as_empty_arrays():
    elites = algorithms.MapElites(POINT, budget=500).archives["elites"]
    assert elites.genomes.shape == (0, 4) and elites.bd.shape == (0, 2) and elites.reward.shape == (0,)
    outcomes = serene.tasks.RedundantArm(threads=1).evaluate(np.zeros((0, 228)))
    assert outcomes.bd.shape == (0, 2) and len(outcomes) == 0


def test_archives_and_metrics_between_batches():
    search = algorithms.MapElites(POINT, seed=3, budget=500, me_initial=100, me_batch=50)
    assert search.metrics["evaluations"] == 0 and len(search.archives["elites"]) == 0
    search.tell(point_robot(search.ask()))
    assert search.metrics["evaluations"] == search.evaluations == 100
    assert search.metrics["evals_exploration"] + sum(search.metrics["evals_area"]) == 100
    # The grid as it stands after the told batch, not only once the run ends.
    elites = search.archives["elites"]
    assert 0 < len(elites) <= 100 and set(elites.evaluation) <= set(range(100))


def test_destroying_a_run_at_any_point_ends_its_thread_cleanly():
    result = run_python("""
        import gc, numpy as np, serene
        from serene import algorithms
        problem = serene.Problem(genome_size=3, bd_bounds=[(0, 1), (0, 1)], reward_areas=1)
        def evaluate(g):
            return serene.Evaluations(np.abs(np.tanh(g[:, :2])), np.zeros(len(g)), np.full(len(g), -1))
        for cls in (algorithms.Serene, algorithms.NoveltySearch, algorithms.CmaMe, algorithms.MapElites):
            never_asked = cls(problem, budget=1000)
            del never_asked
            waiting = cls(problem, budget=1000)
            waiting.tell(evaluate(waiting.ask()))
            waiting.ask()          # the algorithm waits for this batch
            del waiting
            finished = cls(problem, budget=300).run(evaluate)
            del finished
            gc.collect()
        print("clean")
    """)
    assert result.returncode == 0 and result.stdout.strip() == "clean", result.stderr


def test_a_forked_child_is_refused_the_run_and_exits_without_waiting_for_its_thread():
    """The algorithm's thread is not in a child of os.fork(): the child can
    neither go on with the run nor join that thread; the parent goes on."""
    result = run_python("""
        import os, numpy as np, serene
        from serene import algorithms
        problem = serene.Problem(genome_size=4, bd_bounds=[(-1, 1), (-1, 1)], reward_areas=0)
        def evaluate(g):
            return serene.Evaluations(np.tanh(g[:, :2]), np.zeros(len(g)), np.full(len(g), -1))
        search = algorithms.NoveltySearch(problem, seed=2, budget=1000)
        genomes = search.ask()
        child = os.fork()
        if child == 0:
            try:
                search.tell(evaluate(genomes))
                print("child told")
            except RuntimeError as error:
                print("child refused:", error)
            raise SystemExit(0)  # the interpreter's exit destroys the run
        _, status = os.waitpid(child, 0)
        search.run(evaluate)
        print("parent", search.done, os.waitstatus_to_exitcode(status))
    """, timeout=60)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[-1] == "parent True 0", result.stdout
    assert lines[0].startswith("child refused: ") and "fork" in lines[0], result.stdout


def test_an_exception_in_the_evaluating_callable_leaves_the_run_usable():
    calls = []

    def failing_once(genomes):
        calls.append(len(genomes))
        if len(calls) == 2:
            raise KeyError("simulator crashed")
        return point_robot(genomes)

    search = algorithms.NoveltySearch(POINT, seed=6, budget=600)
    with pytest.raises(KeyError):
        search.run(failing_once)
    search.run(failing_once)
    reference = algorithms.NoveltySearch(POINT, seed=6, budget=600).run(point_robot)
    assert np.array_equal(search.archives["novelty"].genomes, reference.archives["novelty"].genomes)


def test_ctrl_c_interrupts_and_the_run_goes_on_unchanged():
    result = run_python("""
        import os, signal, threading, numpy as np, serene
        from serene import algorithms
        problem = serene.Problem(genome_size=4, bd_bounds=[(-1, 1), (-1, 1)], reward_areas=0)
        def evaluate(g):
            return serene.Evaluations(np.tanh(g[:, :2]), np.zeros(len(g)), np.full(len(g), -1))
        reference = algorithms.NoveltySearch(problem, seed=9, budget=4000, pop_size=200).run(evaluate)
        search = algorithms.NoveltySearch(problem, seed=9, budget=4000, pop_size=200)
        # Ctrl-C raises only while armed, and disarms as it raises: a press that
        # lands outside search.run (in the loop, in threading's own locks) is
        # ignored instead of escaping the try or leaving a lock held.
        armed = [False]
        def on_ctrl_c(signum, frame):
            if armed[0]:
                armed[0] = False
                raise KeyboardInterrupt
        signal.signal(signal.SIGINT, on_ctrl_c)
        def press_ctrl_c():
            for _ in range(20):
                threading.Event().wait(0.003)
                os.kill(os.getpid(), signal.SIGINT)
        presser = threading.Thread(target=press_ctrl_c)
        interrupts = 0
        presser.start()
        while presser.is_alive():
            try:
                armed[0] = True
                search.run(evaluate)
                armed[0] = False
            except KeyboardInterrupt:
                interrupts += 1
        presser.join()
        search.run(evaluate)
        same = np.array_equal(search.archives["novelty"].genomes, reference.archives["novelty"].genomes)
        print(interrupts, same)
    """)
    assert result.returncode == 0, result.stderr
    interrupts, same = result.stdout.split()
    assert int(interrupts) > 0 and same == "True"
