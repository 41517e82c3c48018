"""Running run files: start or continue each run in its folder (its store ga.sqlite, then its best
robot's files), and tables of the runs stored under a folder. The run files themselves are
neubot.evolution.runfile. A run file with a [map_elites] table makes a MAP-Elites run
(neubot.evolution.map_elites), kept in the same store format and handled by the same functions."""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import sqlite3
import time
from dataclasses import dataclass, replace
from pathlib import Path

from neubot._io import write_text_atomic
from neubot.evolution.ga import GA
from neubot.evolution.genome.tree import TreeGenome, shape
from neubot.evolution.map_elites import METHOD, MapElites
from neubot.evolution.qd_store import MapElitesStore
from neubot.evolution.runfile import Run
from neubot.evolution.store import RunStore, StoreError
from neubot.formats.structure_file import dumps_structure
from neubot.model.robot import Robot
from neubot.sim.task import Task
from neubot.sim.trajectory import Trajectory

FILM_SAMPLE = 0.25  # [s] between the frames of the best robot's view and film (4x real time at 10 fps)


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
    ga: GA | MapElites
    trajectory: Trajectory | None  # the best robot's whole episode (settling included); None: not a robot
    generations_run: int  # by this call (batches, for MAP-Elites)
    seconds: float  # wall time of this call
    out: Path

    @property
    def best_speed(self) -> float:
        """The best robot's net speed over the scored part of its episode [m/min] (NaN: not a robot)."""
        return self.ga.best.outcome.speed if self.ga.best.outcome else math.nan

    def summary(self) -> str:
        best = self.ga.best
        per = f" ({self.seconds / self.generations_run:.2f} s/generation)" if self.generations_run else ""
        what = ""
        if self.trajectory is not None:
            body = f" {shape(best.genes)}" if isinstance(self.ga.genome, TreeGenome) else ""
            what = f", {best_speeds(best)}{body}"
        if isinstance(self.ga, MapElites):
            s = self.ga.stats()
            return (
                f"{self.run.name} seed {self.run.seed}: {s['evaluations']} evaluations, {s['elites']} elites "
                f"(coverage {s['coverage']:.1%}), best fitness {best.fitness:.3f}{what}; "
                f"{self.generations_run} batch{'es' * (self.generations_run != 1)} in {self.seconds:.0f} s"
            )
        spent = f" ({self.ga.simulations} simulations)" if self.ga.learning is not None else ""
        return (
            f"{self.run.name} seed {self.run.seed}: generation {self.ga.generation}{spent}, best fitness "
            f"{best.fitness:.3f}{what}; {self.generations_run} generation{'s' * (self.generations_run != 1)} in "
            f"{self.seconds:.0f} s{per}"
        )


def best_speeds(best) -> str:
    """A robot's speeds as the outputs quote them: horizontal first (the figure compared with the thesis,
    docs/coevolution.md), then net 3-D, and its modules."""
    o = best.outcome
    speeds = f"{o.speed_xy:.2f} m/min horizontal, {o.speed:.2f} net 3-D, " if o is not None else ""
    return f"{speeds}with {best.robot.n_modules} modules"


def run_folder(run: Run, out=None) -> Path:
    return Path(out) if out is not None else Path("runs") / run.name / f"seed{run.seed}"


def _with_profile(run: Run, task: Task | None) -> Run:
    """`run` with its motor reading and broken-joint policy written out where it leaves them out (`task`:
    the task that means, None for runs of no robot). Run files that leave them out mean the defaults
    ("literal" before neubot 0.3 and "per_step" since; "fail" before 0.4 and "unbreakable" since), so a
    stored run is compared by the profile its stored task ran."""
    if task is None:
        return run
    return replace(
        run,
        settings={"motor": task.settings.motor, **run.settings},
        task={"broken": task.broken, **run.task},
    )


DEFAULT_SINCE = {("settings", "motor"): ("0.3", "per_step"), ("task", "broken"): ("0.4", "unbreakable")}


def _difference(stored: Run, run: Run) -> str:
    """The first field in which `run` is not the stored run, said as a user reads a run file; '' if none."""
    a, b = stored.label, run.label
    for key in sorted(set(a) | set(b)):
        there, here = a.get(key), b.get(key)
        if there == here:
            continue
        if isinstance(there, dict) and isinstance(here, dict):
            for k in sorted(set(there) | set(here)):
                if there.get(k) != here.get(k):
                    since = DEFAULT_SINCE.get((key, k))
                    hint = f' (the default since neubot {since[0]} is "{since[1]}")' if since else ""
                    return f"[{key}] {k} is {there.get(k)!r} there, {here.get(k)!r} here{hint}"
        return f"{key} is {there!r} there, {here!r} here"
    return ""


