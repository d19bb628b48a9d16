"""A run's numbers as the claims read them, in both readings where the paper's text and the
released analysis (the authors' code that drew the paper's figures) differ.

- Budget split: the paper's text counts an evaluation under the area that rewarded it, or
  as exploration if none did (docs/spec.md §5); the released analysis books SERENE's NS
  phase to exploration and each of its bootstrap and emitter evaluations to its ancestor's
  area, whatever the reward, and the baselines by reward.
- Reward over time: the paper's text reads the returned archives as they stood after a
  number of evaluations (metrics.csv); the released analysis reads the final archives,
  restricted to the policies evaluated by then (the run's reward records). They differ where
  an archive drops policies: ME's and CMA-ME's grid replaces an elite by a better one.
"""
import math

import serene_checkout  # noqa: F401 (before serene: the checkout's package)
from serene.results import budget_shares, released_budget_shares, released_first_reaching, released_max_reward

PAPER = "paper's text"
RELEASED = "released analysis"
READINGS = (PAPER, RELEASED)
# "Almost the maximum reward" (the maximum is 1): the level whose first crossing
# dates when an area is exploited.
THRESHOLD = 0.9
# The evaluation count at which "in under 10^5 evaluations" and the pace of the
# reward are read.
EARLY = 100000


def areas(run):
    return run.reward_areas


def value_at(run, name, evaluations):
    """Metrics column `name` at the last row at or before `evaluations`."""
    values = [value for done, value in zip(run.metrics["evaluations"], run.metrics[name]) if done <= evaluations]
    return float(values[-1]) if values else 0.0


def first_reaching(run, area, level=THRESHOLD):
    """The first metrics row whose archive max reward in `area` is >= level; inf if none."""
    for done, reward in zip(run.metrics["evaluations"], run.metrics["max_reward_archive_area_%d" % area]):
        if reward >= level:
            return float(done)
    return math.inf


def reward_at(run, area, evaluations, reading):
    """The max reward in `area` after `evaluations` evaluations."""
    if reading == PAPER:
        return value_at(run, "max_reward_archive_area_%d" % area, evaluations)
    return released_max_reward(run, area, evaluations)


def reaching(run, area, reading):
    """The evaluations after which the max reward in `area` is at least THRESHOLD; inf if never
    (a run that never gets there then ranks after every run that does)."""
    return first_reaching(run, area) if reading == PAPER else released_first_reaching(run, area, THRESHOLD)


def shares(run, reading):
    """The run's budget shares: unrewarded (exploration), then each area's."""
    return (budget_shares if reading == PAPER else released_budget_shares)(run)


def exploitation_by_area(run, reading):
    """Each area's part of the exploitation budget (the non-exploration shares, renormalised);
    None for a run that exploited nothing."""
    parts = shares(run, reading)[1:]
    total = sum(parts)
    return [p / total for p in parts] if total > 0 else None
