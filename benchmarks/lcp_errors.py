"""Where ODE's dense solve fails: the steps of a population's episodes whose contact LCP ODE's Dantzig
pivoting could not solve (Trajectory.lcp_errors), and how far those episodes and the others part from the
tree solver's (Settings.solver = "tree", which solves the same equations; docs/physics.md, "Where ODE's
dense solve fails").

Each robot of a run store's last population runs its task's whole episode (settle + duration) under
ODE's step and under the tree's, on 2 threads. Prints, for the episodes with and without a failed pivot,
how far the two solvers' positions part (largest gap over the samples), their fitnesses (the task's
scored part, Table 10.1 no. 1) and their speeds (Trajectory.speeds()["speed"] of that part).
--random N runs N random trees of bench_coevolution.py's kind (not stacked) under the study's task,
each also under ODE's step with module_cfm one part in 10^12 larger, and prints each one's failed
pivots and gaps. Asserts nothing.
Run: .venv/bin/python benchmarks/lcp_errors.py [STORE ...] [--random 20]
"""

from __future__ import annotations

import argparse

import numpy as np
import record

import neubot as nb


def gap(a: nb.Trajectory, b: nb.Trajectory) -> float:
    n = min(len(a.t), len(b.t))  # an episode may end early ("unstable") under one solver
    return float(np.abs(a.positions[:n] - b.positions[:n]).max())


def score(task: nb.Task, t: nb.Trajectory) -> float:
    """Table 10.1 no. 1 of the task's scored part; NaN for an episode that did not end "ok"."""
    return nb.fitness.generic(task.scored(t)) if t.ok else np.nan


def random_trees(n: int, threads: int) -> None:
    genome = nb.TreeGenome(init_modules=15, max_modules=15)
    physics = nb.Task(settle=5.0, duration=30.0).physics  # the study's profile (joints that do not break)
    rng = np.random.default_rng(1)
    robots = []
    while len(robots) < n:
        robot = genome.decode(genome.random(rng))
        if nb.simulate(robot, physics, duration=0.01).status != "stacked":
            robots.append(robot)
    kw = dict(duration=35.0, threads=threads)
    ode = nb.simulate_many(robots, physics, **kw)
    tree = nb.simulate_many(robots, physics.replace(solver="tree"), **kw)
    nudged = nb.simulate_many(robots, physics.replace(module_cfm=physics.module_cfm * (1 + 1e-12)), **kw)
    print(f"{n} random trees, 35 s: failed pivots under ODE's step (and with module_cfm x (1 + 1e-12)); gaps [m]")
    for i, (a, b, c) in enumerate(zip(ode, tree, nudged)):
        print(
            f"  {i:2d} ({robots[i].n_modules:2d} modules) {a.status:>8s} {b.status:>8s} {c.status:>8s}  "
            f"pivots {a.lcp_errors:3d} ({c.lcp_errors:3d})  tree vs ODE {gap(a, b):.1e}, "
            f"nudged ODE vs ODE {gap(a, c):.1e}"
        )


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("stores", nargs="*", help="run stores (ga.sqlite) whose last population is run")
    p.add_argument("--random", type=int, default=0, help="random trees also run (0: none)")
    p.add_argument("--threads", type=int, default=2)
    args = p.parse_args()
    print(f"{record.versions()}; {record.machine()}")
    figures = []
    if args.random:
        random_trees(args.random, args.threads)
    for store in args.stores:
        run = nb.GA.resume(store, read_only=True)
        robots = [run.genome.decode(ind.genes) for ind in run.population]
        task = run.task
        kw = dict(duration=task.settle + task.duration, sample_every=task.sample_every, threads=args.threads)
        ode = nb.simulate_many(robots, task.physics.replace(solver="ode"), **kw)
        tree = nb.simulate_many(robots, task.physics.replace(solver="tree"), **kw)
        errors = np.array([t.lcp_errors for t in ode])
        steps = sum(t.steps for t in ode)
        print(
            f"{store} (generation {run.generation}, {len(robots)} robots): {np.mean(errors > 0) * 100:.0f} % of "
            f"the episodes under ODE's step have a failed pivot; {errors.sum()} of {steps} steps "
            f"({1e6 * errors.sum() / steps:.0f} in a million), at most {errors.max()} in one episode"
        )
        figures.append((f"{store}: episodes with a failed pivot", 100 * np.mean(errors > 0), "%"))

        for label, chosen in (("without one", errors == 0), ("with one or more", errors > 0)):
            pairs = [(a, b) for a, b, c in zip(ode, tree, chosen) if c]
            if not pairs:
                continue
            gaps = np.array([gap(a, b) for a, b in pairs])
            fa, fb = (np.array([score(task, t) for t in side]) for side in zip(*pairs))
            both = np.isfinite(fa) & np.isfinite(fb) & (fa != 0)
            rel = np.abs(fa - fb)[both] / np.abs(fa[both])
            ok = [(a, b) for a, b in pairs if a.ok and b.ok]
            va, vb = (np.array([task.scored(t).speeds()["speed"] for t in side]) for side in zip(*ok))
            print(
                f"  {len(pairs):3d} episodes {label}: the solvers' positions part by {np.median(gaps):.1e} m at the "
                f"median, {gaps.max():.1e} at most ({np.sum(gaps < 1e-9)} within 1e-9 m); fitness by "
                f"{np.median(rel):.1e} (relative) at the median, {rel.max():.1e} at most; speed (net 3-D, the "
                f"scored part, {len(ok)} ok under both) {va.mean():.3f} m/min under ODE's step, {vb.mean():.3f} "
                f"under the tree's ({np.mean(vb - va):+.3f} on average, {np.mean(np.abs(vb - va)):.3f} apart)"
            )
            figures.append((f"{store}: episodes {label} within 1e-9 m of the tree's", float(np.mean(gaps < 1e-9)), ""))
    record.write("lcp_errors", figures)


if __name__ == "__main__":
    main()
