"""The data files the project ships (the maze bitmap, the ant models), inside the package:
serene/assets/ links to them in a checkout and holds copies in a build tree and an
installed package, so that a task finds them from any folder."""
import os

ASSETS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "assets")
SHIPPED_MAZE = "maze_hard.pbm"
SHIPPED_ANT_MODEL = "ant_maze.xml"


def asset_path(name: str) -> str:
    return os.path.join(ASSETS, name)
