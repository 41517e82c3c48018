"""The interface every genome offers the GA (thesis ch. 9.2.2)."""

from __future__ import annotations

import json
from typing import Any

import numpy as np


class Genome:
    """A kind of genome: creates, varies and decodes gene sets; the gene sets themselves are plain values.

    Subclasses implement `random`, `crossover`, `mutate` and `decode`. Instances must be picklable: the GA
    sends them with every evaluation to its executor (possibly another process or machine).
    """

    kind = ""  # the name to_config gives it (set by @register)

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

    def brain(self, genes: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(x, lower, upper): the genes lifetime learning tunes (neubot.Learning), those of the brain on
        this body, as a real vector within its bounds. with_brain writes such a vector back."""
        raise TypeError(f"{type(self).__name__} has no brain genes to learn (TreeGenome and RealGenome have)")

    def with_brain(self, genes: Any, x) -> Any:
        """A copy of genes with the brain genes of `x` (as brain() lists them); with_brain(g, brain(g)[0])
        equals g. ValueError for a vector of the wrong length or outside the bounds."""
        raise TypeError(f"{type(self).__name__} has no brain genes to learn (TreeGenome and RealGenome have)")

    def default_task(self):
        """The neubot.Task a GA evaluates this genome's robots by when it is given none; None for genomes
        whose phenotype is not a robot (the fitness then reads the phenotype itself)."""
        return None

    def to_config(self) -> dict:
        """The genome's options as plain data (JSON), {"kind": ..., ...}: the run store keeps it, and
        genome_from_config builds the same genome from it."""
        raise TypeError(f"{type(self).__name__} cannot be stored: it has no to_config()")

    def to_json(self, genes: Any) -> str:
        """Genes as JSON, for the run store (arrays as lists; floats written exactly)."""
        return json.dumps(np.asarray(genes).tolist() if isinstance(genes, np.ndarray) else genes)

    def from_json(self, text: str) -> Any:
        """The genes to_json wrote (a resumed run rebuilds its population from them); ValueError naming
        the genome for text that is not JSON."""
        try:
            return json.loads(text)
        except (TypeError, ValueError) as e:
            raise ValueError(f"{type(self).__name__} genes are not JSON ({e})") from None


KINDS: dict[str, Any] = {}  # "kind" of to_config -> the genome class (each registers itself)


def register(kind: str):
    """Class decorator: the genome class whose to_config() says `kind`, for genome_from_config."""

    def add(cls):
        cls.kind = kind
        KINDS[kind] = cls
        return cls

    return add


def genome_from_config(config: dict) -> Genome:
    """The genome a to_config() dict describes; ValueError naming the kind or the option it refuses."""
    config = dict(config)
    kind = config.pop("kind", None)
    if kind not in KINDS:
        raise ValueError(f"genome kind must be one of {sorted(KINDS)}, got {kind!r}")
    return KINDS[kind].from_config(config)
