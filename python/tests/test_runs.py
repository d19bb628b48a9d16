"""Runs you keep and watch: save and load, pickling, serene.run's run folder,
progress lines and callbacks (docs/python.md, "Runs you keep")."""
import json
import os
import pickle
import re
import shutil

import numpy as np
import pytest
from conftest import flags_of, run_binary
from test_algorithms import POINT, point_robot

import serene
from serene import algorithms

# Runs that cross several batches, phases and emitters by half their budget.
KEPT_RUNS = [
    (algorithms.Serene, {"chunk_size": 300, "emitter_pop_size": 5}),
    (algorithms.NoveltySearch, {"pop_size": 20}),
    (algorithms.MapElites, {"me_initial": 100, "me_batch": 40}),
    (algorithms.CmaMe, {"cmame_emitters": 2, "cmame_population": 12}),
    (algorithms.Nsga2, {"pop_size": 20}),
    (algorithms.RandomSearch, {"pop_size": 30}),
]


def files_of(folder):
    return {name: (folder / name).read_bytes() for name in sorted(os.listdir(folder))}


def same_run(actual, expected):
    """Two runs' archives, metrics rows and tables, bit for bit."""
    assert actual.evaluations == expected.evaluations and actual.done == expected.done
    assert sorted(actual.archives) == sorted(expected.archives)
    for name, archive in expected.archives.items():
        for column in ("genomes", "bd", "reward", "area", "evaluation"):
            assert np.array_equal(getattr(actual.archives[name], column), getattr(archive, column)), (name, column)
    assert actual._run.metrics_csv() == expected._run.metrics_csv()
    assert actual._run.tables_csv() == expected._run.tables_csv()


@pytest.mark.parametrize("algorithm_class, settings", KEPT_RUNS)
def test_saved_at_half_budget_loaded_and_finished_is_the_uninterrupted_run(tmp_path, algorithm_class, settings):
    whole = algorithm_class(POINT, seed=3, budget=2400, metrics_every=100, **settings).run(point_robot)
    cut = algorithm_class(POINT, seed=3, budget=2400, metrics_every=100, **settings)
    cut.run(point_robot, budget=1200)
    asked = cut.ask()  # a batch asked but not told is not part of the saved run: it is asked again
    cut.save(tmp_path / "half")
    assert {"config.json", "metrics.csv", "checkpoint.bin"} <= set(os.listdir(tmp_path / "half"))
    assert "summary.json" not in os.listdir(tmp_path / "half")
    loaded = serene.load(tmp_path / "half")
    assert type(loaded) is algorithm_class and loaded.evaluations == cut.evaluations and not loaded.done
    assert np.array_equal(loaded.ask(), asked)
    same_run(loaded.run(point_robot), whole)
    loaded.save(tmp_path / "end")
    whole.save(tmp_path / "whole")
    assert files_of(tmp_path / "end") == files_of(tmp_path / "whole")
    same_run(serene.load(tmp_path / "end"), whole)


def test_a_pickled_run_continues_identically():
    whole = algorithms.Serene(POINT, seed=5, budget=3000, chunk_size=300).run(point_robot)
    search = algorithms.Serene(POINT, seed=5, budget=3000, chunk_size=300)
    for _ in range(7):
        search.tell(point_robot(search.ask()))
    copy = pickle.loads(pickle.dumps(search))
    assert copy.evaluations == search.evaluations and copy.settings == search.settings
    same_run(copy.run(point_robot), whole)
    same_run(search.run(point_robot), whole)
    assert pickle.loads(pickle.dumps(whole)).done
    fresh = pickle.loads(pickle.dumps(algorithms.NoveltySearch(POINT, seed=2, budget=500)))
    same_run(fresh.run(point_robot), algorithms.NoveltySearch(POINT, seed=2, budget=500).run(point_robot))


