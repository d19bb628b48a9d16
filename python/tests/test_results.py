"""serene.results.load_run: a run folder's tables as the binaries wrote them."""
import os
import re

import numpy as np
import pytest
from conftest import run_binary

from serene.results import load_run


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


def test_a_ragged_table_is_a_value_error_naming_its_file_and_line(tmp_path):
    folder = tmp_path / "run"
    run_binary("redarm", "--algo", "rnd", "--budget", 200, "--metrics-every", 100, "--out", folder, "--quiet")
    metrics = folder / "metrics.csv"
    metrics.write_text(metrics.read_text() + "300,0.5\n")
    with pytest.raises(ValueError, match=re.escape(str(metrics)) + ":4: "):
        load_run(str(folder), frames=False)
