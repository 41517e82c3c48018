"""The genetic algorithm of thesis ch. 9.2.2 (Table 9.1), reused unchanged in ch. 10 and 11 (11.2).

Steady-state scheme: N individuals; each generation C children are made (two parents by selection, the
genome's crossover, then its mutation), evaluated, and the C worst of parents + children are dropped.
Everything random is drawn in this process from one seeded numpy Generator, and evaluations are
collected in submission order, so a seed gives a bit-identical history whatever the executor and however
many workers it has. With lifetime learning (neubot.Learning) the unit of work is a body's whole learning
loop, seeded by a seed drawn for each child here (neubot.evolution.learning).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Future
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from neubot._warnings import warn
from neubot.evolution.genome.base import Genome, genome_from_config
from neubot.evolution.genome.real import RealGenome
from neubot.evolution.learning import Learned, Learning, assess, chosen, learn, unlearned
from neubot.evolution.references import reference, resolve
from neubot.evolution.selection import SELECTIONS
from neubot.evolution.selection import weights as selection_weights
from neubot.evolution.store import RunStore
from neubot.model.robot import Robot
from neubot.sim.task import Outcome, Task


class EvaluationError(RuntimeError):
    """An evaluation raised; the message names the generation and the individual, the cause is chained."""


class SerialExecutor:
    """The default executor: runs each submitted call at once, in this process."""

    def submit(self, fn, /, *args, **kwargs) -> Future:
        future: Future = Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except Exception as exc:  # handed back through the future, as a pool would
            future.set_exception(exc)
        return future


@dataclass(eq=False)
class Individual:
    """One evaluated gene set. id: its number in the run (0, 1, ... in order of creation); parents: the
    ids it was made from; ops: the operators that made it; outcome: what its evaluation saw; learning: its
    body's learning loop (neubot.Learning; None without), whose best trial gave the fitness and outcome."""

    genes: Any
    fitness: float
    genome: Genome = field(repr=False)
    id: int = -1
    generation: int = 0
    parents: tuple = ()
    ops: tuple = ()
    outcome: Outcome | None = field(default=None, repr=False)
    learning: Learned | None = field(default=None, repr=False)

    @property
    def scored_genes(self):
        """The genes whose evaluation gave the fitness: `genes`, or after learning the learned brain on this
        body (the same as `genes` when Lamarckian; Baldwinian learning keeps the inherited `genes`)."""
        return self.genes if self.learning is None else self.genome.with_brain(self.genes, self.learning.brain)

    @property
    def phenotype(self):
        """The decoded object (e.g. a LeakyNetwork) of scored_genes, built on each access."""
        return self.genome.decode(self.scored_genes)

    @property
    def robot(self) -> Robot:
        """The decoded Robot, for robot genomes (neubot.evolution.genome.robots)."""
        phenotype = self.phenotype
        if not isinstance(phenotype, Robot):
            raise AttributeError(f"this genome decodes to a {type(phenotype).__name__}, not a Robot")
        return phenotype


@dataclass
class History:
    """Best and mean fitness of the population after each generation (index 0: the initial population)."""

    best: np.ndarray = field(default_factory=lambda: np.empty(0))
    mean: np.ndarray = field(default_factory=lambda: np.empty(0))

    def append(self, fitnesses: np.ndarray) -> None:
        finite = fitnesses[np.isfinite(fitnesses)]
        self.best = np.append(self.best, finite.max() if finite.size else np.nan)
        self.mean = np.append(self.mean, finite.mean() if finite.size else np.nan)


def breeding(genome: Genome, rng: np.random.Generator, parents: Callable, n: int) -> Iterator[tuple[Any, tuple, tuple]]:
    """n children as (genes, parent ids, operator names), given as they are made: two parents from
    parents(), the genome's crossover, then its mutation of each child (the GA's step, and MAP-Elites'
    from its archive). Both children of a crossover are mutated before the first is given, the last
    one too when only one is needed, so the draws are the same however the children are taken."""
    given = 0
    while given < n:
        a, b = parents()
        ops: list = []
        kids = []
        for child in genome.crossover(a.genes, b.genes, rng, ops=ops):
            child_ops = list(ops)
            kids.append((genome.mutate(child, rng, ops=child_ops), (a.id, b.id), tuple(child_ops)))
        for kid in kids[: n - given]:
            given += 1
            yield kid


