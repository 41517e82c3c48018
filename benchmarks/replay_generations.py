"""A stored run's children evaluated again by this build: the time each generation's children take on one
thread, and how their fitnesses compare with the store's (bit for bit, within 1e-9 relative, or parted).

What a run's budget rests on is its children's episodes, and they cost most in the middle of a run, not
in its final population (docs/coevolution.md, "Where a run's time goes"). Replaying the same children
under two builds compares the builds on the same work, which two whole runs cannot once their histories
part. Run two builds side by side, one process each at the same time, so that both see the same phase of
a VM whose speed changes:

    .venv/bin/python benchmarks/replay_generations.py STORE --generations 100,300,600,900 &
    PYTHONPATH=/path/to/other-site .venv/bin/python benchmarks/replay_generations.py STORE \\
        --generations 100,300,600,900; wait

Prints; asserts nothing, writes no CSV (the figures are for a comparison made in one run).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import record

import neubot as nb
from neubot.evolution.learning import assess


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("store", type=Path, help="a GA store (ga.sqlite), read only")
    parser.add_argument("--generations", default="100,300,600,900", help="comma-separated generations")
    args = parser.parse_args()
    stored = nb.GA.resume(args.store, read_only=True)
    generations = [int(g) for g in args.generations.split(",")]
    print(f"{record.versions()}; {record.machine()}; neubot from {Path(nb.__file__).parent}")
    total, counts = 0.0, {"the same": 0, "within 1e-9": 0, "parted": 0}
    parted = []
    for generation in generations:
        children = stored.store.individuals(generation)
        start = time.perf_counter()
        outcomes = [assess(stored.genome, stored.task, child["genes"], stored.fitness) for child in children]
        took = time.perf_counter() - start
        total += took
        for child, outcome in zip(children, outcomes):
            was, now = child["fitness"], outcome.fitness
            if was is None:  # stored as NULL: -inf or NaN
                continue
            if now == was:
                counts["the same"] += 1
            elif abs(now - was) <= 1e-9 * abs(was):
                counts["within 1e-9"] += 1
            else:
                counts["parted"] += 1
                parted.append(f"id {child['id']}: {was:.6g} -> {now:.6g}")
        print(f"  generation {generation}: {len(children)} children in {took:.2f} s")
    print(f"{len(generations)} generations in {total:.2f} s on one thread")
    print("scored children against the store: " + ", ".join(f"{v} {k}" for k, v in counts.items()))
    for line in parted:
        print("  parted: " + line)


if __name__ == "__main__":
    main()
