"""The interface every genome offers the GA (thesis ch. 9.2.2)."""
from __future__ import annotations

from typing import Any, Callable

import numpy as np


class Genome:
    """A kind of genome: creates, varies and decodes gene sets; the gene sets themselves are plain values.

    Subclasses implement `random`, `crossover`, `mutate` and `decode`. Instances must be picklable: the GA
    sends them with every evaluation to its executor (possibly another process or machine).
    """

    def random(self, rng: np.random.Generator) -> Any:
        """A new random gene set."""
        raise NotImplementedError

    def crossover(self, a: Any, b: Any, rng: np.random.Generator) -> tuple[Any, Any]:
        """Two children of parents a and b (the parents are not modified)."""
        raise NotImplementedError

    def mutate(self, genes: Any, rng: np.random.Generator) -> Any:
        """A mutated copy of genes (every variation operator other than crossover: mutation, pruning, ...)."""
        raise NotImplementedError

    def decode(self, genes: Any) -> Any:
        """The phenotype the genes describe (a network, a robot, ...)."""
        raise NotImplementedError

    def evaluate(self, genes: Any, fitness: Callable[[Any], float]) -> float:
        """The fitness of genes. Robot genomes override this to simulate the robot first and give the
        trajectory to `fitness`; here the fitness reads the phenotype directly."""
        return float(fitness(self.decode(genes)))