def test_serene_run_writes_the_binarys_run_folder(tmp_path):
    settings = {"chunk_size": 300, "emitter_pop_size": 5, "pop_size": 20}
    run_binary("redarm", "--algo", "serene", "--budget", 1500, "--seed", 4, "--metrics-every", 100, "--threads", 1,
               "--out", tmp_path / "cli", "--quiet", *flags_of(settings))
    arm = serene.tasks.RedundantArm(threads=1)
    search = serene.run(arm, algorithms.Serene(arm, seed=4, budget=1500, metrics_every=100, **settings),
                        out=tmp_path / "python")
    assert search.done
    cli, python = files_of(tmp_path / "cli"), files_of(tmp_path / "python")
    assert sorted(python) == sorted(list(cli) + ["checkpoint.bin"])
    for name in cli:
        if name.endswith(".csv"):
            assert python[name] == cli[name], name
    cli_config, python_config = json.loads(cli["config.json"]), json.loads(python["config.json"])
    for field in ("task", "algorithm", "budget", "seed", "metrics_every", "algorithm_settings", "problem",
                  "task_settings", "version"):
        assert python_config[field] == cli_config[field], field
    cli_summary, python_summary = json.loads(cli["summary.json"]), json.loads(python["summary.json"])
    for timing in ("wall_seconds", "evaluation_seconds", "evaluations_per_second"):
        del cli_summary[timing]
    assert python_summary == cli_summary
    kept = serene.results.load_run(str(tmp_path / "python"), frames=False)
    assert kept.label == "redarm serene (seed 4)" and kept.summary["evaluations"] == 1500


def test_save_refuses_a_folder_in_use_and_load_a_run_that_is_not_its_folders(tmp_path):
    search = algorithms.NoveltySearch(POINT, seed=1, budget=600)
    search.run(point_robot, budget=200)
    (tmp_path / "taken").mkdir()
    (tmp_path / "taken" / "notes.txt").write_text("mine")
    with pytest.raises(FileExistsError, match="overwrite=True"):
        search.save(tmp_path / "taken")
    search.save(tmp_path / "run")
    search.run(point_robot, budget=200)
    search.save(tmp_path / "run", overwrite=True)
    assert serene.load(tmp_path / "run").evaluations == search.evaluations

    config = json.loads((tmp_path / "run" / "config.json").read_text())
    config["seed"] = 7
    (tmp_path / "run" / "config.json").write_text(json.dumps(config))
    with pytest.raises(ValueError, match=re.escape("config.json disagrees with the checkpoint: seed (checkpoint: 1, config.json: 7)")):
        serene.load(tmp_path / "run")
    run_binary("redarm", "--algo", "ns", "--budget", 200, "--out", tmp_path / "cli", "--quiet")
    with pytest.raises(FileNotFoundError, match="cli holds no saved run \\(no checkpoint.bin; a task binary writes "
                       "it only with --checkpoint-every\\)"):
        serene.load(tmp_path / "cli")
    with pytest.raises(FileNotFoundError, match="taken holds no saved run \\(no config.json\\)"):
        serene.load(tmp_path / "taken")


def test_a_callback_sees_the_metrics_after_every_batch():
    seen, sizes = [], []
    search = algorithms.NoveltySearch(POINT, seed=1, budget=1000, pop_size=20)

    def evaluate(genomes):
        sizes.append(len(genomes))
        return point_robot(genomes)

    search.run(evaluate, callback=seen.append)
    assert len(seen) == len(sizes) > 5
    assert [metrics["evaluations"] for metrics in seen] == list(np.cumsum(sizes))
    assert seen[-1]["evaluations"] == 1000 and seen[-1]["coverage"] == search.metrics["coverage"]


def test_progress_writes_the_binarys_line_to_stderr(capsys):
    algorithms.NoveltySearch(POINT, seed=1, budget=1000, pop_size=20).run(point_robot, progress=1e-6)
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) > 5
    for line in lines:
        assert re.match(r"NoveltySearch: \d+/1000 evaluations \(.*\), .* evals/s, ETA .* s, coverage 0\.\d+, "
                        r"best reward per area \d\.\d+ \d\.\d+$", line), line
    assert lines[-1].startswith("NoveltySearch: 1000/1000 evaluations (100.0%)")
    algorithms.NoveltySearch(POINT, seed=1, budget=1000, pop_size=20).run(point_robot, progress=True)
    assert capsys.readouterr().err.count("\n") <= 2, "off a terminal, a line every 10 s and the last"
    with pytest.raises(ValueError, match="progress must be"):
        algorithms.NoveltySearch(POINT, seed=1, budget=100).run(point_robot, progress=-1)


