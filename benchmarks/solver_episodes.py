"""Episodes to count one solver's instructions against the other's under callgrind (Settings.solver).

    chain N SOLVER [SECONDS]      nb.structures.snake(N) under nb.SineController(), unbreakable joints
    evolved STORE SOLVER [K]      the K fittest robots (default 4) of a run store, assessed under its task

Run: valgrind --tool=callgrind --toggle-collect='neubot::World::step()' .venv/bin/python
     benchmarks/solver_episodes.py chain 15 tree
Prints a chain's status and steps (and the steps the tree solver took, so that a count is known to be
of the solver asked for), an evolved robot's fitness (which the two solvers give alike to rounding).
benchmarks/results/profile_tree_2026-12-24.txt holds the counts.
"""

from __future__ import annotations

import sys

import neubot as nb
from neubot.evolution.learning import assess


def chain(n: int, solver: str, seconds: float) -> None:
    robot = nb.structures.snake(n).with_controller(nb.SineController())
    t = nb.simulate(robot, nb.Settings(joint_force_limit=float("inf"), solver=solver), duration=seconds)
    print(f"snake({n}), {solver}: {t.status}, {t.steps} steps, {t.tree_steps} by the tree")


def evolved(store: str, solver: str, k: int) -> None:
    stored = nb.GA.resume(store, read_only=True)
    fittest = sorted(stored.population, key=lambda ind: ind.fitness, reverse=True)[:k]
    task = stored.task.replace(settings=stored.task.settings.replace(solver=solver))
    for ind in fittest:
        outcome = assess(stored.genome, task, ind.genes, nb.fitness.generic)
        print(f"{solver}: fitness {outcome.fitness:.6f} ({outcome.status})")


if __name__ == "__main__":
    kind, *rest = sys.argv[1:]
    if kind == "chain":
        chain(int(rest[0]), rest[1], float(rest[2]) if len(rest) > 2 else 3.0)
    elif kind == "evolved":
        evolved(rest[0], rest[1], int(rest[2]) if len(rest) > 2 else 4)
    else:
        sys.exit(__doc__)
