"""A pyribs-style ask/tell loop: CMA-ME on the HardMaze.

    PYTHONPATH=build/python /usr/bin/python3 examples/cma_me_hardmaze.py

SERENE_EXAMPLE_BUDGET sets the evaluations (default 50000; CI runs it small).
"""
import os

import numpy as np

import serene

budget = int(os.environ.get("SERENE_EXAMPLE_BUDGET", 50000))
maze = serene.tasks.HardMaze()
scheduler = serene.algorithms.CmaMe(maze.problem, seed=1, budget=budget, cmame_emitters=5)

generation = 0
while True:
    solutions = scheduler.ask()  # float64[n, 33]: the controllers' weights
    if solutions is None:
        break
    results = maze.evaluate(solutions)  # bd[n, 2]: where the robot ends, reward, area
    scheduler.tell(results)
    generation += 1
    if generation % 50 == 0:
        metrics = scheduler.metrics
        print("%6d evaluations: coverage %.3f, best reward %.3f"
              % (metrics["evaluations"], metrics["coverage"], max(metrics["max_reward"])))

elites = scheduler.archives["elites"]
best = int(np.argmax(elites.reward))
print("%d elites; the best ends at (%.3f, %.3f) with reward %.3f (area %d)"
      % (len(elites), elites.bd[best, 0], elites.bd[best, 1], elites.reward[best], elites.area[best]))