def breed(genome: Genome, rng: np.random.Generator, parents: Callable, n: int) -> list[tuple[Any, tuple, tuple]]:
    """breeding()'s n children, in a list."""
    return list(breeding(genome, rng, parents, n))


def collect(futures: list, describe: Callable[[int], str]) -> list:
    """Every future's result, in submission order (GA generations and MAP-Elites batches). One that raised
    becomes an EvaluationError that begins with describe(k); on any error (Ctrl-C included) the futures not
    yet started are cancelled, so that the executor stops soon."""
    out = []
    try:
        for k, future in enumerate(futures):
            try:
                out.append(future.result())
            except Exception as e:
                raise EvaluationError(f"{describe(k)}: {type(e).__name__}: {e}") from e
    except BaseException:
        for f in futures:
            f.cancel()
        raise
    return out


def _rank_key(fitness: float) -> float:
    return fitness if math.isfinite(fitness) else -math.inf  # NaN or inf fitness: never selected first


class GA:
    """GA(genome, task=None, fitness=..., population=100, children=50, seed=None, executor=None,
    tournament=2, progress=True, store=None, selection="tournament", initial=())

    genome: a neubot.evolution.genome.Genome; task: the neubot.Task its robots are evaluated by (None: the
    genome's default_task(); that is None for genomes whose phenotype is not a robot); fitness: any
    callable, given the scored trajectory (task.evaluate), or the decoded phenotype when there is no task.
    executor: anything with concurrent.futures' submit() (a ThreadPoolExecutor: robot episodes release the GIL; a
    ProcessPoolExecutor; a dask.distributed Client for a cluster, which also runs again the episodes of a
    worker that dies); genome and fitness must then be picklable.
    selection: how parents are drawn: "tournament", "roulette" (ch. 11.2 read literally), "scaled_roulette"
      (GAlib's, as the thesis ran it: linear scaling, multiplier 1.2) or "rank" (neubot.evolution.selection).
    store: a path; after every generation the run is saved there (neubot.evolution.store.RunStore) with every
    individual evaluated, and GA.resume(path) continues it exactly. The file must not hold a run already.
    initial: gene sets to start from (incremental evolution: e.g. a gait evolved before, for a genome that
    adds genes to it), at most `population`; they are the first members of the initial population, which
    the genome's random gene sets complete (drawn as without them, so initial=() is the run as before).
    They are evaluated and stored like the random ones (generation 0, ops ("initial",)); each is read
    back through the genome's to_json/from_json and decoded first, and a gene set the genome refuses
    (wrong length, outside a real genome's bounds, ...) is a ValueError naming its index.
    learning: a neubot.Learning: each new body's brain is tuned for learning.budget trials before its
    fitness is recorded (neubot.evolution.learning); every trial is stored (the store's learning_trials).
    An individual that learns costs budget simulations: `evaluations` counts individuals, `simulations`
    episodes (trials).
    """

    def __init__(
        self,
        genome: Genome,
        task: Task | None = None,
        fitness: Callable | None = None,
        population: int = 100,
        children: int = 50,
        seed: int | None = None,
        executor=None,
        tournament: int = 2,
        progress: bool = True,
        store=None,
        selection: str = "tournament",
        initial=(),
        learning: Learning | None = None,
    ):
        if not isinstance(genome, Genome):
            raise TypeError("genome must be a neubot.evolution.genome.Genome")
        if task is not None and not isinstance(task, Task):
            raise TypeError(
                f"task must be a neubot.Task or None, got {type(task).__name__} (GA(genome, task, fitness, ...))"
            )
        if not callable(fitness):
            raise TypeError("fitness must be callable")
        if population < 2 or children < 1:
            raise ValueError("need population >= 2 and children >= 1")
        if tournament < 1:
            raise ValueError("tournament size must be >= 1")
        if selection not in SELECTIONS:
            raise ValueError(f"selection must be one of {SELECTIONS}, got {selection!r}")
        if learning is not None and not isinstance(learning, Learning):
            raise TypeError(f"learning must be a neubot.Learning or None, got {type(learning).__name__}")
        if learning is not None and type(genome).brain is Genome.brain:
            raise TypeError(f"{type(genome).__name__} has no brain genes to learn (TreeGenome and RealGenome have)")
        if task is None:
            task = genome.default_task()  # None for genomes whose phenotype is not a robot
        self.learning = learning
        self.genome, self.task, self.fitness = genome, task, fitness
        self.population_size, self.children = int(population), int(children)
        self.initial = self._accepted(list(initial))
        self.tournament, self.progress, self.selection = int(tournament), progress, selection
        self.executor = executor if executor is not None else SerialExecutor()
        self.rng = np.random.default_rng(seed)
        self.population: list[Individual] = []
        self.history = History()
        self.generation = 0
        self.evaluations = 0  # individuals evaluated so far; the next one gets this id
        self.simulations = 0  # episodes run for them: one an individual, or its learning loop's trials
        self.nonfinite = 0  # fitness values that were NaN or +inf (ranked last)
        self._unrecorded: list[Individual] = []  # members not yet in the store's individuals table
        self.store: RunStore | None = None
        if store is not None:
            setup = {
                "genome": genome.to_config(),
                "task": None if task is None else task.to_dict(),
                "fitness": reference(fitness, "fitness function"),
                "population": self.population_size,
                "children": self.children,
                "tournament": self.tournament,
                "selection": selection,
                "rng": self.rng.bit_generator.state,  # a store stopped before generation 0 starts from it
                "initial": [genome.to_json(g) for g in self.initial],
            }
            if learning is not None:  # only then: the setups of other runs stay as they were
                setup["learning"] = learning.to_dict()
            self.store = RunStore(store)
            if self.store.generations():
                raise ValueError(f"{store}: holds a run already; continue it with GA.resume({str(store)!r})")
            if learning is not None:
                self.store.add_learning()
            self.store.save_setup(setup)

    def _accepted(self, initial: list) -> list:
        """The initial gene sets as the store will give them back; ValueError for one the genome refuses."""
        if len(initial) > self.population_size:
            raise ValueError(f"{len(initial)} initial gene sets for a population of {self.population_size}")
        out = []
        for k, genes in enumerate(initial):
            try:
                genes = self.genome.from_json(self.genome.to_json(genes))
                if isinstance(self.genome, RealGenome) and not np.all(
                    (genes >= self.genome.lower) & (genes <= self.genome.upper)
                ):
                    raise ValueError("outside the genome's bounds")
                self.genome.decode(genes)
            except Exception as e:
                raise ValueError(f"initial[{k}]: the genome refuses these genes ({type(e).__name__}: {e})") from e
            out.append(genes)
        return out

    @classmethod
    def resume(cls, store, executor=None, progress: bool = True, read_only: bool = False) -> GA:
        """The GA saved in `store`, at its last stored generation; run() continues it as if it had not
        stopped (same random stream, same population); a store stopped before its generation 0 was
        committed makes it again. Its stored generations and setup are checked first
        (neubot.evolution.store). read_only: to look at a run, even one that another process is writing; run()
        then refuses to go on."""
        if not Path(store).exists():
            raise FileNotFoundError(f"{store}: no such GA store")
        saved = RunStore(store, writer=not read_only)
        try:
            saved.verify()  # readers too: a damaged store gives an error, never another best robot
        except BaseException:
            saved.close()
            raise
        setup = saved.load_setup()
        if setup.get("method", "ga") != "ga":  # e.g. "map_elites": neubot.MapElites.resume reads it
            saved.close()
            raise ValueError(f"{store}: a {setup['method']} run, not a GA's: neubot.MapElites.resume reads it")
        try:
            genome = genome_from_config(setup["genome"])
            task = None if setup["task"] is None else Task.from_dict(setup["task"])
            fitness = resolve(setup["fitness"], "fitness function")
            learning = Learning.from_dict(setup["learning"]) if "learning" in setup else None
        except (TypeError, ValueError, KeyError) as e:
            saved.close()
            raise ValueError(f"{store}: the stored run cannot be rebuilt here ({type(e).__name__}: {e})") from None
        ga = cls(
            genome,
            task,
            fitness,
            setup["population"],
            setup["children"],
            executor=executor,
            tournament=setup["tournament"],
            progress=progress,
            selection=setup.get("selection", "tournament"),
            learning=learning,
        )
        ga.store = saved
        if not saved.generations():  # stopped while making generation 0: run() makes it again
            ga.rng.bit_generator.state = setup["rng"]
            ga.initial = [ga.genome.from_json(g) for g in setup["initial"]]
            return ga
        ga.generation, rng_state, population = saved.last_generation(ga.genome.from_json)
        ga.rng.bit_generator.state = rng_state
        ga.population = [Individual(genome=ga.genome, **fields) for fields in population]
        if learning is not None:  # the learning loops of the population's bodies (their learned brains)
            loops = saved.learned([ind.id for ind in ga.population])
            for ind in ga.population:
                ind.learning = loops[ind.id]
        ga.evaluations, ga.simulations = saved.evaluations(), saved.simulations()
        best, mean = saved.history()
        ga.history = History(np.array(best, dtype=float), np.array(mean, dtype=float))
        return ga

    def _checkpoint(self, new: list[Individual]) -> None:
        if self.store is not None:
            self.store.save_generation(
                self.generation,
                float(self.history.best[-1]),
                float(self.history.mean[-1]),
                self.rng.bit_generator.state,
                [(ind.id, ind.fitness) for ind in self.population],
                [(ind, self.genome.to_json(ind.genes)) for ind in self._unrecorded + new],
            )
            self._unrecorded = []

    def _evaluate_all(self, bred: Iterable[tuple[Any, tuple, tuple]]) -> list[Individual]:
        """Evaluate (genes, parents, ops) triples through the executor; Individuals in submission order.

        Without learning each child is submitted as it comes from `bred` (GA._offspring's breeding), so
        the workers evaluate the first children while the others are made. A fitness that raises stops
        the generation with an error naming the individual; one that gives NaN or +inf ranks that
        individual last (as a failed episode's -inf does), is counted in `nonfinite` and warned about
        once per GA. Futures not yet started are cancelled on any error (Ctrl-C included), so that the
        executor stops soon."""
        made: list[tuple[Any, tuple, tuple]] = []

        def describe(k: int) -> str:
            parents = made[k][1]
            of = f" (child of {parents[0]} and {parents[1]})" if len(parents) == 2 else ""
            return f"generation {self.generation}, individual {self.evaluations + k}{of}"

        def submitted(items: Iterable[tuple[Any, tuple, tuple]]) -> list[Future]:
            futures: list[Future] = []
            try:
                for genes, _, _ in items:
                    futures.append(self.executor.submit(assess, self.genome, self.task, genes, self.fitness))
            except BaseException:  # breeding raised, or Ctrl-C: what was submitted must not run on
                for f in futures:
                    f.cancel()
                raise
            return futures

        def kept(items: Iterable[tuple[Any, tuple, tuple]]) -> Iterator[tuple[Any, tuple, tuple]]:
            for item in items:
                made.append(item)
                yield item

        if self.learning is None:
            results = collect(submitted(kept(bred)), describe)
        else:  # one seed a body, drawn here after every child: the loops' trials are the same on any executor
            made.extend(bred)
            seeds = [int(seed) for seed in self.rng.integers(2**63, size=len(made))]
            learning = self.learning

            def loop_of(k: int, first: Outcome | None = None) -> Future:
                args = (self.genome, self.task, made[k][0], self.fitness, learning, seeds[k], first)
                return self.executor.submit(learn, *args)

            if learning.share == 1:
                results = collect([loop_of(k) for k in range(len(made))], describe)
            else:  # every body's inherited brain first, then the loops of the best (Learning.share)
                firsts = collect(submitted(made), describe)
                results = [unlearned(self.genome, g, first) for (g, _, _), first in zip(made, firsts)]
                learners = chosen(firsts, learning)
                loops = collect([loop_of(k, firsts[k]) for k in learners], lambda i: describe(learners[i]))
                for k, loop in zip(learners, loops):
                    results[k] = loop

        out = []
        for k, ((genes, parents, ops), result) in enumerate(zip(made, results)):
            ident = self.evaluations + k
            loop = result if isinstance(result, Learned) else None
            outcome = result if loop is None else loop.outcome
            if loop is not None and self.learning is not None and self.learning.mode == "lamarckian":
                genes = self.genome.with_brain(genes, loop.brain)  # the learned brain is inherited
            fitness = float(outcome.fitness)
            if math.isnan(fitness) or fitness == math.inf:
                self._nonfinite(fitness, ident)
            out.append(Individual(genes, fitness, self.genome, ident, self.generation, parents, ops, outcome, loop))
            self.simulations += 1 if loop is None else len(loop.trials)
        self.evaluations += len(out)
        return out

    def _nonfinite(self, fitness: float, ident: int) -> None:
        if not self.nonfinite:
            warn(
                f"the fitness function returned {fitness} for individual {ident} (generation "
                f"{self.generation}); such individuals rank last (counted in GA.nonfinite; warned once)",
                RuntimeWarning,
            )
        self.nonfinite += 1

    def _selection_weights(self) -> np.ndarray | None:
        """The draw's probabilities over the population (best first), None for a tournament."""
        return selection_weights(self.selection, [ind.fitness for ind in self.population])

    def _select(self, weights: np.ndarray | None) -> Individual:
        if weights is not None:
            return self.population[int(self.rng.choice(len(self.population), p=weights))]
        picks = self.rng.integers(len(self.population), size=self.tournament)
        return max((self.population[i] for i in picks), key=lambda ind: _rank_key(ind.fitness))

    def _offspring(self) -> Iterator[tuple[Any, tuple, tuple]]:
        """The children of this generation, as they are made: (genes, parent ids, operator names)."""
        weights = self._selection_weights()
        return breeding(self.genome, self.rng, lambda: (self._select(weights), self._select(weights)), self.children)

    def _keep_best(self, individuals: list[Individual]) -> None:
        # Stable sort: among equal fitnesses the older individual (listed first) survives.
        order = sorted(range(len(individuals)), key=lambda i: -_rank_key(individuals[i].fitness))
        self.population = [individuals[i] for i in order[: self.population_size]]
        self.history.append(np.array([ind.fitness for ind in self.population]))

    def initialise(self) -> None:
        """Create and evaluate the initial population, `initial` then random gene sets (run() calls it when
        needed); if it fails, the GA is as before and calling it again makes the same population."""
        state = self.rng.bit_generator.state
        try:
            made = [(genes, (), ("initial",)) for genes in self.initial]
            made += [
                (self.genome.random(self.rng), (), ("random",)) for _ in range(self.population_size - len(self.initial))
            ]
            new = self._evaluate_all(made)
            self._keep_best(new)
            self._checkpoint(new)
        except BaseException:
            if not self._committed():
                self.rng.bit_generator.state, self.population, self.history = state, [], History()
                self.evaluations = self.simulations = 0
            raise

    def _committed(self) -> bool:
        """Whether the store holds the generation being made: an interrupt that lands just after the commit
        leaves it done, on disk and here, so that memory and store never disagree."""
        if self.store is not None and self.store.holds(self.generation):
            self._unrecorded = []
            return True
        return False

    def run(self, generations: int) -> Individual:
        """Run `generations` more generations (continuing any earlier run); returns the best individual."""
        if generations < 0:
            raise ValueError("generations must be >= 0")
        if self.store is not None and not self.store.writer:
            raise ValueError(f"{self.store.path}: this GA was resumed read-only; GA.resume(path) to continue it")
        if not self.population:
            self.initialise()
        from tqdm import tqdm  # here, not at import. (tqdm.auto wants ipywidgets in notebooks, and warns)

        bar = tqdm(range(generations), desc="GA", unit="gen", disable=not self.progress)
        t0 = time.perf_counter()
        for done, _ in enumerate(bar, start=1):
            before = (
                self.generation,
                self.evaluations,
                self.simulations,
                self.rng.bit_generator.state,
                self.population,
            )
            try:
                self.generation += 1
                new = self._evaluate_all(self._offspring())
                self._keep_best(self.population + new)
                self._checkpoint(new)
            except BaseException:
                if self._committed():
                    raise
                # A generation that did not finish (a fitness raised, Ctrl-C, a lost executor) leaves no
                # trace: run() again repeats it from the same random state, as a resume from the store would.
                self.generation, self.evaluations, self.simulations, self.rng.bit_generator.state, self.population = (
                    before
                )
                if len(self.history.best) > self.generation + 1:
                    self.history.best, self.history.mean = (self.history.best[:-1], self.history.mean[:-1])
                raise
            rate = self.children * done / max(time.perf_counter() - t0, 1e-9)
            bar.set_postfix(
                best=f"{self.history.best[-1]:.4g}", mean=f"{self.history.mean[-1]:.4g}", evals_per_s=f"{rate:.1f}"
            )
        return self.best

    def simulate(self, individual: Individual | None = None, trial: int = 0, sample_every: float | None = None):
        """The whole episode (settling included) of `individual`'s robot (default: the best) in `trial` of
        the task, sampled every `sample_every` s (default: the task's, what the fitness saw)."""
        if self.task is None:
            raise ValueError("this GA has no task: its phenotypes are not robots")
        individual = self.best if individual is None else individual
        return self.task.simulate(individual.robot, trial, sample_every)

    @property
    def best(self) -> Individual:
        if not self.population:
            raise RuntimeError("the GA has not run yet")
        return self.population[0]
