"""matplotlib pieces shared by plot_runs.py and plot_campaign.py: the task's
picture under an archive scatter, the scatter itself, and saving figures."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from serene_results import column  # noqa: E402

# The maze that ships with the project, for run folders whose map path is gone.
SHIPPED_MAZE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tasks", "hardmaze", "assets",
                            "maze_hard.pbm")


def read_pbm(path):
    """A P4 bitmap as a list of rows of 0/1 (1 = wall)."""
    with open(path, "rb") as f:
        data = f.read()
    tokens, pos = [], 2
    while len(tokens) < 2:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while data[end:end + 1].isdigit():
            end += 1
        tokens.append(int(data[pos:end]))
        pos = end
    width, height = tokens
    row_bytes = (width + 7) // 8
    raster = data[pos + 1:]
    return [[(raster[y * row_bytes + x // 8] >> (7 - x % 8)) & 1 for x in range(width)] for y in range(height)]


def draw_task(ax, config):
    """The task's picture in BD units: maze bitmap, walls, reward circles; sets the limits.

    The maze's y axis points down, as in its image.
    """
    lower, upper = config["problem"]["bd_lower"], config["problem"]["bd_upper"]
    settings = config.get("task_settings", {})
    x_limits, y_limits = [lower[0], upper[0]], [lower[1], upper[1]]
    if "map" in settings:
        path = settings["map"] if os.path.exists(settings["map"]) else SHIPPED_MAZE
        ax.imshow(read_pbm(path), cmap="Greys", extent=(lower[0], upper[0], upper[1], lower[1]))
    for x_min, y_min, x_max, y_max in settings.get("walls", []):
        ax.add_patch(plt.Rectangle((x_min, y_min), x_max - x_min, y_max - y_min, color="0.4"))
        x_limits = [min(x_limits[0], x_min), max(x_limits[1], x_max)]
        y_limits = [min(y_limits[0], y_min), max(y_limits[1], y_max)]
    for x, y, radius in settings.get("reward_areas", []):
        ax.add_patch(plt.Circle((x, y), radius, fill=False, color="tab:red"))
    ax.set_xlim(*x_limits)
    ax.set_ylim(*(reversed(y_limits) if "map" in settings else y_limits))
    ax.set_aspect("equal")


def scatter_archives(ax, run):
    """Each final archive's BDs, unrewarded and rewarded apart (SERENE: novelty and reward archive)."""
    for name, rows in run["archives"].items():
        plain = [r for r in rows if float(r["reward"]) <= 0]
        rewarded = [r for r in rows if float(r["reward"]) > 0]
        short = name[: -len("_archive")] if name.endswith("_archive") else name
        if plain:
            ax.scatter(column(plain, "bd_x"), column(plain, "bd_y"), s=3, label="%s, no reward (%d)" % (short, len(plain)))
        if rewarded:
            ax.scatter(column(rewarded, "bd_x"), column(rewarded, "bd_y"), s=5,
                       label="%s, rewarded (%d)" % (short, len(rewarded)))


def legend(ax, **options):
    """A legend, unless nothing was drawn (an empty archive)."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(**options)


def save(fig, out, name, formats=("png",)):
    """Saves the figure as out/name.<format> for each format; returns the paths."""
    fig.tight_layout()
    paths = []
    for extension in formats:
        path = os.path.join(out, "%s.%s" % (name, extension))
        fig.savefig(path, dpi=120)
        paths.append(path)
    plt.close(fig)
    return paths
