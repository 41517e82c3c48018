"""Co-evolution runs of thesis ch. 11 as configuration files: a set of runs in one TOML file, each run a
folder with its store (ga.sqlite) and its best robot, continued where it stopped when started again.

A run file (examples/runs/set1.toml is the thesis's first set)::

    name = "set1"                 # default: the file's stem
    generations = 1000            # in all, for each run
    population = 100              # N (Table 11.2)
    children = 50                 # C
    selection = "roulette"        # ch. 11.2; or "tournament", "rank"
    fitness = 1                   # a Table 10.1 number, or "package.module:function"
    seeds = [1, 2, 3]             # one run per seed ...
    executor = "threads"          # "threads" (C++ episodes, GIL released), "processes" or "dask"
    workers = 2                   # threads, processes or local Dask workers
    scheduler = ""                # dask: a scheduler address; empty: a LocalCluster of `workers` workers
    [genome]                      # neubot.TreeGenome's options; a list gives one value per run
    init_modules = [5, 5, 3]      # ... here INM 5, 5 and 3
    [settings]                    # neubot.Settings fields to change
"""

from __future__ import annotations

import contextlib
import csv
import importlib
import inspect
import io
import json
import math
import sqlite3
import time
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

import tomllib

from . import fitness as fitness_functions
from ._io import write_text_atomic
from ._types import is_int
from .experiments import resume_or_start, write_history
from .ga import GA, SELECTIONS
from .genome.tree import TreeGenome, shape
from .settings import Settings
from .store import RunStore, StoreError
from .trajectory import Trajectory

EXECUTORS = ("threads", "processes", "dask")
FILM_SAMPLE = 0.25  # [s] between the frames of the best robot's view and film (4x real time at 10 fps)


@dataclass
class Run:
    """One run of a set: what `neubot evolve` needs to start it, and to check a stored run against."""

    name: str
    seed: int
    generations: int = 1000
    population: int = 100
    children: int = 50
    selection: str = "roulette"
    tournament: int = 2
    fitness: int | str = 1
    executor: str = "threads"
    workers: int = 2
    scheduler: str = ""
    genome: dict = field(default_factory=dict)
    settings: dict = field(default_factory=dict)

    @property
    def label(self) -> dict:
        """What identifies the run in its store (the executor and workers may change between sessions)."""
        d = asdict(self)
        for k in ("generations", "executor", "workers", "scheduler"):
            d.pop(k)
        return d

    def make_genome(self) -> TreeGenome:
        return TreeGenome(settings=Settings(**self.settings), **self.genome)

    def fitness_function(self):
        return fitness_function(self.fitness)


def fitness_function(spec):
    """A Table 10.1 number (1-5), or "package.module:function" for a function of the user's."""
    if is_int(spec):
        if spec not in fitness_functions.TABLE_10_1:
            raise ValueError(f"fitness {spec}: Table 10.1 has the functions 1 to 5")
        return fitness_functions.TABLE_10_1[spec]
    if isinstance(spec, str) and ":" in spec:
        module, _, name = spec.partition(":")
        try:
            f = getattr(importlib.import_module(module), name)
        except (ImportError, AttributeError) as e:
            raise ValueError(f"fitness {spec!r}: cannot import it ({e})") from None
        if not callable(f):
            raise ValueError(f"fitness {spec!r} is not callable")
        return f
    raise ValueError(f"fitness must be a Table 10.1 number or 'package.module:function', got {spec!r}")


# A run file's top-level keys: Run's fields copied as they are, then those read apart.
_COPIED_KEYS = tuple(f.name for f in fields(Run) if f.name not in ("name", "seed", "genome", "settings"))
_RUN_KEYS = {*_COPIED_KEYS, "name", "seeds", "genome", "settings", "description"}


