"""The genetic algorithm of thesis ch. 9.2.2 (Table 9.1), reused unchanged in ch. 10 and 11.

Steady-state scheme: N individuals; each generation C children are made (two parents by tournament,
the genome's crossover, then its mutation), evaluated, and the C worst of parents + children are dropped.
Everything random is drawn in this process from one seeded numpy Generator, and evaluations are
collected in submission order, so a seed gives a bit-identical history whatever the executor.
"""
from __future__ import annotations

import math
from concurrent.futures import Future
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .genome.base import Genome


class SerialExecutor:
    """The default executor: runs each submitted call at once, in this process."""

    def submit(self, fn, /, *args, **kwargs) -> Future:
        future: Future = Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except Exception as exc:  # handed back through the future, as a pool would
            future.set_exception(exc)
        return future


def _evaluate(genome: Genome, genes: Any, fitness: Callable) -> float:
    """The unit of work sent to executors: module-level so that it pickles."""
    return genome.evaluate(genes, fitness)


@dataclass(eq=False)
class Individual:
    genes: Any
    fitness: float
    genome: Genome = field(repr=False)

    @property
    def phenotype(self):
        """The decoded object (e.g. a LeakyNetwork), built on each access."""
        return self.genome.decode(self.genes)

    @property
    def robot(self):
        """The decoded Robot, for robot genomes (neubot.genome.robots)."""
        from .robot import Robot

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


def _rank_key(fitness: float) -> float:
    return fitness if math.isfinite(fitness) else -math.inf  # NaN or inf fitness: never selected first


class GA:
    """GA(genome, fitness, population=100, children=50, seed=None, executor=None, tournament=2, progress=True)

    genome: a neubot.genome.Genome; fitness: any callable, given what genome.evaluate passes it (the
    decoded phenotype by default). executor: anything with concurrent.futures' submit() (a
    ProcessPoolExecutor, a dask.distributed Client, ...); genome and fitness must then be picklable.
    tournament: parents are the fittest of `tournament` individuals drawn at random (the thesis does not
    name its GALib selector; binary tournament is insensitive to the scale of the fitness products).
    store: a path; after every generation the run is saved there (neubot.store.RunStore), and
    GA.resume(path) continues it exactly. The file must not hold a run already.
    """

    def __init__(self, genome: Genome, fitness: Callable, population: int = 100, children: int = 50,
                 seed: int | None = None, executor=None, tournament: int = 2, progress: bool = True,
                 store=None):
        if not isinstance(genome, Genome):
            raise TypeError("genome must be a neubot.genome.Genome")
        if not callable(fitness):
            raise TypeError("fitness must be callable")
        if population < 2 or children < 1:
            raise ValueError("need population >= 2 and children >= 1")
        if tournament < 1:
            raise ValueError("tournament size must be >= 1")
        self.genome, self.fitness = genome, fitness
        self.population_size, self.children = int(population), int(children)
        self.tournament, self.progress = int(tournament), progress
        self.executor = executor if executor is not None else SerialExecutor()
        self.rng = np.random.default_rng(seed)
        self.population: list[Individual] = []
        self.history = History()
        self.generation = 0
        self.store = None
        if store is not None:
            from .store import RunStore

            self.store = RunStore(store)
            if self.store.generations():
                raise ValueError(f"{store}: holds a run already; continue it with GA.resume({str(store)!r})")
            self.store.save_setup({"genome": genome, "fitness": fitness, "population": self.population_size,
                                   "children": self.children, "tournament": self.tournament})

    @classmethod
    def resume(cls, store, executor=None, progress: bool = True) -> "GA":
        """The GA saved in `store`, at its last stored generation; run() continues it as if it had not
        stopped (same random stream, same population)."""
        from .store import RunStore

        if not Path(store).exists():
            raise FileNotFoundError(f"{store}: no such GA store")
        saved = RunStore(store)
        setup = saved.load_setup()
        ga = cls(setup["genome"], setup["fitness"], setup["population"], setup["children"],
                 executor=executor, tournament=setup["tournament"], progress=progress)
        ga.generation, rng_state, population = saved.last_generation()
        ga.rng.bit_generator.state = rng_state
        ga.population = [Individual(g, f, ga.genome) for g, f in population]
        best, mean = saved.history()
        ga.history = History(np.array(best, dtype=float), np.array(mean, dtype=float))
        ga.store = saved
        return ga

    def _checkpoint(self) -> None:
        if self.store is not None:
            self.store.save_generation(self.generation, float(self.history.best[-1]),
                                       float(self.history.mean[-1]), self.rng.bit_generator.state,
                                       [(ind.genes, ind.fitness) for ind in self.population])

    def _evaluate_all(self, genes: list) -> list[Individual]:
        futures = [self.executor.submit(_evaluate, self.genome, g, self.fitness) for g in genes]
        return [Individual(g, float(f.result()), self.genome) for g, f in zip(genes, futures)]

    def _select(self) -> Individual:
        picks = self.rng.integers(len(self.population), size=self.tournament)
        return max((self.population[i] for i in picks), key=lambda ind: _rank_key(ind.fitness))

    def _offspring(self) -> list:
        kids: list = []
        while len(kids) < self.children:
            a, b = self._select(), self._select()
            for child in self.genome.crossover(a.genes, b.genes, self.rng):
                kids.append(self.genome.mutate(child, self.rng))
        return kids[: self.children]

    def _keep_best(self, individuals: list[Individual]) -> None:
        # Stable sort: among equal fitnesses the older individual (listed first) survives.
        order = sorted(range(len(individuals)), key=lambda i: -_rank_key(individuals[i].fitness))
        self.population = [individuals[i] for i in order[: self.population_size]]
        self.history.append(np.array([ind.fitness for ind in self.population]))

    def initialise(self) -> None:
        """Create and evaluate the random initial population (run() calls it when needed)."""
        genes = [self.genome.random(self.rng) for _ in range(self.population_size)]
        self._keep_best(self._evaluate_all(genes))
        self._checkpoint()

    def run(self, generations: int) -> Individual:
        """Run `generations` more generations (continuing any earlier run); returns the best individual."""
        if generations < 0:
            raise ValueError("generations must be >= 0")
        if not self.population:
            self.initialise()
        from tqdm import tqdm  # here, not at import. (tqdm.auto wants ipywidgets in notebooks, and warns)

        bar = tqdm(range(generations), desc="GA", disable=not self.progress)
        for _ in bar:
            self._keep_best(self.population + self._evaluate_all(self._offspring()))
            self.generation += 1
            self._checkpoint()
            bar.set_postfix(best=f"{self.history.best[-1]:.4g}", mean=f"{self.history.mean[-1]:.4g}")
        return self.best

    @property
    def best(self) -> Individual:
        if not self.population:
            raise RuntimeError("the GA has not run yet")
        return self.population[0]
