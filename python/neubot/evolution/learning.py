"""The units of work the GA sends to its executors: one evaluation (`assess`), or a body's whole lifetime
learning loop (`learn`: issue 22, beyond the thesis, as Revolve2's and ARIEL's learning loops do).

Lifetime learning: before a new body's fitness is recorded, the genes of its brain (TreeGenome.brain: the
drives, the joints' offsets, the oscillators' ranges) are tuned by CMA-ES (the `cma` package, the optional
extra neubot[learning]) for `budget` evaluations; the fitness recorded is the best found. "lamarckian"
writes the learned brain back into the individual's genes, so its children inherit it; "baldwinian" keeps
the inherited genes and records only the fitness (and which brain reached it).

The loop, per body: trial 0 evaluates the inherited brain as it is (so learning never records less than
the body without it, and budget 1 is the plain GA's evaluation); then CMA-ES, started at the inherited
brain, proposes the others, `popsize` at a time, until `budget` trials are made (the last generation is
cut to the budget and not told). CMA-ES runs on the brain scaled to [0, 1] per gene (each gene's bounds),
so sigma0 is a fraction of every gene's range whatever its unit. A body that learns costs exactly
`budget` simulations (trials) whatever happens in them.

`share` below 1 learns only the most promising bodies: every new body of a generation is first evaluated
with its inherited brain, and only the best ceil(share x n) of them by that fitness (`chosen`) go on to
learn; the others keep their single trial. Why: in set 1's runs (2026-12-24, 25 trials a body) the
inherited brain's fitness ranks the bodies as their learned fitness does (Spearman 0.74-0.80), and 83-92 %
of the best tenth after learning were in the better half before it, so most of the budget that every
body's learning spends goes to bodies that end where they began, below the population.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields
from typing import Any

import numpy as np

from neubot._types import is_finite_real, is_int
from neubot.sim.task import Outcome, Task, fitness_value

MODES = ("lamarckian", "baldwinian")


def assess(genome, task: Task | None, genes: Any, fitness: Callable) -> Outcome:
    """One evaluation (module-level, so that it pickles): decode, then let the task evaluate the robot, or
    (no task: a phenotype that is not a robot) the fitness read the phenotype."""
    phenotype = genome.decode(genes)
    if task is None:
        return Outcome(fitness_value(fitness(phenotype)))
    return task.evaluate(phenotype, fitness)


@dataclass(frozen=True)
class Learning:
    """Learning(budget=25, mode="lamarckian", sigma0=0.2, popsize=None, share=1.0): lifetime learning for
    nb.GA.

    budget: trials (simulations) per body that learns, the inherited brain's among them (1: no learning);
    mode: "lamarckian" (learned brain written back into the genes) or "baldwinian" (only the fitness);
    sigma0: CMA-ES's initial step, as a fraction of each brain gene's range (0, 1];
    popsize: CMA-ES's samples per generation (None: cma's default, 4 + 3 ln n for n brain genes; for
      CMA-ES to adapt at all the budget should hold a few generations: budget >= 1 + 2 popsize);
    share: the part of each generation's new bodies that learn, the best by their inherited brain's
      fitness, at least one (0, 1]; the others cost one simulation (1: every body, as before)."""

    budget: int = 25
    mode: str = "lamarckian"
    sigma0: float = 0.2
    popsize: int | None = None
    share: float = 1.0

    def __post_init__(self):
        if not (is_int(self.budget) and self.budget >= 1):
            raise ValueError(f"Learning: budget must be a whole number >= 1 (trials per body), got {self.budget!r}")
        if self.mode not in MODES:
            raise ValueError(f"Learning: mode must be one of {MODES}, got {self.mode!r}")
        if not (is_finite_real(self.sigma0) and 0 < self.sigma0 <= 1):
            raise ValueError(
                f"Learning: sigma0 must be in (0, 1] (a fraction of each gene's range), got {self.sigma0!r}"
            )
        if self.popsize is not None and not (is_int(self.popsize) and self.popsize >= 2):
            raise ValueError(f"Learning: popsize must be None or a whole number >= 2, got {self.popsize!r}")
        if not (is_finite_real(self.share) and 0 < self.share <= 1):
            raise ValueError(
                f"Learning: share must be in (0, 1] (the part of the bodies that learn), got {self.share!r}"
            )

    def learners(self, n: int) -> int:
        """How many of n new bodies learn: ceil(share x n), at least one. (The product is rounded to 9
        places first: 0.3 x 10 is 3.0000000000000004 in floating point, and 3 bodies are meant.)"""
        return max(1, math.ceil(round(self.share * n, 9)))

    def to_dict(self) -> dict:
        d = asdict(self)
        if self.share == 1:  # every body learns: kept as the stores of before had it
            del d["share"]
        return d

    @classmethod
    def from_dict(cls, d: dict) -> Learning:
        """The Learning of a to_dict() dict or of a run file's [learning] table; ValueError naming an
        unknown key."""
        if not isinstance(d, dict):
            raise ValueError(f"Learning: expected a table of options, got {d!r}")
        known = [f.name for f in fields(cls)]
        unknown = sorted(set(d) - set(known))
        if unknown:
            raise ValueError(f"Learning: unknown option {unknown[0]!r}; known: {', '.join(known)}")
        return cls(**d)


@dataclass(frozen=True)
class Trial:
    """One evaluation of a learning loop: the brain vector tried (as genome.brain lists it), what it gave."""

    brain: tuple
    outcome: Outcome


@dataclass(frozen=True)
class Learned:
    """A body's learning loop: its trials in order, and `best`, the index of the one whose outcome is the
    individual's (the first of the fittest; failed and non-finite fitnesses rank last, as in the GA)."""

    trials: tuple
    best: int

    @property
    def outcome(self) -> Outcome:
        return self.trials[self.best].outcome

    @property
    def brain(self) -> tuple:
        return self.trials[self.best].brain


