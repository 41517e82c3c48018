"""MAP-Elites (Mouret and Clune 2015) over the tree genome: an archive of the best robot of each kind.

The thesis's GA converges to one robot (ch. 11.5, 12); MAP-Elites keeps instead, in each cell of a grid
over chosen descriptors (neubot.evolution.descriptors: body and behaviour), the fittest robot found so far.
The archive is pyribs' GridArchive (`pip install ribs`, imported only here); the emitter is the genome's own
operators: each batch picks parents uniformly among the elites, with the run's own numpy Generator (the
archive's generator is never used, so that a run resumes), then the genome's crossover and mutation make
the children, as in the GA. The first batches (until `initial` evaluations) are random gene sets.

selection="curiosity" draws the parents by curiosity instead (Cully and Demiris 2018, "Quality and
diversity optimization: a unifying modular framework"): an elite's score starts at 0, rises by 1 each time
a child it parented enters the archive (a new cell or a better elite) and falls by 0.5 each time one does
not (rejected, failed or forbidden); each parent is the higher scored of two elites drawn uniformly (the
first of equals). Effort goes to the elites whose children still find room, rather than evenly over
thousands of cells; the scores are rebuilt on resume from the stored fates.

brain_share > 0 makes that share of each later batch (a binomial draw) by tuning a brain instead: one
elite, drawn as the selection says, keeps its body and gets its brain genes (Genome.brain: drives,
ranges, offsets, as lifetime learning tunes them) moved by a Gaussian step of brain_step times each
gene's range, clipped to it (operator "brain"). A fast body then improves its own cell over the run, as
lifetime learning would improve it within its life, where crossover and mutation would mostly make
another body. 0, the default, draws nothing more: runs are those of before.

Tree genes are not fixed-length vectors, so the archive's solution is the individual's id (one float;
exact below 2**53), and the genes live in the run (MapElites.elites) and its store.

Everything random is drawn in this process; evaluations go through any concurrent.futures-style executor
and are added to the archive in submission order (one add per batch: within a batch, of two children in
one cell the fitter wins, the first of equals), so a seed gives the same archive whatever the executor.

Not archived, and counted: robots whose episode failed (objective -inf, a NaN descriptor: `failed`) and
robots a forbid rule matches (`forbidden`). A forbid rule is text, "modules <= 4 and rotating >= 1": its
conditions (descriptor, one of < <= > >= == !=, a number) joined by "and"; a robot is forbidden when every
condition of any rule holds. The thesis's propeller (ch. 11.6: 4 modules, two rotating limbs) is forbidden
by "modules == 4 and rotating >= 2"; a forbid rule may name descriptors that are not axes of the archive.

QD-score: the sum over elites of (objective - qd_offset); the default offset 0 suits the generic fitness
(Table 10.1 no. 1, never negative); give the lowest value of another fitness. Coverage: elites / cells.
"""

from __future__ import annotations

import math
import operator
import re
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from neubot._types import is_int, is_real
from neubot.evolution.descriptors import DESCRIPTORS, check_names, describe
from neubot.evolution.ga import History, Individual, SerialExecutor, breed, collect
from neubot.evolution.genome.base import Genome, genome_from_config
from neubot.evolution.qd_store import MapElitesStore
from neubot.evolution.references import reference, resolve
from neubot.sim.task import Outcome, Task

METHOD = "map_elites"  # the store's setup "method": what tells a MAP-Elites store from a GA's
OPS = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge, "==": operator.eq, "!=": operator.ne}
_CONDITION = re.compile(r"^\s*([a-z_]+)\s*(<=|>=|==|!=|<|>)\s*([-+0-9.eE]+)\s*$")


def parse_rule(rule: str) -> tuple[tuple[str, str, float], ...]:
    """A forbid rule's conditions as (descriptor, operator, value); ValueError naming what is wrong."""
    if not isinstance(rule, str) or not rule.strip():
        raise ValueError(f"forbid: a rule must be text such as 'modules <= 4 and rotating >= 1', got {rule!r}")
    out = []
    for text in rule.split(" and "):
        m = _CONDITION.match(text)
        if m is None:
            raise ValueError(f"forbid: {text.strip()!r} is not 'descriptor op number' (op one of {' '.join(OPS)})")
        name, op, value = m.groups()
        check_names([name], "forbid")
        try:
            out.append((name, op, float(value)))
        except ValueError:
            raise ValueError(f"forbid: {value!r} is not a number (in {rule!r})") from None
    return tuple(out)


