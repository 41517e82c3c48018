"""The interface every genome offers the GA (thesis ch. 9.2.2)."""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._types import is_real


def fitness_value(value) -> float:
    """A fitness function's result as a float; TypeError for anything but a real number (a str, None, an
    array, a bool). NaN and infinities pass: the GA ranks them last (see neubot.ga)."""
    if not is_real(value):
        raise TypeError(f"the fitness function returned {value!r} ({type(value).__name__}), not a real number")
    return float(value)


@dataclass(frozen=True)
class Outcome:
    """What one evaluation gave: the fitness, and for robots what the episode did (for the run store)."""

    fitness: float
    status: str = "ok"  # the episode's status ("ok", "stacked", "nan", "unstable", "broken")
    speed: float = math.nan  # net speed of the centre of mass over the evaluation [m/min]
    modules: int = 0  # modules of the robot (0: not a robot)


class Genome:
    """A kind of genome: creates, varies and decodes gene sets; the gene sets themselves are plain values.

    Subclasses implement `random`, `crossover`, `mutate` and `decode`. Instances must be picklable: the GA
    sends them with every evaluation to its executor (possibly another process or machine).
    """

    def random(self, rng: np.random.Generator) -> Any:
        """A new random gene set."""
        raise NotImplementedError

    def crossover(self, a: Any, b: Any, rng: np.random.Generator, ops: list | None = None) -> tuple:
        """One or two children of parents a and b (the parents are not modified). `ops`, when given, is a
        list to append the names of the operators that acted to (the run store keeps them)."""
        raise NotImplementedError

    def mutate(self, genes: Any, rng: np.random.Generator, ops: list | None = None) -> Any:
        """A mutated copy of genes (every variation operator other than crossover: mutation, pruning, ...);
        `ops` as for crossover."""
        raise NotImplementedError

    def decode(self, genes: Any) -> Any:
        """The phenotype the genes describe (a network, a robot, ...)."""
        raise NotImplementedError

    def evaluate(self, genes: Any, fitness: Callable[[Any], float]) -> float:
        """The fitness of genes. Robot genomes override this to simulate the robot first and give the
        trajectory to `fitness`; here the fitness reads the phenotype directly."""
        return fitness_value(fitness(self.decode(genes)))

    def assess(self, genes: Any, fitness: Callable[[Any], float]) -> Outcome:
        """The fitness of genes and what else the evaluation saw (the GA calls this)."""
        return Outcome(self.evaluate(genes, fitness))

    def to_json(self, genes: Any) -> str:
        """Genes as JSON, for the run store (arrays as lists; floats written exactly)."""
        return json.dumps(np.asarray(genes).tolist() if isinstance(genes, np.ndarray) else genes)

    def from_json(self, text: str) -> Any:
        """The genes to_json wrote (a resumed run rebuilds its population from them)."""
        return json.loads(text)