def start_or_continue(run: Run, store: Path, executor, progress: bool) -> GA | MapElites:
    """The GA (or MAP-Elites) of `run` in `store`: continued (after checking that the store holds this run),
    or new."""
    if store.exists():
        ga = (MapElites if run.map_elites else GA).resume(store, executor=executor, progress=progress)
        assert ga.store is not None  # resumed from it
        stored = ga.store.load_setup().get("run_config")
        if stored is None:
            difference = "it holds no run description"
        else:
            robot = ga.task is not None
            difference = _difference(
                _with_profile(Run(**stored), ga.task),
                _with_profile(run, Task() if robot else None),
            )
        if difference:
            ga.store.close()
            raise ValueError(f"{store} holds another run ({difference}); choose another output folder")
        return ga
    genome = run.make_genome()
    if run.map_elites:
        me = MapElites(
            genome,
            run.make_task(genome),
            run.fitness_function(),
            seed=run.seed,
            executor=executor,
            progress=progress,
            store=store,
            **run.map_elites,
        )
        assert me.store is not None
        me.store.save_setup({"run_config": run.to_dict()})
        return me
    ga = GA(
        genome,
        run.make_task(genome),
        run.fitness_function(),
        population=run.population,
        children=run.children,
        seed=run.seed,
        executor=executor,
        tournament=run.tournament,
        selection=run.selection,
        progress=progress,
        store=store,
        learning=run.make_learning(),
    )
    assert ga.store is not None
    ga.store.save_setup({"run_config": run.to_dict()})
    return ga


def evolve(
    run: Run,
    out=None,
    generations: int | None = None,
    progress: bool = True,
    executor=None,
    views: bool = False,
    evaluations: int | None = None,
) -> RunResult:
    """Start or continue `run` in its folder up to `generations` in all (default: the run's; a MAP-Elites
    run: up to `evaluations`), then write the best individual (see write_best). executor: one to use
    instead of the run's own."""
    if run.map_elites:  # its budget counts evaluations
        total = run.evaluations if evaluations is None else int(evaluations)
    else:
        total = run.generations if generations is None else int(generations)
    out = run_folder(run, out)
    store = out / "ga.sqlite"
    t0 = time.perf_counter()
    with contextlib.ExitStack() as stack:
        pool = executor if executor is not None else stack.enter_context(executor_for(run))
        ga = start_or_continue(run, store, pool, progress)
        done = ga.evaluations if isinstance(ga, MapElites) else ga.generation
        if done > total:
            at = f"{done} evaluations" if run.map_elites else f"generation {done}"
            raise ValueError(f"{store} is at {at}, past the {total} asked for")
        assert ga.store is not None  # every run has one
        ga.store.save_setup({"run_config": run.to_dict()})  # the executor and workers of this session
        start_generation = ga.generation
        ga.run(total - done)
    trajectory = ga.simulate() if ga.task is not None else None
    result = RunResult(run, ga, trajectory, ga.generation - start_generation, time.perf_counter() - t0, out)
    write_best(result.ga, result.trajectory, out, views=views, name=f"{run.name} seed {run.seed}")
    return result


def write_best(ga: GA | MapElites, trajectory, out, views: bool = True, name: str = "", top: int = 12) -> list[Path]:
    """The best individual of a run into `out` (after learning, its robot with the learned brain):
    best_genes.json (with learned_genes after learning) and history.csv, and for robots
    best_robot.json, best_robot.txt (the thesis's structure format, Table A.2), best_trajectory.npz and,
    with views, the 3D page best.html and the film best.gif (these need neubot[viz]), titled with `name`
    (the run), the robot's speeds and its fitness. A MAP-Elites run's also: elites.csv, curves.csv and,
    with views, the gallery elites.html of its `top` fittest elites (neubot.evolution.gallery)."""
    out = Path(out)
    best = ga.best
    meta: dict = {"generation": ga.generation, "id": best.id, "fitness": best.fitness}
    written = []
    if trajectory is not None:
        robot = best.robot
        written.append(robot.save(out / "best_robot.json"))
        written.append(write_text_atomic(out / "best_robot.txt", _structure_text(robot)))
        meta.update(
            modules=robot.n_modules,
            shape=shape(best.genes) if isinstance(ga.genome, TreeGenome) else "",
            speed_m_per_min=best.outcome.speed if best.outcome else None,
            horizontal_speed_m_per_min=best.outcome.speed_xy if best.outcome else None,
            # what the evaluation saw (a robot that broke a joint: "broken"), not the replay's
            status=best.outcome.status if best.outcome else trajectory.status,
        )
    meta["genes"] = json.loads(ga.genome.to_json(best.genes))
    if best.learning is not None:  # Baldwinian: the genes are inherited, the robot above is the learned one
        meta["learned_genes"] = json.loads(ga.genome.to_json(best.scored_genes))
    written.append(write_text_atomic(out / "best_genes.json", json.dumps(meta, indent=1)))
    if trajectory is not None:
        written.append(trajectory.save(out / "best_trajectory.npz"))
    written.append(write_history(ga.history, out / "history.csv"))
    if views and trajectory is not None:
        film = ga.simulate(sample_every=FILM_SAMPLE)
        from neubot import viz  # the optional extra neubot[viz], only when views are asked for

        title = f"{name + ': ' if name else ''}{best_speeds(best)}, fitness {best.fitness:.3f}"
        written.append(viz.save_html(film, out / "best.html", title=title))
        written.append(viz.save_video(film, out / "best.gif", fps=10, speed=FILM_SAMPLE * 10, title=title))
    if isinstance(ga, MapElites):
        from neubot.evolution import gallery

        written += gallery.write(ga, out, top=top if views else 0, name=name, film_sample=FILM_SAMPLE)
    return written