SELECTIONS = ("uniform", "curiosity")  # how parents are drawn among the elites
CURIOSITY = {"new": 1.0, "improved": 1.0}  # a parent's score change by its child's fate; any other: -0.5
MAX_CELLS = 1_000_000  # an archive's cells: pyribs sizes its arrays for every cell when it makes the archive


@dataclass(frozen=True)
class Options:
    """What a MAP-Elites run's archive and loop are (a run file's [map_elites] table, without `evaluations`).

    descriptors  the archive's axes (neubot.evolution.descriptors.DESCRIPTORS)
    bins         cells per axis (default: each descriptor's)
    ranges       [low, high] per axis (default: each descriptor's); values outside go to the edge cells
    batch        children evaluated per batch (and per store transaction)
    initial      random gene sets evaluated first (rounded up to whole batches)
    forbid       rules keeping robots out of the archive (see the module's docs)
    qd_offset    subtracted from each elite's objective in the QD-score
    selection    how parents are drawn among the elites: "uniform" or "curiosity" (see the module's docs)
    brain_share  share of each batch after `initial` made by moving one elite's brain genes only, in [0, 1]
    brain_step   that move's standard deviation, as a fraction of each brain gene's range, in (0, 1]
    """

    descriptors: tuple = ("modules", "straightness")
    bins: tuple | None = None
    ranges: tuple | None = None
    batch: int = 50
    initial: int = 100
    forbid: tuple = ()
    qd_offset: float = 0.0
    selection: str = "uniform"
    brain_share: float = 0.0
    brain_step: float = 0.05

    def __post_init__(self):
        names = check_names(self.descriptors)
        if not names or len(set(names)) != len(names):
            raise ValueError(f"descriptors must be distinct names, at least one, got {list(self.descriptors)!r}")
        bins = tuple(DESCRIPTORS[n].bins for n in names) if self.bins is None else tuple(self.bins)
        ranges = tuple(DESCRIPTORS[n].range for n in names) if self.ranges is None else tuple(self.ranges)
        if len(bins) != len(names) or not all(is_int(b) and b >= 1 for b in bins):
            raise ValueError(f"bins must be one whole number >= 1 per descriptor ({len(names)}), got {self.bins!r}")
        if math.prod(int(b) for b in bins) > MAX_CELLS:  # the archive holds arrays of every cell at once
            raise ValueError(f"bins {list(bins)} make {math.prod(int(b) for b in bins):,} cells; at most {MAX_CELLS:,}")
        if len(ranges) != len(names) or not all(
            len(r) == 2 and all(is_real(x) and math.isfinite(x) for x in r) and r[0] < r[1] for r in ranges
        ):
            raise ValueError(f"ranges must be one [low, high] (low < high) per descriptor, got {self.ranges!r}")
        for k in ("batch", "initial"):
            if not (is_int(getattr(self, k)) and getattr(self, k) >= 1):
                raise ValueError(f"{k} must be a whole number >= 1, got {getattr(self, k)!r}")
        if isinstance(self.forbid, str):
            raise ValueError(f"forbid must be a list of rules, got the text {self.forbid!r}")
        for rule in self.forbid:
            parse_rule(rule)
        if not (is_real(self.qd_offset) and math.isfinite(self.qd_offset)):
            raise ValueError(f"qd_offset must be a finite number, got {self.qd_offset!r}")
        if self.selection not in SELECTIONS:
            raise ValueError(f"selection must be one of {', '.join(map(repr, SELECTIONS))}, got {self.selection!r}")
        if not (is_real(self.brain_share) and 0.0 <= self.brain_share <= 1.0):
            raise ValueError(f"brain_share must be a number in [0, 1], got {self.brain_share!r}")
        if not (is_real(self.brain_step) and 0.0 < self.brain_step <= 1.0):
            raise ValueError(f"brain_step must be a number in (0, 1], got {self.brain_step!r}")
        object.__setattr__(self, "descriptors", names)
        object.__setattr__(self, "bins", tuple(int(b) for b in bins))
        object.__setattr__(self, "ranges", tuple((float(r[0]), float(r[1])) for r in ranges))
        object.__setattr__(self, "forbid", tuple(self.forbid))
        object.__setattr__(self, "qd_offset", float(self.qd_offset))
        object.__setattr__(self, "brain_share", float(self.brain_share))
        object.__setattr__(self, "brain_step", float(self.brain_step))

    @property
    def measured(self) -> tuple[str, ...]:
        """The descriptors each evaluation records: the axes, then those only the forbid rules name."""
        named = [c[0] for rule in self.forbid for c in parse_rule(rule)]
        return self.descriptors + tuple(dict.fromkeys(n for n in named if n not in self.descriptors))

    def to_dict(self) -> dict:
        """The options as plain data (tuples become JSON lists): MapElites(**to_dict()) makes them again."""
        return asdict(self)


