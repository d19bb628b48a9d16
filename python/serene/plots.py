"""Figures of runs and archives with matplotlib; each function draws on ``ax`` (a new
figure's if None) and returns it.

- ``archive_heatmap(archive)``: the best reward (or the number of policies) per grid cell,
  for 2-D BDs, and projections or slices of N-D ones;
- ``coverage_curve(runs)``, ``metric_curve(runs, column)``: a metrics column against
  evaluations, one run's line or several runs' mean ± std;
- ``budget_split(bars)``: stacked bars of the shares of the budget, per algorithm;
- ``task_picture(config)``, ``archive_scatter(archives)``: the task's maze, walls and reward
  areas, and archives' BDs over it.

An archive is an algorithm's (``algorithm.archives["novelty"]``) or a run folder's
(``serene.results.load_run(folder).archives["novelty"]``); runs are ``Run`` objects or
metrics tables (``algorithm.metrics_history()``).
"""
import os
import re
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import MaxNLocator

from serene._assets import SHIPPED_MAZE, asset_path
from serene._pbm import read_pbm
from serene.results import Run, budget_shares

# The metrics' grid (engine/bd_grid.hpp): the most cells per axis that keep d axes within
# 50 x 50 cells, at least 2.
GRID_CELLS = 50 * 50
BD_COLUMN = re.compile(r"bd(\d+)$")


def grid_cells_per_axis(bd_dims: int) -> int:
    cells = 2
    while (cells + 1) ** bd_dims <= GRID_CELLS:
        cells += 1
    return cells


def _axes(ax: Optional[Any]) -> Any:
    return ax if ax is not None else plt.subplots()[1]


def _column(table: Any, name: str) -> np.ndarray:
    return np.asarray(getattr(table, name) if hasattr(table, name) else table[name])


def archive_bds(archive: Any) -> np.ndarray:
    """An archive's BDs as float64[n, d]: its ``bd``, or a run folder's columns bd_x, bd_y
    (2-D) or bd0, bd1, ... (docs/cli.md)."""
    if hasattr(archive, "bd"):
        return np.asarray(archive.bd, dtype=float)
    if "bd_x" in archive:
        return np.column_stack([_column(archive, "bd_x"), _column(archive, "bd_y")]).astype(float)
    numbered = sorted((int(m.group(1)), name) for name in archive for m in [BD_COLUMN.match(name)] if m)
    if not numbered:
        raise ValueError("the archive has no BD columns (bd_x, bd_y or bd0, bd1, ...)")
    return np.column_stack([_column(archive, name) for _, name in numbered]).astype(float)