def write_history(history, path) -> Path:
    """Best and mean fitness per generation as CSV (plain numbers; generation 0: the first population)."""
    return write_text_atomic(
        path,
        "generation,best,mean\n"
        + "".join(f"{k},{float(b)!r},{float(m)!r}\n" for k, (b, m) in enumerate(zip(history.best, history.mean))),
    )


def _structure_text(robot: Robot) -> str:
    """The body in the thesis's structure format (its links too); the controller lives in the JSON."""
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
    ga = (MapElites if _method(store) == METHOD else GA).resume(store, progress=False, read_only=True)
    assert ga.store is not None
    cfg = ga.store.load_setup().get("run_config")
    if cfg is None:
        raise ValueError(f"{store}: not a run file's run (no run description stored)")
    return ga, Run(**cfg)


def _method(store: Path) -> str | None:
    """The stored run's "method" (None: a GA run, or a setup that cannot be read, which resume then names)."""
    try:
        saved = RunStore(store, writer=False)
    except StoreError:
        return None
    try:
        return saved.load_setup().get("method")
    except (StoreError, sqlite3.DatabaseError, UnicodeDecodeError):
        return None
    finally:
        saved.close()


def runs_table(folder) -> list[dict]:
    """One row per run store under `folder`: run, generations, best fitness, the best's horizontal and 3-D
    speeds (m/min, the centre of mass over the scored part), modules, shape."""
    rows: list[dict[str, object]] = []
    for store in sorted(Path(folder).rglob("ga.sqlite")):
        try:
            # refuses foreign files; rolls back a killed writer's journal (a RunStore that also reads batches)
            stored = MapElitesStore(store, writer=False)
            stored.verify()
            generations, best = stored.generations() - 1, stored.best_recorded()
            quality = _map_elites_stats(stored)
            best = quality.pop("best", best)
            stored.close()
        except (StoreError, sqlite3.Error) as e:
            rows.append({"run": str(store.parent), "error": str(e)})
            continue
        row: dict[str, object] = {
            "run": str(store.parent.relative_to(folder)) if store.parent != Path(folder) else ".",
            "generations": generations,
            **quality,
        }
        if best is not None:
            genes = best["genes"]
            row.update(
                fitness=best["fitness"],
                speed=best["speed"],
                speed_xy=best["speed_xy"],
                modules=best["modules"],
                shape=shape(genes) if isinstance(genes, dict) and "tree" in genes else "",
            )
        rows.append(row)
    return rows


def _map_elites_stats(stored: MapElitesStore) -> dict:
    """A MAP-Elites run's batches, evaluations, coverage and best elite (not a forbidden robot, which may be
    fitter) after its last batch; {} for a GA run."""
    if stored.load_setup().get("method") != METHOD:
        return {}
    stats, best = stored.summary()
    quality = {"generations": stored.generations(), "best": best}
    return quality | ({"evaluations": stats["evaluations"], "coverage": stats["coverage"]} if stats else {})


def format_table(rows: list[dict]) -> str:
    """The runs table as aligned text (with MAP-Elites runs: their evaluations and coverage too; their
    gens are their batches)."""
    cols: tuple = ("run", "generations", "fitness", "speed_xy", "speed", "modules", "shape")
    heads: tuple = ("run", "gens", "best fitness", "horizontal m/min", "3-D m/min", "modules", "shape")
    if any("coverage" in r for r in rows):
        cols, heads = cols[:2] + ("evaluations", "coverage") + cols[2:], heads[:2] + ("evals", "coverage") + heads[2:]

    def cell(row, c):
        v = row.get(c, row.get("error", "") if c == "shape" else "")
        return f"{v:.3f}" if isinstance(v, float) else ("" if v is None else str(v))

    table = [heads] + [tuple(cell(r, c) for c in cols) for r in rows]
    widths = [max(len(r[i]) for r in table) for i in range(len(cols))]
    return "\n".join("  ".join(v.ljust(w) for v, w in zip(r, widths)).rstrip() for r in table)


def table_csv(rows: list[dict]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(
        buf,
        fieldnames=["run", "generations", "fitness", "speed_xy", "speed", "modules", "shape", "error"]
        + (["evaluations", "coverage"] if any("coverage" in r for r in rows) else []),
        extrasaction="ignore",
    )
    w.writeheader()
    w.writerows(rows)
    return buf.getvalue()