def _assess(genome: Genome, task: Task, genes: Any, fitness: Callable, names: tuple) -> tuple[Outcome, tuple]:
    """The unit of work sent to executors: the task's evaluation of the decoded robot, and the robot's
    descriptors, its behaviour read from the trajectories the fitness scored."""
    robot = genome.decode(genes)
    scored: list = []

    def scoring(traj):
        scored.append(traj)
        return fitness(traj)

    outcome = task.evaluate(robot, scoring)
    return outcome, describe(names, robot, scored)


@dataclass(eq=False)
class Elite(Individual):
    """An Individual with its descriptors (name -> value, the run's `measured` ones)."""

    descriptors: dict = field(default_factory=dict)


class MapElites:
    """MapElites(genome, task=None, fitness=..., descriptors=("modules", "straightness"), bins=None,
    ranges=None, batch=50, initial=100, forbid=(), qd_offset=0.0, selection="uniform", brain_share=0.0,
    brain_step=0.05, seed=None, executor=None, store=None, progress=True)

    The options are Options' (see there and the module's docs); genome, task, fitness, seed and executor
    as for neubot.GA (the task: the genome's default_task() when None; its robots must be Robots).
    store: a path; after every batch the run is saved there (neubot.evolution.qd_store) and
    MapElites.resume(path) continues it exactly. run(evaluations) runs that many more evaluations, in
    whole batches.
    """

    def __init__(
        self,
        genome: Genome,
        task: Task | None = None,
        fitness: Callable | None = None,
        descriptors=Options.descriptors,
        bins=None,
        ranges=None,
        batch: int = Options.batch,
        initial: int = Options.initial,
        forbid=(),
        qd_offset: float = 0.0,
        selection: str = "uniform",
        brain_share: float = Options.brain_share,
        brain_step: float = Options.brain_step,
        seed: int | None = None,
        executor=None,
        store=None,
        progress: bool = True,
    ):
        if not isinstance(genome, Genome):
            raise TypeError("genome must be a neubot.evolution.genome.Genome")
        task = genome.default_task() if task is None else task
        if not isinstance(task, Task):
            raise TypeError("MAP-Elites needs a neubot.Task and a genome of robots (its descriptors read robots)")
        if not callable(fitness):
            raise TypeError("fitness must be callable")
        self.options = Options(
            descriptors, bins, ranges, batch, initial, forbid, qd_offset, selection, brain_share, brain_step
        )
        if self.options.brain_share and type(genome).brain is Genome.brain:
            raise TypeError(f"brain_share needs brain genes to move; {type(genome).__name__} has none")
        self.genome, self.task, self.fitness = genome, task, fitness
        self.executor = executor if executor is not None else SerialExecutor()
        self.progress = progress
        self.rng = np.random.default_rng(seed)
        self.measured = self.options.measured
        self._rules = [parse_rule(r) for r in self.options.forbid]
        self.archive = self._new_archive()
        self.elites_by_id: dict[int, Elite] = {}  # the archive's elites, by id (the archive's solution)
        self.curiosity: dict[int, float] = {}  # selection "curiosity": the elites' scores, by id
        self.generation = 0  # batches done (the name GA runs use, for the tools that read both)
        self.evaluations = 0
        self.forbidden = self.failed = 0
        self.best_speed = math.nan  # the best horizontal speed of an allowed robot so far [m/min]
        self.history = History()  # best and mean objective of the elites after each batch
        self.curves: dict[str, list] = {k: [] for k in CURVES}
        self.store: MapElitesStore | None = None
        if store is not None:
            self.store = MapElitesStore(store)
            if self.store.generations():
                raise ValueError(f"{store}: holds a run already; continue it with MapElites.resume({str(store)!r})")
            self.store.save_setup(
                {
                    "method": METHOD,
                    "genome": genome.to_config(),
                    "task": task.to_dict(),
                    "fitness": reference(fitness, "fitness function"),
                    "map_elites": self.options.to_dict(),
                    "measured": list(self.measured),
                    "rng": self.rng.bit_generator.state,
                }
            )

    def _new_archive(self):
        try:
            from ribs.archives import GridArchive
        except ImportError:
            raise RuntimeError("MAP-Elites needs pyribs: pip install ribs") from None
        o = self.options
        return GridArchive(solution_dim=1, dims=list(o.bins), ranges=list(o.ranges), qd_score_offset=o.qd_offset)

    @classmethod
    def resume(cls, store, executor=None, progress: bool = True, read_only: bool = False) -> MapElites:
        """The run saved in `store` after its last stored batch, its archive rebuilt by adding the stored
        evaluations again (each must get its stored fate); run() continues it as if it had not stopped.
        read_only: to look at a run, even one another process is writing."""
        if not Path(store).exists():
            raise FileNotFoundError(f"{store}: no such MAP-Elites store")
        saved = MapElitesStore(store, writer=not read_only)
        try:
            saved.verify()
            setup = saved.load_setup()
            if setup.get("method") != METHOD:
                raise ValueError(f"{store}: a GA run, not a MAP-Elites one: neubot.GA.resume reads it")
            me = cls(
                genome_from_config(setup["genome"]),
                Task.from_dict(setup["task"]),
                resolve(setup["fitness"], "fitness function"),
                executor=executor,
                progress=progress,
                **setup["map_elites"],
            )
            me.rng.bit_generator.state = setup["rng"]
            me._replay(saved)
        except BaseException:
            saved.close()
            raise
        me.store = saved
        return me

    def _replay(self, saved: MapElitesStore) -> None:
        evaluated = saved.evaluated(self.genome.from_json)
        for stored in saved.batches():
            batch = []
            for values in stored["descriptors"]:
                fields = next(evaluated, None)
                if fields is None or fields["id"] != self.evaluations or fields["generation"] != stored["batch"]:
                    raise ValueError(f"{saved.path}: batch {stored['batch']} lacks some of its individuals")
                batch.append(
                    self._individual(fields["genes"], fields["parents"], fields["ops"], fields["outcome"], values)
                )
            if self._add(batch) != stored["fates"]:
                raise ValueError(f"{saved.path}: batch {stored['batch']} does not rebuild the archive it stored")
            self.rng.bit_generator.state = stored["rng"]

    def _individual(self, genes, parents, ops, outcome: Outcome, values) -> Elite:
        ind = Elite(
            genes,
            float(outcome.fitness),
            self.genome,
            self.evaluations,
            self.generation,
            parents,
            ops,
            outcome,
            descriptors=dict(zip(self.measured, values)),
        )
        self.evaluations += 1
        return ind

    def _fate(self, ind: Elite) -> str | None:
        """Why `ind` stays out of the archive, or None to offer it."""
        if not math.isfinite(ind.fitness) or not all(math.isfinite(v) for v in ind.descriptors.values()):
            return "failed"
        if any(all(OPS[op](ind.descriptors[n], v) for n, op, v in rule) for rule in self._rules):
            return "forbidden"
        return None

    def _add(self, batch: list[Elite]) -> list[str]:
        """Offer a batch to the archive (one add: in submission order); the fate of each; the curves."""
        fates: list[str | None] = [self._fate(ind) for ind in batch]
        offered = [ind for ind, f in zip(batch, fates) if f is None]
        if offered:
            added = self.archive.add(
                np.array([[ind.id] for ind in offered], float),
                np.array([ind.fitness for ind in offered]),
                np.array([[ind.descriptors[n] for n in self.options.descriptors] for ind in offered]),
            )
            status = iter(added["status"])
            fates = [f if f is not None else ("rejected", "improved", "new")[int(next(status))] for f in fates]
            speeds = [ind.outcome.speed_xy for ind in offered if ind.outcome and math.isfinite(ind.outcome.speed_xy)]
            self.best_speed = max([s for s in [self.best_speed, *speeds] if not math.isnan(s)], default=math.nan)
            self.elites_by_id.update((ind.id, ind) for ind in offered)
            kept = set(self.archive.data("solution")[:, 0].astype(int).tolist())
            self.elites_by_id = {i: e for i, e in self.elites_by_id.items() if i in kept}
        if self.options.selection == "curiosity":
            self._credit(batch, fates)
        self.failed += fates.count("failed")
        self.forbidden += fates.count("forbidden")
        self.generation += 1
        stats = self.stats()
        for k in CURVES:
            self.curves[k].append(stats[k])
        self.history.append(np.array([e.fitness for e in self.elites_by_id.values()]))
        return [str(f) for f in fates]

    def _credit(self, batch: list[Elite], fates: list) -> None:
        """Curiosity: each parent's score moves by what became of its child; only elites keep one."""
        for ind, fate in zip(batch, fates):
            for parent in set(ind.parents):
                self.curiosity[parent] = self.curiosity.get(parent, 0.0) + CURIOSITY.get(str(fate), -0.5)
        self.curiosity = {i: c for i, c in self.curiosity.items() if i in self.elites_by_id}

    def _curious(self, ids: list[int], pair) -> Elite:
        """Of the elites ids[pair[0]] and ids[pair[1]], the one of higher curiosity (the first of equals)."""
        first, second = (ids[k] for k in pair)
        better = self.curiosity.get(second, 0.0) > self.curiosity.get(first, 0.0)
        return self.elites_by_id[second if better else first]

    def _parents(self, ids: list[int]) -> tuple[Elite, Elite]:
        """Two parents drawn among the elites `ids`, as the selection says."""
        if self.options.selection == "uniform":
            a, b = self.rng.integers(len(ids), size=2)
            return self.elites_by_id[ids[a]], self.elites_by_id[ids[b]]
        pairs = self.rng.integers(len(ids), size=(2, 2))
        return self._curious(ids, pairs[0]), self._curious(ids, pairs[1])

    def _brain_child(self, ids: list[int]) -> tuple:
        """One elite (drawn as the selection says) with its brain genes moved, its body kept."""
        if self.options.selection == "uniform":
            parent = self.elites_by_id[ids[self.rng.integers(len(ids))]]
        else:
            parent = self._curious(ids, self.rng.integers(len(ids), size=2))
        x, lower, upper = self.genome.brain(parent.genes)
        step = self.rng.normal(0.0, self.options.brain_step, size=len(x)) * (upper - lower)
        return self.genome.with_brain(parent.genes, np.clip(x + step, lower, upper)), (parent.id,), ("brain",)

    def stats(self) -> dict:
        """The archive now: evaluations, elites, coverage, qd_score, best_fitness, mean_fitness, best_id
        (None while empty), best_speed (None while no allowed robot swam), forbidden, failed."""
        s = self.archive.stats
        return {
            "evaluations": self.evaluations,
            "elites": int(s.num_elites),
            "coverage": float(s.coverage),
            "qd_score": float(s.qd_score),
            "best_fitness": None if s.obj_max is None else float(s.obj_max),
            "mean_fitness": None if s.obj_mean is None else float(s.obj_mean),
            "best_id": self.best.id if self.elites_by_id else None,
            "best_speed": None if math.isnan(self.best_speed) else self.best_speed,
            "forbidden": self.forbidden,
            "failed": self.failed,
        }

    def _elite_ids(self) -> list[int]:
        """The elites' ids in the order of their cells (what the uniform draw picks from)."""
        data = self.archive.data(["index", "solution"])
        return [int(data["solution"][k, 0]) for k in np.argsort(data["index"], kind="stable")]

    def _children(self) -> list[tuple]:
        """The batch's gene sets: (genes, parent ids, operator names); random until `initial` evaluations."""
        n = self.options.batch
        if self.evaluations < self.options.initial or not self.elites_by_id:
            return [(self.genome.random(self.rng), (), ("random",)) for _ in range(n)]
        ids = self._elite_ids()
        tuned = int(self.rng.binomial(n, self.options.brain_share)) if self.options.brain_share else 0
        kids = [self._brain_child(ids) for _ in range(tuned)]
        return kids + breed(self.genome, self.rng, lambda: self._parents(ids), n - tuned)

    def _evaluate(self, made: list[tuple]) -> list[Elite]:
        submit = self.executor.submit
        futures = [submit(_assess, self.genome, self.task, g, self.fitness, self.measured) for g, _, _ in made]
        results = collect(futures, lambda k: f"batch {self.generation}, individual {self.evaluations + k}")
        return [
            self._individual(genes, parents, ops, outcome, values)
            for (genes, parents, ops), (outcome, values) in zip(made, results)
        ]

    def run(self, evaluations: int) -> Elite:
        """Run `evaluations` more evaluations, in whole batches (the last one may go past them); returns
        the best elite. A batch
        that fails while it is evaluated (a fitness raised, Ctrl-C) leaves no trace and is made again by the
        next run(); one that fails while it is saved is not in the store, which MapElites.resume(path)
        continues from."""
        if not (is_int(evaluations) and evaluations >= 0):
            raise ValueError(f"evaluations must be a whole number >= 0, got {evaluations!r}")
        if self.store is not None and not self.store.writer:
            raise ValueError(f"{self.store.path}: resumed read-only; MapElites.resume(path) to continue it")
        from tqdm import tqdm

        bar = tqdm(total=evaluations, desc="MAP-Elites", unit="eval", disable=not self.progress)
        t0, start = time.perf_counter(), self.evaluations
        while self.evaluations < start + evaluations:
            before = (self.rng.bit_generator.state, self.evaluations)
            try:
                batch = self._evaluate(self._children())
            except BaseException:
                # nothing of an unfinished batch is kept: run() again makes it again, as a resume would
                self.rng.bit_generator.state, self.evaluations = before
                raise
            fates = self._add(batch)
            if self.store is not None:
                self.store.save_batch(
                    self.generation - 1,
                    self.stats(),
                    self.rng.bit_generator.state,
                    [(ind, self.genome.to_json(ind.genes)) for ind in batch],
                    [[ind.descriptors[n] for n in self.measured] for ind in batch],
                    fates,
                )
            bar.update(len(batch))
            rate = (self.evaluations - start) / max(time.perf_counter() - t0, 1e-9)
            bar.set_postfix(
                elites=len(self.archive), best_m_per_min=f"{self.best_speed:.3g}", evals_per_s=f"{rate:.1f}"
            )
        bar.close()
        return self.best

    def elites(self) -> list[Elite]:
        """The archive's elites, fittest first (the older of equals first)."""
        return sorted(self.elites_by_id.values(), key=lambda e: (-e.fitness, e.id))

    @property
    def best(self) -> Elite:
        if not self.elites_by_id:
            raise RuntimeError("the archive is empty: run MAP-Elites first (or every robot failed)")
        return self.elites()[0]

    def simulate(self, individual: Individual | None = None, trial: int = 0, sample_every: float | None = None):
        """The whole episode (settling included) of `individual`'s robot (default: the best elite)."""
        individual = self.best if individual is None else individual
        return self.task.simulate(individual.robot, trial, sample_every)


CURVES = ("evaluations", "elites", "coverage", "qd_score", "best_speed")  # MapElites.curves: one value a batch
