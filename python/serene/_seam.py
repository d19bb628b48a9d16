"""The problem an algorithm runs on and the outcomes of a batch of genomes."""
from typing import Dict, Iterable, Mapping, Optional, Sequence, Tuple

import numpy as np

from serene._arguments import INT32_MAX, INT64_MAX, whole_number


class Problem:
    """What an algorithm may know of its task: never which task it is.

    ``genome_size`` genes per genome; ``bd_bounds`` one ``(lower, upper)`` pair per
    dimension of the behaviour descriptor (BD); ``reward_areas`` the number of
    areas a policy can be rewarded in (an outcome's ``area`` is one of them or -1).
    The algorithms accept 2-D BDs only for now (ValueError otherwise).
    """

    def __init__(self, genome_size: int, bd_bounds: Iterable[Tuple[float, float]], reward_areas: int = 0):
        self.genome_size = whole_number("genome_size", genome_size, 1, INT64_MAX)
        self.bd_bounds: Tuple[Tuple[float, float], ...] = tuple((float(lo), float(hi)) for lo, hi in bd_bounds)
        self.reward_areas = whole_number("reward_areas", reward_areas, 0, INT32_MAX)

    @property
    def bd_dims(self) -> int:
        """Dimensions d of the BD."""
        return len(self.bd_bounds)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Problem) and (self.genome_size, self.bd_bounds, self.reward_areas) == (
            other.genome_size, other.bd_bounds, other.reward_areas)

    def __repr__(self) -> str:
        return "Problem(genome_size=%d, bd_bounds=%r, reward_areas=%d)" % (
            self.genome_size, list(self.bd_bounds), self.reward_areas)


def recorded_problem(config: Mapping) -> Problem:
    """The problem a config.json records: its "problem" (genome_size, bd_lower, bd_upper, reward_areas)."""
    stored = config["problem"]
    return Problem(stored["genome_size"], zip(stored["bd_lower"], stored["bd_upper"]), stored["reward_areas"])


class Evaluations:
    """Outcomes of n genomes, row for row.

    ``bd``: float64[n, d]; ``reward``: float64[n]; ``area``: int64[n], the reward
    area each final point is in, -1 for none. A task adds its extra columns
    (``extra``, also readable as attributes, e.g. the arm's ``stop_step``).
    ``tell()`` checks shapes, dtypes and finiteness (ValueError).
    """

    def __init__(self, bd: Sequence, reward: Sequence, area: Sequence,
                 extra: Optional[Mapping[str, np.ndarray]] = None):
        self.bd = np.asarray(bd)
        self.reward = np.asarray(reward)
        self.area = np.asarray(area)
        self.extra: Dict[str, np.ndarray] = dict(extra or {})

    def __len__(self) -> int:
        return len(self.reward)

    def __getattr__(self, name: str) -> np.ndarray:
        extra = self.__dict__.get("extra", {})
        if name in extra:
            return extra[name]
        raise AttributeError(name)

    def __repr__(self) -> str:
        return "Evaluations(n=%d, bd_dims=%d, extra=%s)" % (
            len(self), self.bd.shape[1] if self.bd.ndim == 2 else 0, sorted(self.extra))
