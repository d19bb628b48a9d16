"""Stubs of serene._core, the package's compiled core (python/src/module.cpp).

Made by scripts/settings_reference.py from the settings' entries; a test checks
that it is current. The keyword settings of each algorithm and task are the
TypedDicts below (the shared ones are in every algorithm's)."""
from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, TypedDict

import numpy as np

default_budget: int
default_metrics_every: int
default_seed: int
max_threads: int


def task_names() -> List[str]: ...
def algorithm_names() -> List[str]: ...
def settings_reference() -> Dict[str, Any]: ...


class Task:
    def __init__(self, name: str, threads: int, episode_steps: int, seed: int, math: str,
                 settings: Dict[str, Any]) -> None: ...
    @property
    def problem(self) -> Tuple[int, List[Tuple[float, float]], int]: ...
    @property
    def state_columns(self) -> List[str]: ...
    @property
    def settings_json(self) -> str: ...
    def evaluate(self, genomes: np.ndarray, threads: int) -> Dict[str, np.ndarray]: ...


class Run:
    def __init__(self, algorithm: str, genome_size: int, bd_bounds: Sequence[Tuple[float, float]],
                 reward_areas: int, seed: int, budget: int, metrics_every: int,
                 settings: Dict[str, Any]) -> None: ...
    def ask(self) -> Optional[np.ndarray]: ...
    def tell(self, bd: np.ndarray, reward: np.ndarray, area: np.ndarray) -> None: ...
    @property
    def done(self) -> bool: ...
    @property
    def evaluations(self) -> int: ...
    @property
    def budget(self) -> int: ...
    @property
    def problem(self) -> Tuple[int, List[Tuple[float, float]], int]: ...
    @property
    def settings_json(self) -> str: ...
    def archives(self) -> Dict[str, Dict[str, np.ndarray]]: ...
    def metrics(self) -> Dict[str, Any]: ...
    def metrics_csv(self) -> str: ...
    def tables_csv(self) -> Dict[str, str]: ...
    def summary(self) -> Dict[str, float]: ...



class NsSettings(TypedDict, total=False):
    """Keyword settings of --algo ns."""
    pop_size: int
    """Population size M (RND: genomes per generation) (>= 1; default 100; the paper's M)"""
    offspring_per_parent: int
    """Offspring per parent m (>= 1; default 2; the paper's m)"""
    sigma: float
    """Gaussian mutation sigma (the released code: 0.05, the paper's appendix: 0.5) (> 0; default 0.05; the paper's σ)"""
    archive_additions: int
    """Policies added to the novelty archive per generation N_Q (>= 0; default 5; the paper's N_Q)"""
    novelty_k: int
    """Nearest neighbours k of the novelty (>= 1; default 15; the paper's k)"""


class RndSettings(TypedDict, total=False):
    """Keyword settings of --algo rnd."""
    pop_size: int
    """Population size M (RND: genomes per generation) (>= 1; default 100; the paper's M)"""
    offspring_per_parent: int
    """Offspring per parent m (>= 1; default 2; the paper's m)"""
    sigma: float
    """Gaussian mutation sigma (the released code: 0.05, the paper's appendix: 0.5) (> 0; default 0.05; the paper's σ)"""
    archive_additions: int
    """Policies added to the novelty archive per generation N_Q (>= 0; default 5; the paper's N_Q)"""
    novelty_k: int
    """Nearest neighbours k of the novelty (>= 1; default 15; the paper's k)"""