def load_runs(path) -> list[Run]:
    """The runs of a TOML run file, one per seed; errors name the file and the key."""
    path = Path(path)
    try:
        cfg = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as e:
        raise OSError(f"{path}: cannot read the run file ({e.strerror})") from e
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise ValueError(f"{path}: not a TOML file ({e})") from None
    unknown = set(cfg) - _RUN_KEYS
    if unknown:
        raise ValueError(f"{path}: unknown key(s) {sorted(unknown)}; known: {sorted(_RUN_KEYS)}")
    seeds = cfg.get("seeds", [1])
    if not (isinstance(seeds, list) and seeds and all(is_int(s) for s in seeds)):
        raise ValueError(f"{path}: seeds must be a non-empty list of integers, got {seeds!r}")
    if len(set(seeds)) != len(seeds):
        raise ValueError(f"{path}: seeds must differ (each names a run's folder), got {seeds}")
    genome, settings = cfg.get("genome", {}), cfg.get("settings", {})
    for key, table in (("genome", genome), ("settings", settings)):
        if not isinstance(table, dict):
            raise ValueError(f"{path}: [{key}] must be a table")
    tables = (
        ("genome", genome, _options(TreeGenome), "a TreeGenome option"),
        ("settings", settings, {f.name for f in fields(Settings)}, "a Settings field"),
    )
    for key, table, known, what in tables:
        strangers = sorted(set(table) - known)
        if strangers:
            raise ValueError(f"{path}: [{key}] {strangers[0]!r} is not {what}; known: {', '.join(sorted(known))}")
    for k, v in genome.items():
        if isinstance(v, list) and len(v) != len(seeds):
            raise ValueError(f"{path}: genome.{k} has {len(v)} values for {len(seeds)} seeds")
    runs = []
    for i, seed in enumerate(seeds):
        options = {k: (v[i] if isinstance(v, list) else v) for k, v in genome.items()}
        run = Run(
            name=str(cfg.get("name", path.stem)),
            seed=seed,
            genome=options,
            settings=dict(settings),
            **{k: cfg[k] for k in _COPIED_KEYS if k in cfg},
        )
        try:
            check_run(run)
        except (TypeError, ValueError) as e:
            raise ValueError(f"{path}: seed {seed}: {e}") from None
        runs.append(run)
    return runs


def _options(cls) -> set[str]:
    """The keyword options of cls's constructor, those a run file may set (settings come in their own table)."""
    return set(inspect.signature(cls.__init__).parameters) - {"self", "settings"}


def check_run(run: Run) -> None:
    """Raise ValueError for what would fail later (an unknown option, a bad number, ...)."""
    for k in ("generations", "population", "children", "workers", "tournament"):
        v = getattr(run, k)
        if not (is_int(v) and v >= (0 if k == "generations" else 1)):
            raise ValueError(f"{k} must be a whole number >= {0 if k == 'generations' else 1}, got {v!r}")
    if run.selection not in SELECTIONS:
        raise ValueError(f"selection must be one of {SELECTIONS}, got {run.selection!r}")
    if run.executor not in EXECUTORS:
        raise ValueError(f"executor must be one of {EXECUTORS}, got {run.executor!r}")
    run.fitness_function()
    try:
        run.make_genome()
    except TypeError as e:  # an unknown option of TreeGenome or Settings
        raise ValueError(str(e)) from None


@contextlib.contextmanager
def executor_for(run: Run):
    """The executor a run's evaluations go to, shut down afterwards."""
    if run.executor == "threads":
        from concurrent.futures import ThreadPoolExecutor

        with ThreadPoolExecutor(max_workers=run.workers) as pool:
            yield pool
    elif run.executor == "processes":
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(max_workers=run.workers) as pool:
            yield pool
    else:
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise RuntimeError("the dask executor needs dask.distributed: pip install 'neubot[cluster]'") from None
        if run.scheduler:
            with Client(run.scheduler) as client:
                yield client
        else:
            with (
                LocalCluster(
                    n_workers=run.workers, threads_per_worker=1, processes=True, dashboard_address=None
                ) as cluster,
                Client(cluster) as client,
            ):
                yield client


@dataclass
class RunResult:
    run: Run
    ga: GA
    trajectory: Trajectory  # the best robot's whole episode (settling included)
    generations_run: int  # by this call
    seconds: float  # wall time of this call
    out: Path

    @property
    def best_speed(self) -> float:
        return self.ga.best.outcome.speed if self.ga.best.outcome else math.nan

    def summary(self) -> str:
        best = self.ga.best
        assert isinstance(self.ga.genome, TreeGenome)  # the run's
        per = f" ({self.seconds / self.generations_run:.2f} s/generation)" if self.generations_run else ""
        return (
            f"{self.run.name} seed {self.run.seed}: generation {self.ga.generation}, best fitness "
            f"{best.fitness:.3f}, {self.best_speed:.2f} m/min with {self.ga.genome.n_modules(best.genes)} "
            f"modules {shape(best.genes)}; {self.generations_run} generations in {self.seconds:.0f} s{per}"
        )


def run_folder(run: Run, out=None) -> Path:
    return Path(out) if out is not None else Path("runs") / run.name / f"seed{run.seed}"


def evolve(
    run: Run, out=None, generations: int | None = None, progress: bool = True, executor=None, views: bool = False
) -> RunResult:
    """Start or continue `run` in its folder up to `generations` in all (default: the run's), then write
    the best robot (see write_best). executor: one to use instead of the run's own."""
    total = run.generations if generations is None else int(generations)
    out = run_folder(run, out)
    store = out / "ga.sqlite"
    t0 = time.perf_counter()
    with contextlib.ExitStack() as stack:
        pool = executor if executor is not None else stack.enter_context(executor_for(run))

        def start():
            return GA(
                genome=run.make_genome(),
                fitness=run.fitness_function(),
                population=run.population,
                children=run.children,
                seed=run.seed,
                executor=pool,
                tournament=run.tournament,
                selection=run.selection,
                progress=progress,
                store=store,
            )

        ga = resume_or_start(store, {"run": run.label}, start, pool, progress)
        if ga.generation > total:
            raise ValueError(f"{store} is at generation {ga.generation}, past the {total} asked for")
        assert ga.store is not None  # every run has one
        ga.store.save_setup({"run_config": asdict(run)})
        start_generation = ga.generation
        ga.run(total - ga.generation)
    assert isinstance(ga.genome, TreeGenome)  # the run's
    result = RunResult(
        run, ga, ga.genome.simulate(ga.best.genes), ga.generation - start_generation, time.perf_counter() - t0, out
    )
    write_best(result.ga, result.trajectory, out, views=views)
    return result


