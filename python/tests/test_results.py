"""serene.results.load_run: a run folder's tables as the binaries wrote them."""

import gzip
import os
import shutil

import numpy as np
import pytest
from conftest import run_binary

import serene
from serene.results import load_run, records_csv


def test_load_run_reads_every_table_of_a_serene_run(tmp_path):
    folder = tmp_path / "run"
    run_binary("redarm", "--algo", "serene", "--budget", 900, "--seed", 2, "--chunk-size", 300,
               "--metrics-every", 300, "--out", folder, "--quiet")
    run = load_run(str(folder), frames=False)
    assert run.config["algorithm"] == "serene" and run.summary["seed"] == 2
    assert sorted(run.archives) == ["novelty", "reward"] and sorted(run.tables) == ["emitters"]
    assert run.metrics["evaluations"].tolist() == [300, 600, 900]
    assert run.metrics["coverage"].dtype == np.float64 and run.metrics["evals_area_0"].dtype == np.int64
    novelty = run.archives["novelty"]
    assert len(novelty["bd_x"]) == run.summary["archives"]["novelty_archive"]["size"]
    text_row = (folder / "novelty_archive.csv").read_text().splitlines()[1].split(",")
    assert novelty["g0"][0] == float(text_row[0]) and novelty["evaluation"][0] == int(text_row[-1])

    os.remove(folder / "summary.json")
    assert load_run(str(folder), frames=False).summary is None, "an unfinished run has no summary"


def test_load_run_refuses_a_folder_that_is_no_run(tmp_path):
    with pytest.raises(FileNotFoundError, match="not a run folder"):
        load_run(str(tmp_path))


def test_tables_are_dataframes_where_pandas_is_installed(tmp_path):
    pandas = pytest.importorskip("pandas")
    run_binary("redarm", "--algo", "rnd", "--budget", 200, "--out", tmp_path / "run", "--quiet")
    run = load_run(str(tmp_path / "run"))
    assert isinstance(run.metrics, pandas.DataFrame) and isinstance(run.archives["novelty"], pandas.DataFrame)


def test_a_run_record_reads_as_its_run(tmp_path):
    """A run record (scripts/run_records.py: metrics.csv.gz, reward_records.csv, no archives)
    gives the metrics and reward records of the run it was made from."""
    folder, record = tmp_path / "run", tmp_path / "record"
    run_binary("hardmaze", "--algo", "me", "--budget", 1500, "--metrics-every", 500, "--out", folder, "--quiet")
    run = load_run(str(folder), frames=False, genes=False)
    assert "g0" not in run.archives["elites"] and "bd_x" in run.archives["elites"]
    assert run.records and [r["evaluation"] for r in run.records] == sorted(r["evaluation"] for r in run.records)
    record.mkdir()
    for name in ("config.json", "summary.json"):
        shutil.copyfile(folder / name, record / name)
    (record / "metrics.csv.gz").write_bytes(gzip.compress((folder / "metrics.csv").read_bytes()))
    (record / "reward_records.csv").write_text(records_csv(run.records))
    kept = load_run(str(record), frames=False)
    assert kept.archives == {} and kept.tables == {} and kept.records == run.records
    assert kept.metrics["coverage"].tolist() == run.metrics["coverage"].tolist()
    assert kept.problem == serene.Problem(63, [(0.0, 1.0), (0.0, 1.0)], 2) and kept.label == "hardmaze me (seed 1)"


def test_a_table_with_a_row_of_another_length_is_one_error_naming_its_line(tmp_path):
    folder = tmp_path / "run"
    run_binary("redarm", "--algo", "rnd", "--budget", 200, "--out", folder, "--quiet")
    with open(folder / "metrics.csv", "a") as metrics:
        metrics.write("1,2\n")
    lines = (folder / "metrics.csv").read_text().count("\n")
    with pytest.raises(ValueError, match="metrics.csv, line %d: 2 cells where the header has" % lines):
        load_run(str(folder))
