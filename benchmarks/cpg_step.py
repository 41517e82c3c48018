"""The oscillators' RK4 step (Settings.cpg_dt): what one step a physics step (7.5 ms) changes against
the default three (2.5 ms), and what it saves.

Each robot of a run store's last population is assessed under its own task (the solver as --solver
gives it) with the brain stepped at each cpg_dt, on --threads threads, the steps interleaved so that
load on the machine falls on both alike (this VM's speed moves by up to 2x within a minute: repeat). Prints
the evaluations/s of each run, their median and best, and how the fitnesses (Table
10.1 no. 1 of the scored part) move: the median and largest relative change of the robots scored at both,
the mean, the rank correlation, the statuses that differ, the best fitness of each. Asserts nothing.
Run: .venv/bin/python benchmarks/cpg_step.py STORE [STORE ...] [--solver tree] [--threads 2] [--repeat 2]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import record
from bench_coevolution import evaluate

import neubot as nb

STEPS = ("0.0025", "0.0075")


def ranks(x: np.ndarray) -> np.ndarray:
    return np.argsort(np.argsort(x, kind="stable"), kind="stable")


def one_store(store: str, solver: str, threads: int, repeat: int, figures: list) -> None:
    stored = nb.GA.resume(store, read_only=True)
    genes = [ind.genes for ind in stored.population]
    print(f"{store}, generation {stored.generation}: {len(genes)} robots, solver {solver}, {threads} thread(s)")
    walls: dict[str, list[float]] = {dt: [] for dt in STEPS}
    outcomes = {}
    for _ in range(repeat):
        for dt in STEPS:
            task = stored.task.replace(settings=stored.task.settings.replace(solver=solver, cpg_dt=float(dt)))
            t0 = time.perf_counter()
            outcomes[dt] = evaluate(stored.genome, task, genes, threads)
            walls[dt].append(time.perf_counter() - t0)
    for dt in STEPS:
        rates = [len(genes) / w for w in walls[dt]]
        print(
            f"  cpg_dt {dt}: {', '.join(f'{r:.1f}' for r in rates)} evaluations/s (median {np.median(rates):.1f}, "
            f"best {max(rates):.1f})"
        )
        figures.append(
            (f"{store}, cpg_dt {dt}, {solver}, {threads} thread(s)", len(genes) / min(walls[dt]), "evaluations/s")
        )
    a = np.array([o.fitness for o in outcomes[STEPS[0]]])
    b = np.array([o.fitness for o in outcomes[STEPS[1]]])
    flips = sum(x.status != y.status for x, y in zip(outcomes[STEPS[0]], outcomes[STEPS[1]]))
    both = np.isfinite(a) & np.isfinite(b)
    rel = np.abs(b[both] - a[both]) / np.maximum(np.abs(a[both]), 1e-12)
    corr = np.corrcoef(ranks(a[both]), ranks(b[both]))[0, 1]
    print(
        f"  fitness, {both.sum()} robots scored at both: relative change median {np.median(rel):.2e}, "
        f"largest {rel.max():.3f}; mean {a[both].mean():.4f} -> {b[both].mean():.4f}; rank correlation "
        f"{corr:.3f}; statuses that differ: {flips}; best {np.nanmax(a[both]):.4f} -> {np.nanmax(b[both]):.4f}"
    )
    figures.append((f"{store}, median relative fitness change", float(np.median(rel)), ""))
    figures.append((f"{store}, rank correlation of fitness", float(corr), ""))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("stores", nargs="+", help="GA run stores; their last populations are assessed")
    p.add_argument("--solver", default="tree", help="Settings.solver for every episode (default tree)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--repeat", type=int, default=2, help="timed runs of each step")
    args = p.parse_args()
    print(f"{record.versions()}; {record.machine()}")
    figures: list = []
    for store in args.stores:
        one_store(store, args.solver, args.threads, args.repeat, figures)
    record.write("cpg_step", figures)


if __name__ == "__main__":
    main()