def _cost(fitness: float) -> float:
    """What CMA-ES minimises: -fitness; inf for a failed or non-finite one (ranked last)."""
    return -fitness if math.isfinite(fitness) else math.inf


def chosen(outcomes: list[Outcome], learning: Learning) -> list[int]:
    """The indices of the bodies that learn (Learning.share): the best learning.learners(n) by their
    inherited brain's fitness, in order; failed and non-finite fitnesses rank last, ties go to the earlier
    body."""
    ranked = sorted(range(len(outcomes)), key=lambda k: _cost(float(outcomes[k].fitness)))  # stable sort
    return sorted(ranked[: learning.learners(len(outcomes))])


def unlearned(genome, genes: Any, outcome: Outcome) -> Learned:
    """The loop of a body that did not learn: its inherited brain's one trial."""
    x0, _, _ = genome.brain(genes)
    return Learned((Trial(tuple(float(v) for v in x0), outcome),), 0)


def learn(
    genome,
    task: Task | None,
    genes: Any,
    fitness: Callable,
    learning: Learning,
    seed: int,
    first: Outcome | None = None,
) -> Learned:
    """The learning loop of one body (see the module's docs), its randomness all from `seed`; first: the
    inherited brain's outcome when it was evaluated already (Learning.share), else trial 0 evaluates it."""
    import cma  # the optional extra neubot[learning]: `import neubot` does not need it

    x0, lower, upper = genome.brain(genes)
    if first is None:
        first = assess(genome, task, genes, fitness)
    trials = [Trial(tuple(float(v) for v in x0), first)]
    if learning.budget > 1:
        width = np.where(upper > lower, upper - lower, 1.0)  # a gene with equal bounds is clipped back: fixed
        # cma draws its samples from options["randn"], by default numpy's global np.random.randn, which its
        # "seed" option seeds: global state that the threads of a ThreadPoolExecutor would share (and
        # interleave). A private Generator seeded from `seed` serves this loop alone, and seed nan keeps cma
        # off the global state, so a loop gives the same trials on any executor, thread or process.
        sampler = np.random.default_rng(seed)
        options = {
            "bounds": [0.0, 1.0],
            "randn": lambda *shape: sampler.standard_normal(shape),
            "seed": math.nan,
            "verbose": -9,
            "verb_log": 0,
            "verb_disp": 0,
        }
        if learning.popsize is not None:
            options["popsize"] = learning.popsize
        es = cma.CMAEvolutionStrategy((x0 - lower) / width, learning.sigma0, options)
        while len(trials) < learning.budget:
            asked = es.ask()
            batch = asked[: learning.budget - len(trials)]
            for u in batch:
                x = np.clip(lower + np.asarray(u) * width, lower, upper)  # exactly within the bounds
                outcome = assess(genome, task, genome.with_brain(genes, x), fitness)
                trials.append(Trial(tuple(float(v) for v in x), outcome))
            if len(batch) == len(asked):
                costs = [_cost(t.outcome.fitness) for t in trials[-len(batch) :]]
                # cma ranks the costs but also reads their spread: failures count as 1 worse than the worst
                # finite cost of the loop so far (0 when there is none), a finite stand-in for inf
                finite = [c for c in (_cost(t.outcome.fitness) for t in trials) if math.isfinite(c)]
                worst = max(finite, default=0.0) + 1.0
                es.tell(asked, [c if math.isfinite(c) else worst for c in costs])
    costs = [_cost(t.outcome.fitness) for t in trials]
    return Learned(tuple(trials), costs.index(min(costs)))