class SereneSettings(TypedDict, total=False):
    """Keyword settings of --algo serene."""
    pop_size: int
    """Population size M (RND: genomes per generation) (>= 1; default 100; the paper's M)"""
    offspring_per_parent: int
    """Offspring per parent m (>= 1; default 2; the paper's m)"""
    sigma: float
    """Gaussian mutation sigma (the released code: 0.05, the paper's appendix: 0.5) (> 0; default 0.05; the paper's σ)"""
    archive_additions: int
    """Policies added to the novelty archive per generation N_Q (>= 0; default 5; the paper's N_Q)"""
    novelty_k: int
    """Nearest neighbours k of the novelty (>= 1; default 15; the paper's k)"""
    chunk_size: int
    """SERENE: evaluations K of one exploration or exploitation phase (a third of it goes to the bootstrap) (>= 3; default 1000; the paper's K)"""
    emitter_pop_size: int
    """SERENE: emitter population M_E (>= 1; default 6; the paper's M_E)"""
    bootstrap_generations: int
    """SERENE: generations lambda of an emitter's bootstrap, the initial population included (>= 2; default 6; the paper's λ)"""
    stagnation_window: int
    """SERENE: generations B of an emitter's stagnation window; 0: 120 + 20 n / M_E (n: genome size); otherwise at least 40 (config.json records the window resolved) (>= 0; default 0; the paper's B)"""
    novelty_exclusion: Literal['identity', 'nearest']
    """SERENE: novelty of a point outside the reference set; identity: all its neighbours count (docs/spec.md §3), nearest: the nearest one is dropped (the released code) (default identity)"""
    emitter_sigma_at: Literal['discovery', 'bootstrap']
    """SERENE: the NS generation an emitter's sigma_i is measured against; discovery: the one that found its ancestor (the paper's formula, the released code), bootstrap: NS's when it is bootstrapped (default discovery)"""
    emitter_sigma_scale: Literal['per-gene', 'distance']
    """SERENE: the std. dev. of an emitter's mutations; per-gene: sigma_i for each gene (the paper's formula, the released code), distance: sigma_i / sqrt(n), so that a child's expected distance from its parent is sigma_i (default per-gene)"""
    bootstrap_rule: Literal['paper', 'released']
    """SERENE: bootstraps of a chunk; paper: while less than K/3 is spent on them, released: while more than K/3 of the chunk is left (default paper)"""
    improvement_baseline: Literal['phase', 'birth']
    """SERENE: what an emitter's improvement is measured from; phase: its generation when the exploitation phase began (the paper), birth: its first lambda/2 generations (the released code) (default phase)"""
    parallel_emitters: int
    """SERENE: emitters N running side by side, their children evaluated as one batch of up to N x m M_E (not the paper's schedule, which is N = 1; for many cores) (>= 1; default 1; the paper's N)"""


class Nsga2Settings(TypedDict, total=False):
    """Keyword settings of --algo nsga2."""
    pop_size: int
    """Population size M (RND: genomes per generation) (>= 1; default 100; the paper's M)"""
    offspring_per_parent: int
    """Offspring per parent m (>= 1; default 2; the paper's m)"""
    sigma: float
    """Gaussian mutation sigma (the released code: 0.05, the paper's appendix: 0.5) (> 0; default 0.05; the paper's σ)"""
    archive_additions: int
    """Policies added to the novelty archive per generation N_Q (>= 0; default 5; the paper's N_Q)"""
    novelty_k: int
    """Nearest neighbours k of the novelty (>= 1; default 15; the paper's k)"""


class MeSettings(TypedDict, total=False):
    """Keyword settings of --algo me."""
    pop_size: int
    """Population size M (RND: genomes per generation) (>= 1; default 100; the paper's M)"""
    offspring_per_parent: int
    """Offspring per parent m (>= 1; default 2; the paper's m)"""
    sigma: float
    """Gaussian mutation sigma (the released code: 0.05, the paper's appendix: 0.5) (> 0; default 0.05; the paper's σ)"""
    archive_additions: int
    """Policies added to the novelty archive per generation N_Q (>= 0; default 5; the paper's N_Q)"""
    novelty_k: int
    """Nearest neighbours k of the novelty (>= 1; default 15; the paper's k)"""
    me_initial: int
    """ME and CMA-ME: random N(0, 1) genomes that seed the grid (>= 1; default 100)"""
    me_batch: int
    """ME: children per batch, each a --sigma mutation of a uniformly drawn elite (>= 1; default 100)"""
    grid: Literal['regular', 'cvt']
    """ME and CMA-ME: the archive's cells; regular: the same number along every axis (--cells), cvt: a centroidal Voronoi tessellation (--centroids), the same for every seed (default regular)"""
    cells: int
    """ME and CMA-ME, --grid regular: cells per axis; 0: from the BD's dimensions (50 in 2-D) (0..16777216; default 0)"""
    centroids: int
    """ME and CMA-ME, --grid cvt: cells (centroids) (1..20000; default 2500)"""


