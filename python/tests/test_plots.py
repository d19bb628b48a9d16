"""serene.plots: what each figure draws, read back from its matplotlib Axes."""
import os

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from serene import plots  # noqa: E402
from serene.results import Run  # noqa: E402


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def drawn_grid(ax):
    """The heatmap's cells as [x, y] (imshow holds them as rows of y), NaN where empty."""
    return np.ma.filled(ax.images[0].get_array().astype(float), np.nan).T


def test_heatmap_holds_the_best_reward_or_the_count_of_each_cell():
    archive = {"bd_x": np.array([0.05, 0.06, 0.95]), "bd_y": np.array([0.05, 0.04, 0.5]),
               "reward": np.array([0.2, 0.7, 0.0])}
    grid = drawn_grid(plots.archive_heatmap(archive, bounds=[(0, 1), (0, 1)], cells=10))
    assert grid.shape == (10, 10)
    assert grid[0, 0] == 0.7 and grid[9, 5] == 0.0
    assert np.isnan(grid).sum() == 98, "cells without a policy are empty, not zero"
    counts = drawn_grid(plots.archive_heatmap(archive, bounds=[(0, 1), (0, 1)], cells=10, value="occupancy"))
    assert counts[0, 0] == 2 and counts[9, 5] == 1


def test_heatmap_grid_is_the_metrics_grid_and_bins_as_the_engine():
    assert [plots.grid_cells_per_axis(d) for d in (1, 2, 3, 8, 11, 12)] == [2500, 50, 13, 2, 2, 2]
    # An algorithm's archive (attributes), bounds from the problem; the upper edge is the last cell.
    archive = type("Archive", (), {"bd": np.array([[1.0, -1.0]]), "reward": np.array([0.5])})()
    problem = type("Problem", (), {"bd_bounds": ((-1.0, 1.0), (-1.0, 1.0))})()
    assert drawn_grid(plots.archive_heatmap(archive, bounds=problem))[49, 0] == 0.5


def test_heatmap_of_three_dimensions_collapses_or_slices_the_third():
    bd = np.array([[0.1, 0.1, 0.1], [0.1, 0.1, 0.9], [0.9, 0.9, 0.9]])
    archive = {"bd0": bd[:, 0], "bd1": bd[:, 1], "bd2": bd[:, 2], "reward": np.array([0.3, 0.6, 0.1])}
    collapsed = drawn_grid(plots.archive_heatmap(archive, bounds=[(0, 1)] * 3, cells=2))
    assert collapsed[0, 0] == 0.6 and collapsed[1, 1] == 0.1
    low = drawn_grid(plots.archive_heatmap(archive, bounds=[(0, 1)] * 3, cells=2, at=[0, 0, 0.2]))
    assert low[0, 0] == 0.3 and np.isnan(low[1, 1])
    side = drawn_grid(plots.archive_heatmap(archive, bounds=[(0, 1)] * 3, cells=2, dims=(0, 2), at=[0, 0.05, 0]))
    assert side[0, 0] == 0.3 and side[0, 1] == 0.6 and np.isnan(side[1, 1]), "BD 1 near 0: the third point is out"


@pytest.mark.parametrize("arguments, reason", [
    ({"value": "mean"}, "value must be 'reward' or 'occupancy'"),
    ({"dims": (0, 0)}, "dims must be two different BD dimensions"),
    ({"bounds": [(0, 1)]}, "bounds must be 2 \\(lower, upper\\) pairs"),
    ({"at": [0.5]}, "at must be a BD point of 2 values"),
])
def test_heatmap_refuses_what_it_cannot_draw(arguments, reason):
    archive = {"bd_x": np.array([0.5]), "bd_y": np.array([0.5]), "reward": np.array([1.0])}
    with pytest.raises(ValueError, match=reason):
        plots.archive_heatmap(archive, **arguments)
    with pytest.raises(ValueError, match="BDs of 2 or more dimensions"):
        plots.archive_heatmap({"bd0": np.array([0.5]), "reward": np.array([1.0])})


def test_coverage_curve_is_a_line_for_a_run_and_mean_with_band_for_runs():
    first = {"evaluations": np.array([100, 200]), "coverage": np.array([0.1, 0.3])}
    second = {"evaluations": np.array([100, 200, 300]), "coverage": np.array([0.3, 0.5, 0.6])}
    ax = plots.coverage_curve(first, label="one")
    assert ax.lines[0].get_ydata().tolist() == [0.1, 0.3] and not ax.collections
    ax = plots.coverage_curve([first, second])
    assert ax.lines[0].get_xdata().tolist() == [100, 200], "the shorter run cuts the curve"
    assert np.allclose(ax.lines[0].get_ydata(), [0.2, 0.4]) and len(ax.collections) == 1
    assert ax.get_ylim() == (0, 1)


def run_with_shares(exploration, areas):
    summary = {"evaluations": 100, "evals_exploration": exploration, "evals_per_area": areas}
    return Run("run", {"problem": {"reward_areas": len(areas)}}, summary, {}, {}, {}, [])


def test_budget_split_stacks_the_mean_shares_of_each_bar():
    ax = plots.budget_split({"serene": [run_with_shares(60, [30, 10]), run_with_shares(80, [10, 10])],
                             "given": [0.5, 0.25, 0.25]})
    heights = [[patch.get_height() for patch in container] for container in ax.containers]
    assert np.allclose(heights, [[0.7, 0.5], [0.2, 0.25], [0.1, 0.25]])
    assert [text.get_text() for text in ax.get_legend().get_texts()] == ["exploration", "area 0", "area 1"]


def maze_config(map_path, task_file=None):
    settings = {"map": map_path, "reward_areas": [[0.1, 0.1, 0.08]]}
    if task_file:
        settings["task_file"] = {"path": task_file, "task": {}}
    return {"problem": {"bd_lower": [0, 0], "bd_upper": [1, 1]}, "task_settings": settings}


def test_a_map_that_is_gone_is_an_error_but_the_shipped_maze_is_in_the_package(tmp_path):
    shipped = os.path.join(os.path.dirname(plots.__file__), "assets", "maze_hard.pbm")
    assert plots.task_map(maze_config("/elsewhere/tasks/hardmaze/assets/maze_hard.pbm")) == shipped
    with pytest.raises(FileNotFoundError, match="the map /gone/maze_hard.pbm of the task file my.json is not found"):
        plots.task_map(maze_config("/gone/maze_hard.pbm", task_file="my.json"))
    with pytest.raises(FileNotFoundError, match="the map /gone/mine.pbm of the run is not found"):
        plots.task_picture(maze_config("/gone/mine.pbm"))
    ax = plots.task_picture(maze_config(shipped))
    assert ax.images[0].get_array().shape == (200, 200) and ax.get_ylim() == (1, 0), "the maze's y points down"
