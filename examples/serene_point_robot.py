"""SERENE on a task written in a few lines of NumPy: a point robot with two goal areas.

    PYTHONPATH=build/python /usr/bin/python3 examples/serene_point_robot.py

SERENE_EXAMPLE_BUDGET sets the evaluations (default 20000; CI runs it small).
"""
import os

import numpy as np

import serene

GOALS, RADIUS = np.array([[0.9, 0.9], [-0.9, 0.7]]), 0.1


def point_robot(genomes):
    """The robot ends where its two first genes say; a goal rewards being near its centre."""
    end = np.clip(genomes[:, :2], -1.0, 1.0)
    distance = np.linalg.norm(end[:, None, :] - GOALS[None, :, :], axis=2)  # [n, goals]
    area = distance.argmin(axis=1)
    near = distance.min(axis=1)
    inside = near < RADIUS
    return serene.Evaluations(bd=end, reward=np.where(inside, 1.0 - near / RADIUS, 0.0), area=np.where(inside, area, -1))


budget = int(os.environ.get("SERENE_EXAMPLE_BUDGET", 20000))
problem = serene.Problem(genome_size=6, bd_bounds=[(-1.0, 1.0), (-1.0, 1.0)], reward_areas=len(GOALS))
search = serene.algorithms.Serene(problem, seed=1, budget=budget, chunk_size=min(2000, budget // 4))
search.run(point_robot)

metrics = search.metrics
print("coverage %.3f; best reward per goal %s; evaluations per phase %s"
      % (metrics["coverage"], np.round(metrics["max_reward"], 3).tolist(), metrics["evals_phase"]))
print("novelty archive: %d policies, reward archive: %d"
      % (len(search.archives["novelty"]), len(search.archives["reward"])))