class CmameSettings(TypedDict, total=False):
    """Keyword settings of --algo cmame."""
    pop_size: int
    """Population size M (RND: genomes per generation) (>= 1; default 100; the paper's M)"""
    offspring_per_parent: int
    """Offspring per parent m (>= 1; default 2; the paper's m)"""
    sigma: float
    """Gaussian mutation sigma (the released code: 0.05, the paper's appendix: 0.5) (> 0; default 0.05; the paper's σ)"""
    archive_additions: int
    """Policies added to the novelty archive per generation N_Q (>= 0; default 5; the paper's N_Q)"""
    novelty_k: int
    """Nearest neighbours k of the novelty (>= 1; default 15; the paper's k)"""
    me_initial: int
    """ME and CMA-ME: random N(0, 1) genomes that seed the grid (>= 1; default 100)"""
    cmame_emitters: int
    """CMA-ME: optimizing emitters (>= 1; default 15)"""
    cmame_population: int
    """CMA-ME: population lambda of each emitter's CMA-ES (>= 2; default 37; the paper's λ)"""
    cmame_sigma0: float
    """CMA-ME: CMA-ES step size at each emitter (re)start (> 0; default 0.5; the paper's σ0)"""
    cmame_ranking: Literal['fontaine', 'released', 'entered-first']
    """CMA-ME: how an emitter ranks its samples and restarts; fontaine: by reward, on CMA-ES's stops (the paper's optimizing emitter), released: by reward, when none would be stored, entered-first: samples that entered the grid first (default fontaine)"""
    grid: Literal['regular', 'cvt']
    """ME and CMA-ME: the archive's cells; regular: the same number along every axis (--cells), cvt: a centroidal Voronoi tessellation (--centroids), the same for every seed (default regular)"""
    cells: int
    """ME and CMA-ME, --grid regular: cells per axis; 0: from the BD's dimensions (50 in 2-D) (0..16777216; default 0)"""
    centroids: int
    """ME and CMA-ME, --grid cvt: cells (centroids) (1..20000; default 2500)"""


class RedarmSettings(TypedDict, total=False):
    """Keyword settings of the task redarm."""
    reward_mode: Literal['final', 'stop']
    """final: reward from the end effector at the episode's end (the paper); stop: only arms stopped by an illegal move are rewarded (the released code) (default final)"""
    task_file: str
    """The reward areas from a JSON file (docs/task_files.md) (default the task's own)"""


class HardmazeSettings(TypedDict, total=False):
    """Keyword settings of the task hardmaze."""
    map: str
    """Maze bitmap (binary PBM, P4), covering the 600 x 600 world (a task file's map replaces it) (default the shipped maze)"""
    task_file: str
    """The maze, world size, start pose, lasers and reward areas from a JSON file (docs/task_files.md) (default the task's own)"""


class CurlingSettings(TypedDict, total=False):
    """Keyword settings of the task curling."""
    backend: Literal['soa', 'box2d']
    """Physics: soa (hand-written, fast) or box2d (Box2D 2.4.1, the original setup) (default soa)"""
    task_file: str
    """The reward areas from a JSON file (docs/task_files.md) (default the task's own)"""


class AntmazeSettings(TypedDict, total=False):
    """Keyword settings of the task antmaze."""
    backend: Literal['soa', 'mujoco']
    """Physics: mujoco (MuJoCo 2.2.2, the reference) or soa (the project's own, faster; docs/tasks/antmaze.md) (default mujoco)"""
    model: str
    """MJCF model of the ant in the maze (default the shipped model)"""
    reset_noise: Literal['on', 'off']
    """on: every episode starts from qpos0 + U(-0.1, 0.1), velocity N(0, 0.1^2), drawn once from --seed (the original); off: from qpos0 at rest (default on)"""