def _bounds(bounds: Any, bds: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Lower and upper BD bounds from a Problem, anything with one (a task, an algorithm, a
    Run), (lower, upper) pairs, or None: the BDs' own extent."""
    if bounds is None:
        lower, upper = bds.min(axis=0), bds.max(axis=0)
        return lower, np.where(upper > lower, upper, lower + 1.0)
    bounds = getattr(bounds, "problem", bounds)
    pairs = np.asarray(getattr(bounds, "bd_bounds", bounds), dtype=float)
    if pairs.shape != (bds.shape[1], 2):
        raise ValueError("bounds must be %d (lower, upper) pairs, one per BD dimension (got shape %s)"
                         % (bds.shape[1], pairs.shape))
    return pairs[:, 0], pairs[:, 1]


def archive_heatmap(archive: Any, ax: Optional[Any] = None, *, bounds: Any = None, cells: Optional[int] = None,
                    value: str = "reward", dims: Tuple[int, int] = (0, 1), at: Optional[Sequence[float]] = None,
                    cmap: str = "viridis") -> Any:
    """The archive on a grid of BD dimensions ``dims``: per cell the best reward
    (``value="reward"``) or the number of policies (``"occupancy"``); empty cells blank.

    ``bounds``: the grid's BD bounds (a Problem, a task, an algorithm, a Run or (lower,
    upper) pairs; default the BDs' extent). ``cells`` per axis: default the metrics' grid
    (50 x 50 for d = 2, 13 per axis for d = 3, docs/choices.md). For d > 2 the other
    dimensions are collapsed (best over them), or with ``at`` (a BD point) cut: only the
    cells that hold ``at`` along the other dimensions are drawn.
    """
    if value not in ("reward", "occupancy"):
        raise ValueError("value must be 'reward' or 'occupancy' (got %r)" % (value,))
    bds = archive_bds(archive)
    if bds.ndim != 2 or bds.shape[1] < 2:
        raise ValueError("archive_heatmap needs BDs of 2 or more dimensions (got shape %s)" % (bds.shape,))
    dims_count = bds.shape[1]
    x, y = dims
    if not (0 <= x < dims_count and 0 <= y < dims_count and x != y):
        raise ValueError("dims must be two different BD dimensions in 0..%d (got %r)" % (dims_count - 1, dims))
    lower, upper = _bounds(bounds, bds)
    cells = cells or grid_cells_per_axis(dims_count)

    def cell_of(points: np.ndarray) -> np.ndarray:  # as engine/bd_grid.cpp bins a BD
        return np.clip(np.floor((points - lower) / (upper - lower) * cells), 0, cells - 1).astype(int)

    index = cell_of(bds)
    kept = np.ones(len(bds), dtype=bool)
    if at is not None:
        point = np.asarray(at, dtype=float)
        if point.shape != (dims_count,):
            raise ValueError("at must be a BD point of %d values (got shape %s)" % (dims_count, point.shape))
        others = [d for d in range(dims_count) if d not in dims]
        kept = np.all(index[:, others] == cell_of(point)[others], axis=1)
    where = (index[kept, x], index[kept, y])
    if value == "reward":
        grid = np.full((cells, cells), np.nan)
        np.fmax.at(grid, where, _column(archive, "reward").astype(float)[kept])
    else:
        grid = np.zeros((cells, cells))
        np.add.at(grid, where, 1)
        grid[grid == 0] = np.nan
    ax = _axes(ax)
    image = ax.imshow(np.ma.masked_invalid(grid.T), origin="lower", cmap=cmap, aspect="auto", interpolation="nearest",
                      extent=(lower[x], upper[x], lower[y], upper[y]))
    if value == "reward":
        ax.figure.colorbar(image, ax=ax, label="best reward")
    else:
        ax.figure.colorbar(image, ax=ax, label="policies in the cell", ticks=MaxNLocator(integer=True))
    ax.set_xlabel("BD %d" % x)
    ax.set_ylabel("BD %d" % y)
    return ax


def _metrics_of(run: Any) -> Any:
    return run.metrics if isinstance(run, Run) else run


def metric_curve(runs: Any, column: Union[str, Callable[[Any], Sequence[float]]], ax: Optional[Any] = None, *,
                 label: Optional[str] = None, color: Any = None) -> Any:
    """A metrics column (or ``column(run)``: a value per metrics row) against evaluations:
    a line for one run, the mean with a ± one standard deviation band for a list of runs
    (their rows line up: the same budget and metrics_every; a shorter run cuts them all)."""
    runs = list(runs) if isinstance(runs, (list, tuple)) else [runs]
    if not runs:
        raise ValueError("metric_curve needs at least one run")
    values = [np.asarray(column(run) if callable(column) else _column(_metrics_of(run), column), dtype=float)
              for run in runs]
    length = min(len(v) for v in values)
    evaluations = _column(_metrics_of(runs[0]), "evaluations")[:length]
    curves = np.array([v[:length] for v in values])
    mean = curves.mean(axis=0)
    if label is None and len(runs) == 1 and isinstance(runs[0], Run):
        label = runs[0].label
    ax = _axes(ax)
    line, = ax.plot(evaluations, mean, color=color, label=label, marker="o" if length == 1 else None)
    if len(runs) > 1:
        std = curves.std(axis=0, ddof=1)
        ax.fill_between(evaluations, mean - std, mean + std, color=line.get_color(), alpha=0.2, linewidth=0)
    ax.set_xlabel("evaluations")
    ax.grid(alpha=0.3)
    return ax


def coverage_curve(runs: Any, ax: Optional[Any] = None, *, column: str = "coverage", label: Optional[str] = None,
                   color: Any = None) -> Any:
    """Coverage against evaluations (metric_curve); ``column="coverage_exploration"`` for
    the exploration evaluations only (the paper's reading)."""
    ax = metric_curve(runs, column, ax, label=label, color=color)
    ax.set_ylim(0, 1)
    ax.set_ylabel("coverage")
    return ax


def _mean_shares(bar: Any) -> List[float]:
    if isinstance(bar, Run):
        bar = [bar]
    if bar and isinstance(bar[0], Run):
        return list(np.mean([budget_shares(run) for run in bar], axis=0))
    return list(bar)


def budget_split(bars: Dict[str, Any], ax: Optional[Any] = None) -> Any:
    """A stacked bar per label: the shares of the budget spent unrewarded (exploration),
    then rewarded in each area. A bar is a Run or a list of Runs (the mean of their
    serene.results.budget_shares) or its shares [exploration, area 0, area 1, ...]."""
    labels = list(bars)
    shares = [_mean_shares(bars[label]) for label in labels]
    parts = max(len(s) for s in shares)
    ax = _axes(ax)
    bottoms = np.zeros(len(labels))
    for p in range(parts):
        heights = np.array([s[p] if p < len(s) else 0.0 for s in shares])
        ax.bar(labels, heights, bottom=bottoms, label="exploration" if p == 0 else "area %d" % (p - 1),
               color="0.75" if p == 0 else plt.get_cmap("Set1")(p - 1))
        bottoms += heights
    ax.set_ylim(0, 1)
    ax.set_ylabel("share of the evaluations")
    ax.legend(fontsize=8, loc="lower right")
    return ax


def task_map(config: Dict[str, Any]) -> Optional[str]:
    """The maze bitmap of a run's config.json, None for a task without one. A map that is not
    where the run found it is a FileNotFoundError, but for the shipped maze (no task file),
    which the package holds: a run's figure never shows other walls than the run's."""
    settings = config.get("task_settings", {})
    if "map" not in settings:
        return None
    path = settings["map"]
    if os.path.exists(path):
        return path
    if "task_file" not in settings and os.path.basename(path) == SHIPPED_MAZE:
        return asset_path(SHIPPED_MAZE)
    source = "task file %s" % settings["task_file"]["path"] if "task_file" in settings else "run"
    raise FileNotFoundError("the map %s of the %s is not found" % (path, source))


def task_picture(config: Dict[str, Any], ax: Optional[Any] = None) -> Any:
    """The task's picture in BD units: maze bitmap, walls, reward circles; sets the limits.
    The maze's y axis points down, as in its image."""
    ax = _axes(ax)
    lower, upper = config["problem"]["bd_lower"], config["problem"]["bd_upper"]
    settings = config.get("task_settings", {})
    x_limits, y_limits = [lower[0], upper[0]], [lower[1], upper[1]]
    path = task_map(config)
    if path:
        ax.imshow(read_pbm(path), cmap="Greys", extent=(lower[0], upper[0], upper[1], lower[1]))
    for x_min, y_min, x_max, y_max in settings.get("walls", []):
        ax.add_patch(plt.Rectangle((x_min, y_min), x_max - x_min, y_max - y_min, color="0.4"))
        x_limits = [min(x_limits[0], x_min), max(x_limits[1], x_max)]
        y_limits = [min(y_limits[0], y_min), max(y_limits[1], y_max)]
    for x, y, radius in settings.get("reward_areas", []):
        ax.add_patch(plt.Circle((x, y), radius, fill=False, color="tab:red"))
    ax.set_xlim(*x_limits)
    ax.set_ylim(*(reversed(y_limits) if path else y_limits))
    ax.set_aspect("equal")
    return ax


def archive_scatter(archives: Dict[str, Any], ax: Optional[Any] = None) -> Any:
    """Each archive's first two BD dimensions, unrewarded and rewarded apart (SERENE:
    novelty and reward archive); a legend unless nothing was drawn."""
    ax = _axes(ax)
    for name, archive in archives.items():
        bds, rewarded = archive_bds(archive), _column(archive, "reward") > 0
        for chosen, size, kind in ((~rewarded, 3, "no reward"), (rewarded, 5, "rewarded")):
            if chosen.any():
                ax.scatter(bds[chosen, 0], bds[chosen, 1], s=size, label="%s, %s (%d)" % (name, kind, chosen.sum()))
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, loc="upper right")
    return ax


def save_figure(fig: Any, folder: str, name: str, formats: Sequence[str] = ("png",)) -> List[str]:
    """Saves the figure as folder/name.<format> for each format, closes it; returns the paths."""
    fig.tight_layout()
    paths = []
    for extension in formats:
        path = os.path.join(folder, "%s.%s" % (name, extension))
        fig.savefig(path, dpi=120)
        paths.append(path)
    plt.close(fig)
    return paths


__all__ = ["archive_heatmap", "coverage_curve", "metric_curve", "budget_split", "task_picture", "archive_scatter",
           "archive_bds", "task_map", "save_figure", "grid_cells_per_axis"]