def write_best(ga: GA, trajectory, out, views: bool = True) -> list[Path]:
    """The best robot of a run into `out`: best_robot.json, best_robot.txt (the thesis's structure
    format, Table A.2), best_genes.json, best_trajectory.npz, history.csv, and with views the 3D page
    best.html and the film best.gif (these need neubot[viz])."""
    out = Path(out)
    best = ga.best
    robot = best.robot
    written = [robot.save(out / "best_robot.json")]
    written.append(write_text_atomic(out / "best_robot.txt", _structure_text(robot)))
    meta = {
        "generation": ga.generation,
        "id": best.id,
        "fitness": best.fitness,
        "modules": robot.n_modules,
        "shape": shape(best.genes),
        "speed_m_per_min": best.outcome.speed if best.outcome else None,
        "status": trajectory.status,
        "genes": best.genes,
    }
    written.append(write_text_atomic(out / "best_genes.json", json.dumps(meta, indent=1)))
    written.append(trajectory.save(out / "best_trajectory.npz"))
    written.append(write_history(ga.history, out / "history.csv"))
    if views:
        assert isinstance(ga.genome, TreeGenome)
        film = ga.genome.simulate(best.genes, sample_every=FILM_SAMPLE)
        written.append(film.save_html(out / "best.html"))
        written.append(film.save_video(out / "best.gif", fps=10, speed=FILM_SAMPLE * 10))
    return written


def _structure_text(robot) -> str:
    """The body in the thesis's structure format (its links too); the controller lives in the JSON."""
    from .formats.structure_file import dumps_structure

    return dumps_structure(robot.with_controller(None))


def store_path(run) -> Path:
    """The store of a run given as its folder or as the store itself."""
    path = Path(run)
    return path / "ga.sqlite" if path.is_dir() else path


def load_result(folder):
    """(GA, Run) of a stored run folder (or its ga.sqlite), without running anything."""
    store = store_path(folder)
    if not store.exists():
        raise FileNotFoundError(f"{store}: no run store here")
    ga = GA.resume(store, progress=False, read_only=True)
    cfg = ga.store.load_setup().get("run_config")
    if cfg is None:
        raise ValueError(f"{store}: not a co-evolution run (no run configuration stored)")
    return ga, Run(**cfg)


def runs_table(folder) -> list[dict]:
    """One row per run store under `folder`: run, seed, generations, best fitness, best speed, modules, shape."""
    rows: list[dict[str, object]] = []
    for store in sorted(Path(folder).rglob("ga.sqlite")):
        try:
            stored = RunStore(store, writer=False)  # refuses foreign files; rolls back a killed writer's journal
            generations, best = stored.generations() - 1, stored.best_recorded()
            stored.close()
        except (StoreError, sqlite3.Error) as e:
            rows.append({"run": str(store.parent), "error": str(e)})
            continue
        row: dict[str, object] = {
            "run": str(store.parent.relative_to(folder)) if store.parent != Path(folder) else ".",
            "generations": generations,
        }
        if best is not None:
            genes = best["genes"]
            row.update(
                fitness=best["fitness"],
                speed=best["speed"],
                modules=best["modules"],
                shape=shape(genes) if isinstance(genes, dict) and "tree" in genes else "",
            )
        rows.append(row)
    return rows


def format_table(rows: list[dict]) -> str:
    """The runs table as aligned text."""
    cols = ("run", "generations", "fitness", "speed", "modules", "shape")
    heads = ("run", "gens", "best fitness", "speed m/min", "modules", "shape")

    def cell(row, c):
        v = row.get(c, row.get("error", "") if c == "shape" else "")
        return f"{v:.3f}" if isinstance(v, float) else ("" if v is None else str(v))

    table = [heads] + [tuple(cell(r, c) for c in cols) for r in rows]
    widths = [max(len(r[i]) for r in table) for i in range(len(cols))]
    return "\n".join("  ".join(v.ljust(w) for v, w in zip(r, widths)).rstrip() for r in table)


def table_csv(rows: list[dict]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(
        buf, fieldnames=["run", "generations", "fitness", "speed", "modules", "shape", "error"], extrasaction="ignore"
    )
    w.writeheader()
    w.writerows(rows)
    return buf.getvalue()
