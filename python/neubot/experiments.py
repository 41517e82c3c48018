"""Ready-made experiments of thesis ch. 8 and 10: evolve the controller of a predefined robot, and keep
what it found in a folder (best genes, robot, trajectory, fitness history) written atomically."""

from __future__ import annotations

import json
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

from . import fitness as fitness_functions
from . import structures
from ._io import write_text_atomic
from .ga import GA
from .genome.robots import CpgRobotGenome, SimulatedRobot, SineRobotGenome
from .settings import Settings
from .trajectory import Trajectory


@dataclass
class EvolutionResult:
    structure: str
    controller: str
    ga: GA
    trajectory: Trajectory  # the best individual's full episode
    seconds: float  # wall time of this call
    out: Path | None
    generations_run: int = 0  # by this call (a continued run did the others before)

    @property
    def speed_m_per_min(self) -> float:
        return self.trajectory.speed_m_per_min

    @property
    def seconds_per_generation(self) -> float:
        return self.seconds / max(1, self.generations_run)

    def summary(self) -> str:
        return (
            f"{self.structure} ({self.controller}): best fitness {self.ga.best.fitness:.3f}, "
            f"{self.speed_m_per_min:.2f} m/min, status {self.trajectory.status}, generation "
            f"{self.ga.generation}; this call ran {self.generations_run} generations in {self.seconds:.0f} s "
            f"({self.seconds_per_generation:.2f} s/generation)"
        )


def make_genome(
    structure: str,
    controller: str = "cpg",
    settings: Settings | None = None,
    max_range: int | None = None,
    duration: float = 30.0,
):
    if structure not in structures.STRUCTURES:
        raise ValueError(f"unknown structure {structure!r}; known: {sorted(structures.STRUCTURES)}")
    robot = structures.STRUCTURES[structure]()
    if controller == "cpg":
        mr = structures.MAX_RANGE[structure] if max_range is None else max_range
        return CpgRobotGenome(robot, max_range=mr, settings=settings, duration=duration)
    if controller == "sine":
        return SineRobotGenome(robot, settings=settings, duration=duration)
    raise ValueError(f"controller must be 'cpg' or 'sine', got {controller!r}")


def evolve(
    structure: str = "snake",
    controller: str = "cpg",
    fitness=1,
    generations: int = 30,
    population: int = 100,
    children: int = 50,
    seed: int = 1,
    threads: int = 2,
    settings: Settings | None = None,
    max_range: int | None = None,
    duration: float = 30.0,
    out=None,
    progress: bool = True,
) -> EvolutionResult:
    """Evolve the CPG (ch. 10) or sine (ch. 8) controller of a predefined structure.

    fitness: a Table 10.1 number (1-5) or any callable f(trajectory) -> float. Evaluations run on
    `threads` threads (each episode releases the GIL); the result is the same for any thread count.
    out: a folder to write best_genes.json, best_robot.json, best_trajectory.npz and history.csv into,
    and the run itself (ga.sqlite, see neubot.store): run again with the same arguments, the evolution
    continues from its last generation up to `generations` (a crash loses at most one generation).
    """
    fit = fitness_functions.TABLE_10_1[fitness] if isinstance(fitness, int) else fitness
    label = {
        "structure": structure,
        "controller": controller,
        "fitness": getattr(fit, "__name__", repr(fit)),
        "population": population,
        "children": children,
        "seed": seed,
        "max_range": max_range,
        "duration": duration,
    }
    store = Path(out) / "ga.sqlite" if out is not None else None
    t0 = time.perf_counter()
    with ThreadPoolExecutor(max_workers=max(1, threads)) as pool:

        def start():
            genome = make_genome(structure, controller, settings, max_range, duration)
            return GA(
                genome=genome,
                fitness=fit,
                population=population,
                children=children,
                seed=seed,
                executor=pool,
                progress=progress,
                store=store,
            )

        ga = resume_or_start(store, {"experiment": label}, start, pool, progress)
        if ga.generation > generations:
            raise ValueError(f"{store} is at generation {ga.generation}, past the {generations} asked for")
        start_generation = ga.generation
        ga.run(generations - ga.generation)
    seconds = time.perf_counter() - t0
    assert isinstance(ga.genome, SimulatedRobot)  # make_genome's
    traj = ga.genome.simulate(ga.best.genes)
    result = EvolutionResult(
        structure,
        controller,
        ga,
        traj,
        seconds,
        Path(out) if out is not None else None,
        ga.generation - start_generation,
    )
    if out is not None:
        save(result, fit)
    return result


def save(result: EvolutionResult, fitness) -> None:
    out = result.out
    if out is None:
        raise ValueError("the result has no output folder")
    out.mkdir(parents=True, exist_ok=True)
    best = result.ga.best
    meta = {
        "structure": result.structure,
        "controller": result.controller,
        "fitness_function": getattr(fitness, "__name__", repr(fitness)),
        "fitness": best.fitness,
        "genes": [float(g) for g in best.genes],
        "generations": result.ga.generation,
        "speed_m_per_min": result.speed_m_per_min,
        "status": result.trajectory.status,
        "seconds": result.seconds,
    }
    write_text_atomic(out / "best_genes.json", json.dumps(meta, indent=1))
    best.phenotype.save(out / "best_robot.json")
    result.trajectory.save(out / "best_trajectory.npz")
    write_history(result.ga.history, out / "history.csv")


def write_history(history, path) -> Path:
    """Best and mean fitness per generation as CSV (plain numbers; generation 0: the first population)."""
    return write_text_atomic(
        path,
        "generation,best,mean\n"
        + "".join(f"{k},{float(b)!r},{float(m)!r}\n" for k, (b, m) in enumerate(zip(history.best, history.mean))),
    )


def resume_or_start(store, label: dict, start, executor, progress: bool) -> GA:
    """The GA stored at `store`, continued (after checking that it holds the experiment `label`
    describes), or a new one from start() when there is no store yet; a new store records `label`."""
    if store is not None and Path(store).exists():
        ga = GA.resume(store, executor=executor, progress=progress)
        assert ga.store is not None  # resumed from it
        setup = ga.store.load_setup()
        if any(setup.get(k) != v for k, v in label.items()):
            raise ValueError(f"{store} holds another experiment; choose another output folder")
        return ga
    ga = start()
    if ga.store is not None:
        ga.store.save_setup(label)
    return ga
