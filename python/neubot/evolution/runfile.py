"""Run files: a whole experiment (genome, task, settings, GA) in one TOML file, one run per seed.

One schema for every kind of run (examples/runs/ holds the thesis's)::

    name = "set1"                 # default: the file's stem
    description = "..."           # free text
    seeds = [1, 2, 3]             # one run per seed (each in its folder OUT/seedN)
    generations = 1000            # in all, for each run (GA runs)
    evaluations = 20000           # in all, for each run (MAP-Elites runs)
    fitness = 1                   # a Table 10.1 number, or "package.module:function"

    [genome]                      # the kind, then its options; a list gives one value per seed
    kind = "tree"                 # "tree" (ch. 11), "cpg" (ch. 10), "sine" (ch. 8), "oscillator" (ch. 9)
    init_modules = [5, 5, 3]      # tree: nb.TreeGenome's options and nb.TreeOperators' (flat)
    # structure = "snake"         # cpg, sine: the predefined robot (nb.structures.STRUCTURES)

    [task]                        # nb.Task's fields (default: the genome's, e.g. settle 5 s for a tree)
    duration = 30.0
    settle = 5.0

    [settings]                    # nb.Settings fields to change (the task's physics)

    [ga]
    population = 100              # N (Table 11.2)
    children = 50                 # C
    selection = "roulette"        # "tournament" (the default), "roulette" (ch. 11.2), "scaled_roulette"
                                  # (GAlib's linear scaling first, as the thesis ran it), "rank"
    tournament = 2
    executor = "threads"          # "threads" (C++ episodes, GIL released), "processes" or "dask"
    workers = 2                   # threads, processes or local Dask workers
    scheduler = ""                # dask: a scheduler address; empty: a LocalCluster of `workers` workers

    [learning]                    # optional: lifetime learning, nb.Learning's fields (docs/learning.md)
    budget = 25                   # CMA-ES trials (simulations) per body
    mode = "lamarckian"           # or "baldwinian"

    [map_elites]                  # present: a MAP-Elites run instead of the GA (neubot.evolution.map_elites),
    descriptors = ["modules", "straightness"]   # whose [ga] takes only executor, workers and scheduler
    bins = [15, 10]               # default: each descriptor's; ranges = [[0.5, 15.5], [0, 1]] likewise
    batch = 50
    initial = 100
    forbid = ["modules == 4 and rotating >= 2"]  # robots kept out of the archive
    qd_offset = 0.0

Every value is checked when the file is read (before any store is made); errors name the file, the table
and the key.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from neubot._types import is_int
from neubot.brains import oscillators
from neubot.evolution.genome import CpgRobotGenome, Genome, SineRobotGenome, TreeGenome
from neubot.evolution.learning import Learning
from neubot.evolution.references import resolve
from neubot.evolution.selection import SELECTIONS
from neubot.model import structures
from neubot.model.settings import Settings
from neubot.sim import fitness as fitness_functions
from neubot.sim.episode_spec import check_shape
from neubot.sim.task import Task

KINDS = ("tree", "cpg", "sine", "oscillator")
EXECUTORS = ("threads", "processes", "dask")
GA_DEFAULTS: dict[str, Any] = {
    "population": 100,
    "children": 50,
    "selection": "tournament",
    "tournament": 2,
    "executor": "threads",
    "workers": 2,
    "scheduler": "",
}
TOP_KEYS = {
    "name",
    "description",
    "seeds",
    "generations",
    "evaluations",
    "fitness",
    "genome",
    "task",
    "settings",
    "ga",
    "learning",
    "map_elites",
}
GA_ONLY = ("population", "children", "selection", "tournament")  # [ga] keys a MAP-Elites run has no use for
LIST_OPTIONS = {"drive_range"}  # genome options whose value is a list: per seed only as a list of lists


@dataclass
class Run:
    """One run of a run file (one seed): what `neubot evolve` needs to start it, and to check a stored
    run against. genome: {"kind": ..., options}; task, settings: the [task] and [settings] tables;
    learning: the [learning] table (None: the run does not learn)."""

    name: str
    seed: int
    generations: int = 1000
    fitness: int | str | None = None  # None: the kind's default (Table 10.1 no. 1; ch. 9's for oscillators)
    genome: dict = field(default_factory=lambda: {"kind": "tree"})
    task: dict = field(default_factory=dict)
    settings: dict = field(default_factory=dict)
    population: int = GA_DEFAULTS["population"]
    children: int = GA_DEFAULTS["children"]
    selection: str = GA_DEFAULTS["selection"]
    tournament: int = GA_DEFAULTS["tournament"]
    executor: str = GA_DEFAULTS["executor"]
    workers: int = GA_DEFAULTS["workers"]
    scheduler: str = GA_DEFAULTS["scheduler"]
    learning: dict | None = None
    evaluations: int = 20_000  # MAP-Elites runs: evaluations in all
    map_elites: dict = field(default_factory=dict)  # the [map_elites] table: empty for a GA run

    @property
    def kind(self) -> str:
        return self.genome.get("kind", "tree")

    @property
    def label(self) -> dict:
        """What identifies the run in its store (generations, executor and workers may change)."""
        d = self.to_dict()
        for k in ("generations", "evaluations", "executor", "workers", "scheduler"):
            d.pop(k, None)
        return d

    def to_dict(self) -> dict:
        """As a store keeps it (its run_config); `learning` only for a run that learns, `map_elites` and
        `evaluations` only for a MAP-Elites run, so that the descriptions of other runs stay as they were."""
        d = asdict(self)
        if d["learning"] is None:
            del d["learning"]
        if not d["map_elites"]:
            del d["map_elites"], d["evaluations"]
        return d

    def make_learning(self) -> Learning | None:
        return None if self.learning is None else Learning.from_dict(self.learning)

    def make_genome(self) -> Genome:
        options = {k: v for k, v in self.genome.items() if k != "kind"}
        if self.kind == "tree":
            return TreeGenome.from_config(options)
        if self.kind == "oscillator":
            return oscillators.genome(**options)
        name = options.pop("structure", None)
        if name not in structures.STRUCTURES:
            raise ValueError(f"structure must be one of {sorted(structures.STRUCTURES)}, got {name!r}")
        robot = structures.STRUCTURES[name]()
        if self.kind == "cpg":
            options.setdefault("max_range", structures.MAX_RANGE[name])
            return CpgRobotGenome(robot, **options)
        return SineRobotGenome(robot, **options)

    def make_task(self, genome: Genome) -> Task | None:
        base = genome.default_task()
        if base is None:
            if self.task or self.settings:
                raise ValueError(f"a {self.kind} genome is not a robot: it takes no [task] or [settings]")
            return None
        try:
            settings = Settings(**self.settings)
        except (TypeError, ValueError) as e:
            raise ValueError(f"[settings] {e}") from None
        try:
            return base.replace(settings=settings, **self.task)
        except (TypeError, ValueError) as e:
            raise ValueError(f"[task] {e}") from None

    def fitness_function(self):
        spec = self.fitness
        if spec is None:
            return oscillators.fitness if self.kind == "oscillator" else fitness_functions.generic
        if is_int(spec):
            if self.kind == "oscillator":
                raise ValueError("an oscillator run's fitness reads a network: give 'package.module:function'")
            if spec not in fitness_functions.TABLE_10_1:
                raise ValueError(f"fitness {spec}: Table 10.1 has the functions 1 to 5")
            return fitness_functions.TABLE_10_1[spec]
        return resolve(spec, "fitness")


def _read(path: Path) -> dict:
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as e:
        raise OSError(f"{path}: cannot read the run file ({e.strerror})") from e
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise ValueError(f"{path}: not a TOML file ({e})") from None


def _table(path: Path, cfg: dict, key: str) -> dict:
    table = cfg.get(key, {})
    if not isinstance(table, dict):
        raise ValueError(f"{path}: [{key}] must be a table")
    return dict(table)


def _per_seed(path: Path, genome: dict, seeds: list) -> list[dict]:
    """The [genome] options of each seed: a list gives one value per seed (a list of lists for LIST_OPTIONS)."""
    out: list[dict] = [{} for _ in seeds]
    for k, v in genome.items():
        per_seed = isinstance(v, list) and (k not in LIST_OPTIONS or all(isinstance(x, list) for x in v))
        if per_seed and len(v) != len(seeds):
            raise ValueError(f"{path}: [genome] {k} has {len(v)} values for {len(seeds)} seeds")
        for i in range(len(seeds)):
            out[i][k] = v[i] if per_seed else v
    return out


def load_runs(path, seed: int | None = None) -> list[Run]:
    """The runs of a run file, one per seed, each checked (see the module's docs). seed: only that run;
    a seed the file does not list runs with the values of the file's first seed."""
    path = Path(path)
    cfg = _read(path)
    unknown = sorted(set(cfg) - TOP_KEYS)
    if unknown:
        raise ValueError(f"{path}: unknown key {unknown[0]!r}; known: {', '.join(sorted(TOP_KEYS))}")
    seeds = cfg.get("seeds", [1])
    if not (isinstance(seeds, list) and seeds and all(is_int(s) for s in seeds)):
        raise ValueError(f"{path}: seeds must be a non-empty list of integers, got {seeds!r}")
    if len(set(seeds)) != len(seeds):
        raise ValueError(f"{path}: seeds must differ (each names a run's folder), got {seeds}")
    genome, task, settings, ga = (_table(path, cfg, k) for k in ("genome", "task", "settings", "ga"))
    learning = _table(path, cfg, "learning") if "learning" in cfg else None
    map_elites = _table(path, cfg, "map_elites")
    if "map_elites" in cfg and not map_elites:
        raise ValueError(f"{path}: [map_elites] is empty: give at least its descriptors")
    if map_elites and learning is not None:  # MAP-Elites evaluates each body once, as it is
        raise ValueError(f"{path}: [learning] has no use in a MAP-Elites run: a run file takes one or the other")
    useless = sorted(set(ga) & set(GA_ONLY)) if map_elites else []
    if useless:
        raise ValueError(f"{path}: [ga] {useless[0]!r} has no use in a MAP-Elites run ([map_elites] batch, initial)")
    genome.setdefault("kind", "tree")
    if genome["kind"] not in KINDS:
        raise ValueError(f"{path}: [genome] kind must be one of {KINDS}, got {genome['kind']!r}")
    for key, table, known in (
        ("task", task, {f.name for f in dataclasses.fields(Task)} - {"settings", "trials"}),
        ("settings", settings, {f.name for f in dataclasses.fields(Settings)}),
        ("ga", ga, set(GA_DEFAULTS)),
    ):
        strangers = sorted(set(table) - known)
        if strangers:
            raise ValueError(f"{path}: [{key}] {strangers[0]!r} is not known here; known: {', '.join(sorted(known))}")
    options = _per_seed(path, genome, seeds)
    chosen = list(range(len(seeds)))
    if seed is not None:
        if not is_int(seed):
            raise ValueError(f"seed must be an integer, got {seed!r}")
        chosen = [seeds.index(seed)] if seed in seeds else [0]
        seeds = [seed if i == chosen[0] else s for i, s in enumerate(seeds)]
    runs = []
    for i in chosen:
        run = Run(
            name=str(cfg.get("name", path.stem)),
            seed=seeds[i],
            genome=options[i],
            task=task,
            settings=settings,
            learning=learning,
            **{k: cfg[k] for k in ("generations", "evaluations", "fitness") if k in cfg},
            **ga,
            map_elites=map_elites,
        )
        try:
            check_run(run)
        except (TypeError, ValueError) as e:
            raise ValueError(f"{path}: seed {run.seed}: {e}") from None
        runs.append(run)
    return runs


def check_run(run: Run) -> None:
    """Raise ValueError for anything that would fail later: every value is checked before a store is made."""
    for k in ("generations", "evaluations", "population", "children", "workers", "tournament"):
        v = getattr(run, k)
        lo = 0 if k in ("generations", "evaluations") else 1
        if not (is_int(v) and v >= lo):
            table = "" if k in ("generations", "evaluations") else "[ga] "
            raise ValueError(f"{table}{k} must be a whole number >= {lo}, got {v!r}")
    if run.children > run.population * 100:
        raise ValueError(f"[ga] children ({run.children}) is more than 100 times the population")
    if run.selection not in SELECTIONS:
        raise ValueError(f"[ga] selection must be one of {SELECTIONS}, got {run.selection!r}")
    if run.executor not in EXECUTORS:
        raise ValueError(f"[ga] executor must be one of {EXECUTORS}, got {run.executor!r}")
    if not isinstance(run.scheduler, str):
        raise ValueError(f"[ga] scheduler must be a string, got {run.scheduler!r}")
    run.fitness_function()
    try:
        run.make_learning()
    except (TypeError, ValueError) as e:
        raise ValueError(f"[learning] {e}") from None
    try:
        genome = run.make_genome()
    except TypeError as e:  # an unknown option
        raise ValueError(f"[genome] {e}") from None
    except ValueError as e:
        raise ValueError(f"[genome] {e}") from None
    task = run.make_task(genome)  # its errors name the table
    if run.map_elites:
        check_map_elites(run.map_elites, task)
    if task is not None and task.settings.shape:
        check_shape(task.settings.shape)
    if task is not None:
        steps = (task.settle + task.duration) / task.settings.dt
        if not math.isfinite(steps) or (task.settle + task.duration) / task.sample_every > 1e6:
            raise ValueError("[task] more than 10^6 samples an episode: raise sample_every")


def check_map_elites(table: dict, task) -> None:
    """A [map_elites] table's errors, naming the key (neubot.evolution.map_elites.Options)."""
    from neubot.evolution.map_elites import Options

    known = {f.name for f in dataclasses.fields(Options)}
    strangers = sorted(set(table) - known)
    if strangers:
        raise ValueError(f"[map_elites] {strangers[0]!r} is not known here; known: {', '.join(sorted(known))}")
    if task is None:
        raise ValueError("[map_elites] needs a genome of robots: its descriptors read robots")
    try:
        Options(**table)
    except (TypeError, ValueError) as e:
        raise ValueError(f"[map_elites] {e}") from None
