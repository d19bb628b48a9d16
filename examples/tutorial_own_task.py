# The code of docs/tutorial.md, "SERENE on your own task", block for block
# (python/tests/test_tutorial.py checks that they are the same).
# SERENE_EXAMPLE_BUDGET sets the evaluations (default 20000; CI runs it small).
import os

import numpy as np

import serene

WALL_X, DOOR = 0.0, (0.3, 0.7)                   # a wall at x = 0, with a door in 0.3 < y < 0.7
GOALS = np.array([[0.7, -0.7], [0.7, 0.7]])      # two reward areas behind the wall
RADIUS = 0.15


def corridor_robot(genomes):
    """A robot that starts at (-0.8, -0.8) and makes 6 steps, a pair of genes each;
    the wall stops a step that would cross it outside the door."""
    position = np.tile([-0.8, -0.8], (len(genomes), 1))
    for step in np.tanh(genomes.reshape(len(genomes), 6, 2)).transpose(1, 0, 2) * 0.5:
        target = np.clip(position + step, -1.0, 1.0)
        crossing = np.sign(position[:, 0] - WALL_X) != np.sign(target[:, 0] - WALL_X)
        t = (WALL_X - position[:, 0]) / np.where(crossing, target[:, 0] - position[:, 0], 1.0)
        y_at_wall = position[:, 1] + t * (target[:, 1] - position[:, 1])
        blocked = crossing & ~((DOOR[0] < y_at_wall) & (y_at_wall < DOOR[1]))
        position = np.where(blocked[:, None], position, target)
    distance = np.linalg.norm(position[:, None, :] - GOALS[None, :, :], axis=2)
    inside = distance.min(axis=1) < RADIUS
    return serene.Evaluations(bd=position,
                              reward=np.where(inside, 1.0 - distance.min(axis=1) / RADIUS, 0.0),
                              area=np.where(inside, distance.argmin(axis=1), -1))


problem = serene.Problem(genome_size=12, bd_bounds=[(-1.0, 1.0), (-1.0, 1.0)], reward_areas=len(GOALS))

budget = int(os.environ.get("SERENE_EXAMPLE_BUDGET", 20000))
search = serene.algorithms.Serene(problem, seed=1, budget=budget, chunk_size=min(2000, budget // 4))
search.run(corridor_robot)
print("coverage %.3f, best reward per area %s, evaluations per phase %s"
      % (search.metrics["coverage"], np.round(search.metrics["max_reward"], 3).tolist(),
         search.metrics["evals_phase"]))

baseline = serene.algorithms.NoveltySearch(problem, seed=1, budget=budget).run(corridor_robot)
print("novelty search: coverage %.3f, best reward per area %s"
      % (baseline.metrics["coverage"], np.round(baseline.metrics["max_reward"], 3).tolist()))

import matplotlib.pyplot as plt  # noqa: E402
from serene import plots  # noqa: E402

fig, axes = plt.subplots(1, 3, figsize=(15, 4), layout="constrained")
plots.archive_heatmap(search.archives["reward"], axes[0], bounds=problem).set_title("SERENE's reward archive")
plots.archive_heatmap(search.archives["novelty"], axes[1], bounds=problem, value="occupancy").set_title(
    "its novelty archive")
plots.coverage_curve(search.metrics_history(frames=False), axes[2], label="SERENE")
plots.coverage_curve(baseline.metrics_history(frames=False), axes[2], label="NS").legend()
fig.savefig(os.environ.get("SERENE_TUTORIAL_FIGURE", "corridor_robot.png"), dpi=100)