def test_a_run_of_a_three_dimensional_bd_is_saved_and_loaded(tmp_path):
    problem = serene.Problem(genome_size=4, bd_bounds=[(-1.0, 1.0)] * 3, reward_areas=1)

    def cube(genomes):
        bd = np.clip(genomes[:, :3], -1.0, 1.0)
        inside = np.linalg.norm(bd - 0.5, axis=1) < 0.3
        return serene.Evaluations(bd, np.where(inside, 0.5, 0.0), np.where(inside, 0, -1))

    whole = algorithms.MapElites(problem, seed=2, budget=1000, me_initial=100).run(cube)
    cut = algorithms.MapElites(problem, seed=2, budget=1000, me_initial=100).run(cube, budget=500)
    cut.save(tmp_path / "run")
    same_run(serene.load(tmp_path / "run").run(cube), whole)


class Stop(Exception):
    pass


def stop_after(evaluations, told=None):
    """A callback that stops the run (as a kill would) once it has told that many
    evaluations; it appends each batch's evaluation count to ``told``."""
    def callback(metrics):
        if told is not None:
            told.append(metrics["evaluations"])
        if metrics["evaluations"] >= evaluations:
            raise Stop()
    return callback


def checkpoints_of(told, every):
    """The evaluation counts after the batches that reach a multiple of ``every``."""
    return [now for before, now in zip([0] + told, told) if now // every > before // every]


@pytest.mark.parametrize("algorithm_class, settings", KEPT_RUNS)
def test_a_run_stopped_after_a_checkpoint_loaded_and_finished_is_the_uninterrupted_run(
        tmp_path, algorithm_class, settings):
    whole, cut = tmp_path / "whole", tmp_path / "cut"
    serene.run(point_robot, algorithm_class(POINT, seed=3, budget=2400, metrics_every=100, **settings), out=whole)
    stopped, told = algorithm_class(POINT, seed=3, budget=2400, metrics_every=100, **settings), []
    with pytest.raises(Stop):
        serene.run(point_robot, stopped, out=cut, checkpoint_every=500, callback=stop_after(1200, told))
    # Checkpoints after the batches that reached 500 and 1000: the folder is the one of 1000.
    loaded = serene.load(cut)
    assert [loaded.evaluations] == checkpoints_of(told, 500)[1:] and not loaded.done
    assert loaded.evaluations <= stopped.evaluations == told[-1] < 1500
    assert "summary.json" not in os.listdir(cut)
    # Into its own folder without overwrite=True; checkpoints again on the way.
    serene.run(point_robot, loaded, out=cut, checkpoint_every=700)
    assert files_of(cut) == files_of(whole)
    # The stopped run itself goes on too (it is between batches), into the same folder.
    serene.run(point_robot, stopped, out=cut)
    assert files_of(cut) == files_of(whole)


def test_checkpoints_fall_after_the_batch_that_reaches_each_multiple(tmp_path):
    folder, seen = tmp_path / "run", []

    def watch(metrics):  # called after the batch's checkpoint, if it has one
        seen.append((metrics["evaluations"], serene.load(folder).evaluations if folder.exists() else None))

    serene.run(point_robot, algorithms.NoveltySearch(POINT, seed=1, budget=1000, pop_size=30), out=folder,
               checkpoint_every=250, callback=watch)
    told = [evaluations for evaluations, _ in seen]
    checkpoints = checkpoints_of(told, 250)
    # NS's batches: 30 genomes, then 60 a generation (pop_size x offspring_per_parent), the last cut to fit.
    assert checkpoints == [270, 510, 750, 1000]
    for evaluations, saved in seen:
        assert saved == max((at for at in checkpoints if at <= evaluations), default=None), evaluations


def test_serene_run_checks_its_folder_and_checkpoint_every_before_running(tmp_path):
    evaluated = []

    def counted(genomes):
        evaluated.append(len(genomes))
        return point_robot(genomes)

    def fresh():
        return algorithms.NoveltySearch(POINT, seed=1, budget=400)

    for wrong, message in ((0, "checkpoint_every must be in 1..9223372036854775807 (got 0)"),
                           (-5, "checkpoint_every must be in 1..9223372036854775807 (got -5)")):
        with pytest.raises(ValueError, match=re.escape(message)):
            serene.run(counted, fresh(), out=tmp_path / "a", checkpoint_every=wrong)
    with pytest.raises(ValueError, match="^checkpoint_every needs out, the folder the checkpoints are saved to$"):
        serene.run(counted, fresh(), checkpoint_every=100)
    with pytest.raises(TypeError, match="checkpoint_every must be a whole number"):
        serene.run(counted, fresh(), out=tmp_path / "a", checkpoint_every=2.5)
    serene.run(counted, algorithms.NoveltySearch(POINT, seed=2, budget=400), out=tmp_path / "other")
    evaluated.clear()
    with pytest.raises(FileExistsError, match="other is not empty \\(pass overwrite=True to replace its run\\)"):
        serene.run(counted, fresh(), out=tmp_path / "other")  # another seed: another run
    assert evaluated == [] and not os.path.exists(tmp_path / "a")
    serene.run(counted, fresh(), out=tmp_path / "other", overwrite=True, checkpoint_every=100)
    assert json.loads((tmp_path / "other" / "config.json").read_text())["seed"] == 1
    again = fresh().run(point_robot, budget=200)
    again.save(tmp_path / "other")  # the folder holds this run (at its end): no overwrite needed
    assert serene.load(tmp_path / "other").evaluations == again.evaluations < 400
    assert "summary.json" not in os.listdir(tmp_path / "other")


def cli_settings():
    return {"chunk_size": 300, "emitter_pop_size": 5, "pop_size": 20}


def cli_run(folder, *flags):
    run_binary("redarm", "--algo", "serene", "--budget", 1500, "--seed", 4, "--metrics-every", 100, "--threads", 1,
               "--episode-steps", 60, "--out", folder, "--quiet", *flags_of(cli_settings()), *flags)


def without_timing(summary_bytes):
    summary = json.loads(summary_bytes)
    for timing in ("wall_seconds", "evaluation_seconds", "evaluations_per_second"):
        summary.pop(timing, None)
    return summary


def test_a_task_binarys_run_loads_and_continues_in_python_as_in_the_binary(tmp_path):
    # The binary's run, checkpointed at the batch that reaches 1000 (and not at its end, 1500).
    cli_run(tmp_path / "cli", "--checkpoint-every", 1000)
    cli = files_of(tmp_path / "cli")
    config = json.loads(cli["config.json"])
    assert "keywords" not in config and config["checkpoint_every"] == 1000

    # What a run killed after that checkpoint leaves: config.json and checkpoint.bin.
    (tmp_path / "cut").mkdir()
    for name in ("config.json", "checkpoint.bin"):
        shutil.copy(tmp_path / "cli" / name, tmp_path / "cut" / name)
    loaded = serene.load(tmp_path / "cut")
    at = loaded.evaluations
    assert type(loaded) is algorithms.Serene and 1000 <= at < 1500 and not loaded.done
    arm = serene.load_task(tmp_path / "cut", threads=1)
    assert type(arm) is serene.tasks.RedundantArm and arm.settings == config["task_settings"]
    python = algorithms.Serene(arm, seed=4, budget=1500, metrics_every=100, **cli_settings())
    assert loaded.settings == python.settings
    assert len(arm.evaluate(loaded.ask()).reward) > 0  # the batch after the checkpoint, asked

    # Finished in Python into the folder it was loaded from (no overwrite=True): the
    # binary's files, its config.json kept, summary.json without the timing.
    serene.run(arm, loaded, out=tmp_path / "cut")
    finished = files_of(tmp_path / "cut")
    assert sorted(finished) == sorted(cli)
    for name in cli:
        if name.endswith(".csv") or name == "config.json":
            assert finished[name] == cli[name], name
    assert json.loads(finished["summary.json"]) == without_timing(cli["summary.json"])

    # A binary's finished folder loads at its last checkpoint; saved back, it is again unfinished.
    again = serene.load(tmp_path / "cli")
    assert again.evaluations == at
    again.save(tmp_path / "cli")
    assert "summary.json" not in os.listdir(tmp_path / "cli")

    # Half continued in Python, checkpointed there, then finished by the binary's --resume.
    shutil.rmtree(tmp_path / "cut")
    (tmp_path / "cut").mkdir()
    for name in ("config.json", "checkpoint.bin"):
        shutil.copy(tmp_path / "cli" / name, tmp_path / "cut" / name)
    told = []
    with pytest.raises(Stop):
        serene.run(arm, serene.load(tmp_path / "cut"), out=tmp_path / "cut", checkpoint_every=200,
                   callback=stop_after(1300, told))
    assert serene.load(tmp_path / "cut").evaluations == checkpoints_of([at] + told, 200)[-1] > at
    run_binary("redarm", "--resume", tmp_path / "cut", "--threads", 1, "--quiet")
    resumed = files_of(tmp_path / "cut")
    for name in cli:
        if name.endswith(".csv") or name == "config.json":
            assert resumed[name] == cli[name], name
    assert without_timing(resumed["summary.json"]) == without_timing(cli["summary.json"])


def test_a_finished_binary_run_checkpointed_at_its_end_loads_as_its_files(tmp_path):
    cli_run(tmp_path / "cli", "--checkpoint-every", 500)  # its last checkpoint is its end, 1500
    loaded = serene.load(tmp_path / "cli")
    assert loaded.done and loaded.evaluations == 1500
    run = serene.results.load_run(str(tmp_path / "cli"), frames=False)
    for name, archive in loaded.archives.items():
        for column in ("reward", "area", "evaluation"):
            assert np.array_equal(getattr(archive, column), run.archives[name][column]), (name, column)
    assert loaded._run.metrics_csv() == (tmp_path / "cli" / "metrics.csv").read_text()
    assert loaded._run.tables_csv()["emitters"] == (tmp_path / "cli" / "emitters.csv").read_text()
    assert loaded.summary == json.loads((tmp_path / "cli" / "summary.json").read_text())["algorithm_summary"]
    loaded.save(tmp_path / "python")
    cli, python = files_of(tmp_path / "cli"), files_of(tmp_path / "python")
    for name in cli:
        if name.endswith(".csv") or name == "config.json":
            assert python[name] == cli[name], name
    # Pickled, a binary's run keeps its config.json too.
    assert pickle.loads(pickle.dumps(loaded))._config() == json.loads(cli["config.json"])


@pytest.mark.parametrize("algorithm, flags", [
    ("ns", []), ("nsga2", []), ("rnd", []), ("me", ["--me-initial", 100, "--me-batch", 40]),
    ("cmame", ["--cmame-emitters", 2, "--cmame-population", 12, "--cmame-ranking", "released", "--cmame-sigma0", 0.3]),
    ("serene", ["--chunk-size", 300, "--stagnation-window", 50, "--emitter-sigma-scale", "distance",
                "--parallel-emitters", 2, "--sigma", 0.07]),
])
def test_every_algorithms_binary_run_loads_with_its_settings(tmp_path, algorithm, flags):
    run_binary("curling", "--algo", algorithm, "--budget", 600, "--seed", 2, "--threads", 1, "--checkpoint-every", 300,
               "--out", tmp_path / "cli", "--quiet", *flags)
    loaded = serene.load(tmp_path / "cli")
    assert loaded.name == algorithm and loaded.evaluations >= 300
    recorded = json.loads((tmp_path / "cli" / "config.json").read_text())
    assert json.loads(loaded._run.record)["algorithm_settings"] == recorded["algorithm_settings"]
    curling = serene.load_task(tmp_path / "cli", threads=1)
    assert curling.settings == recorded["task_settings"]
    loaded.run(curling).save(tmp_path / "python")
    for name in os.listdir(tmp_path / "cli"):
        if name.endswith(".csv"):
            assert (tmp_path / "python" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_load_task_refuses_what_is_not_the_runs_task(tmp_path):
    serene.run(point_robot, algorithms.NoveltySearch(POINT, seed=1, budget=200), out=tmp_path / "own")
    with pytest.raises(ValueError, match='own/config.json records no task of the project \\(task: "python"\\)'):
        serene.load_task(tmp_path / "own")
    cli_run(tmp_path / "cli", "--checkpoint-every", 1000)
    config = json.loads((tmp_path / "cli" / "config.json").read_text())
    config["task_settings"]["reward_areas"][0][2] = 0.5
    (tmp_path / "cli" / "config.json").write_text(json.dumps(config))
    with pytest.raises(ValueError, match="the task rebuilt from config.json differs from the run's: "
                                         "task_settings/reward_areas$"):
        serene.load_task(tmp_path / "cli")
