"""Fixed-length real-valued genomes with per-gene bounds (thesis ch. 9.2.2, Table 9.1)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from neubot.evolution.genome.base import Genome, register
from neubot.evolution.references import reference, resolve


@register("real")
class RealGenome(Genome):
    """Genes are a float64 array within [lower, upper].

    Operators, as in ch. 9.2.2 (GALib): uniform crossover that swaps each position with probability
    `p_crossover`; Gaussian mutation of each gene with probability `p_mutation`, standard deviation
    `sigma` times the gene's range, clipped to the bounds; pruning that sets each `prunable` gene to zero
    with probability `p_prune` (a pruned weight stays at zero half the time it is mutated, since the
    Gaussian step is clipped at the lower bound 0).

    decoder: genes -> phenotype (the identity when None). It must be picklable (a module-level function
    or a picklable callable object) for process or cluster executors.
    """

    def __init__(
        self,
        lower,
        upper,
        *,
        decoder: Callable[[np.ndarray], Any] | None = None,
        prunable=None,
        p_crossover: float = 0.5,
        p_mutation: float = 0.4,
        p_prune: float = 0.05,
        sigma: float = 0.1,
    ):
        self.lower = np.asarray(lower, dtype=float).copy()
        self.upper = np.asarray(upper, dtype=float).copy()
        if self.lower.ndim != 1 or self.lower.shape != self.upper.shape or self.lower.size == 0:
            raise ValueError("lower and upper must be 1-d arrays of the same, non-zero length")
        if not (np.all(np.isfinite(self.lower)) and np.all(np.isfinite(self.upper))):
            raise ValueError("bounds must be finite")
        if np.any(self.lower > self.upper):
            raise ValueError("every lower bound must be <= its upper bound")
        self.prunable = np.zeros(self.size, bool) if prunable is None else np.asarray(prunable, dtype=bool).copy()
        if self.prunable.shape != self.lower.shape:
            raise ValueError("prunable must have one flag per gene")
        if np.any(self.prunable & ((self.lower > 0) | (self.upper < 0))):
            raise ValueError("a prunable gene must admit 0 within its bounds")
        for name, p in (("p_crossover", p_crossover), ("p_mutation", p_mutation), ("p_prune", p_prune)):
            if not 0.0 <= p <= 1.0:
                raise ValueError(f"{name} must be in [0, 1], got {p}")
        if not sigma > 0:
            raise ValueError("sigma must be > 0")
        self.decoder = decoder
        self.p_crossover, self.p_mutation, self.p_prune, self.sigma = p_crossover, p_mutation, p_prune, sigma

    @property
    def size(self) -> int:
        return self.lower.size

    def check(self, genes) -> np.ndarray:
        g = np.asarray(genes, dtype=float)
        if g.shape != self.lower.shape:
            raise ValueError(f"expected {self.size} genes, got shape {g.shape}")
        return g

    def random(self, rng: np.random.Generator) -> np.ndarray:
        return rng.uniform(self.lower, self.upper)

    def crossover(self, a, b, rng: np.random.Generator, ops: list | None = None) -> tuple[np.ndarray, np.ndarray]:
        a, b = self.check(a), self.check(b)
        swap = rng.random(self.size) < self.p_crossover
        if ops is not None and swap.any():
            ops.append("crossover")
        return np.where(swap, b, a), np.where(swap, a, b)

    def mutate(self, genes, rng: np.random.Generator, ops: list | None = None) -> np.ndarray:
        g = self.check(genes).copy()
        hit = rng.random(self.size) < self.p_mutation
        step = rng.normal(0.0, self.sigma * (self.upper - self.lower))
        g[hit] += step[hit]
        np.clip(g, self.lower, self.upper, out=g)
        pruned = self.prunable & (rng.random(self.size) < self.p_prune)
        g[pruned] = 0.0
        if ops is not None:
            ops.extend(name for name, done in (("gaussian", hit.any()), ("prune", pruned.any())) if done)
        return g

    def operators(self) -> dict:
        """The operators' options, as the constructor takes them."""
        return {
            "p_crossover": self.p_crossover,
            "p_mutation": self.p_mutation,
            "p_prune": self.p_prune,
            "sigma": self.sigma,
        }

    def to_config(self) -> dict:
        return {
            "kind": self.kind,
            "lower": self.lower.tolist(),
            "upper": self.upper.tolist(),
            "prunable": self.prunable.tolist(),
            "decoder": None if self.decoder is None else reference(self.decoder, "decoder"),
            **self.operators(),
        }

    @classmethod
    def from_config(cls, config: dict) -> RealGenome:
        config = dict(config)
        decoder = config.pop("decoder", None)
        return cls(decoder=None if decoder is None else resolve(decoder, "decoder"), **config)

    def from_json(self, text: str) -> np.ndarray:
        return self.check(super().from_json(text))

    def brain(self, genes) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every gene is learned: (genes, lower, upper)."""
        return self.check(genes).copy(), self.lower.copy(), self.upper.copy()

    def with_brain(self, genes, x) -> np.ndarray:
        g = self.check(x).copy()
        if not np.all((g >= self.lower) & (g <= self.upper)):
            raise ValueError("the brain vector is outside the genome's bounds")
        return g

    def decode(self, genes):
        g = self.check(genes)
        return g.copy() if self.decoder is None else self.decoder(g)
