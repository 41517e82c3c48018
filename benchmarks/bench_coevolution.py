"""Evaluations per second of the default co-evolution (thesis ch. 11), and memory over many of them.

Each evaluation is what the GA does for one robot: decode a random tree of up to 15 modules (TreeGenome,
init_modules=15), place it (stacked trees stop there), simulate 5 s + 30 s at dt 0.0075 and score the last
30 s with Table 10.1 no. 1. Evaluations go through the GA's executor, a thread pool (episodes release the
GIL), on 1 and 2 threads. A second figure runs the GA itself (N 100, C 50: selection, crossover, mutation,
the SQLite store) for a few generations from a first population of such trees. With --store, the last
population of a run is timed the same way, and then the GA resumed from a copy of that run for the same
generations, with the share of the time its two workers were busy (what a whole run's budget rests on).

Target (issue 8): >= 30 evaluations/s on 2 threads (the thesis's run of 100 + 1000 x 50 evaluations in under
28 minutes), and resident memory growing by under 10 MB over 20,000 evaluations. Prints; asserts nothing.
Run: .venv/bin/python benchmarks/bench_coevolution.py [--evaluations 1000] [--memory 20000]
"""

from __future__ import annotations

import argparse
import collections
import resource
import shutil
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import record

import neubot as nb
from neubot.evolution.learning import assess


def rss_mb() -> float:
    """Resident memory now [MB] (Linux /proc)."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def under(
    task: nb.Task, motor: str, broken: str, solver: str = "ode", contacts: str = "0", cpg_dt: str = "0.0025"
) -> nb.Task:
    """`task` with the motor reading, broken-joint policy, solver, contact points and oscillators' step of a
    profile (--profiles)."""
    settings = task.settings.replace(motor=motor, solver=solver, module_contacts=int(contacts), cpg_dt=float(cpg_dt))
    return task.replace(settings=settings, broken=broken)


def name(profile: tuple) -> str:
    return ":".join(profile)


class Timed:
    """A thread pool that adds up the time its workers spend in the calls it is given: with the wall
    clock, the share of the cores the GA keeps busy (breeding, the store and each generation's last
    episode leave them idle)."""

    def __init__(self, pool: ThreadPoolExecutor):
        self.pool, self.busy, self.lock = pool, 0.0, threading.Lock()

    def submit(self, fn, /, *args, **kwargs):
        def timed():
            t0 = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                with self.lock:  # += reads, adds and stores: two workers could interleave there
                    self.busy += time.perf_counter() - t0

        return self.pool.submit(timed)


def evaluate(genome, task, trees, threads: int):
    with ThreadPoolExecutor(threads) as pool:
        futures = [pool.submit(assess, genome, task, g, nb.fitness.generic) for g in trees]
        return [f.result() for f in futures]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--evaluations", type=int, default=1000, help="random trees timed per thread count")
    p.add_argument("--generations", type=int, default=10, help="GA generations timed")
    p.add_argument("--memory", type=int, default=20000, help="evaluations watched for memory (0: skip)")
    p.add_argument("--store", help="also time the last population of this run store (evolved robots)")
    p.add_argument(
        "--profiles",
        default="per_step:unbreakable,per_step:fail",
        help="comma-separated MOTOR:BROKEN[:SOLVER[:K[:CPG_DT]]] profiles (Settings.motor, Task.broken, "
        "Settings.solver, ode by default, Settings.module_contacts, 0 by default, Settings.cpg_dt, 0.0025 by "
        "default) timed side by side, the default first (issue 17: stiffer or unbreakable joints can cost ODE "
        "time; issue 21: per_step:unbreakable:tree, per_step:unbreakable:tree:0:0.0075)",
    )
    args = p.parse_args()
    profiles = [tuple(x.split(":")) for x in args.profiles.split(",")]
    if any(len(x) not in (2, 3, 4, 5) for x in profiles):
        p.error(
            f"--profiles: MOTOR:BROKEN[:SOLVER[:K[:CPG_DT]]] such as per_step:fail or per_step:fail:tree:4:0.0075, "
            f"got {args.profiles!r}"
        )

    genome = nb.TreeGenome(init_modules=15, max_modules=15)
    task = nb.Task(settle=5.0, duration=30.0)  # ch. 11.3 (the tree genome's default task, spelt out)
    rng = np.random.default_rng(1)
    trees = [genome.random(rng) for _ in range(args.evaluations)]
    sizes = [genome.n_modules(t) for t in trees]
    print(f"{record.versions()}; {record.machine()}")
    print(
        f"{args.evaluations} random trees of {min(sizes)}-{max(sizes)} modules (mean {np.mean(sizes):.1f}), "
        "35 s episodes"
    )
    outcomes = None
    figures = []
    for threads in (1, 2):
        for profile in profiles:  # interleaved, so that load on the machine falls on each alike
            reading = under(task, *profile)
            t0 = time.perf_counter()
            outcomes = evaluate(genome, reading, trees, threads)
            wall = time.perf_counter() - t0
            counts = collections.Counter(o.status for o in outcomes)
            statuses = ", ".join(f"{k} {100 * v / len(outcomes):.0f}%" for k, v in counts.most_common())
            print(
                f"  {threads} thread(s), {name(profile)}: {len(trees) / wall:6.1f} evaluations/s "
                f"({wall:.1f} s; {statuses})"
            )
            figures.append((f"random trees, {threads} thread(s), {name(profile)}", len(trees) / wall, "evaluations/s"))

    first = profiles[0]  # the GA runs under the first profile
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(2) as pool:
        ga = nb.GA(
            genome,
            under(task, *first),
            nb.fitness.generic,
            population=100,
            children=50,
            seed=1,
            executor=pool,
            selection="roulette",
            progress=False,
            store=Path(tmp) / "run.sqlite",
        )
        ga.initialise()
        t0 = time.perf_counter()
        ga.run(args.generations)
        wall = time.perf_counter() - t0
        print(
            f"GA (N 100, C 50, store on), 2 threads, {name(first)}: {args.generations * 50 / wall:6.1f} "
            f"evaluations/s over {args.generations} generations ({wall / args.generations:.2f} s/generation)"
        )
        figures.append(
            (f"GA (N 100, C 50, store on), 2 threads, {name(first)}", args.generations * 50 / wall, "evaluations/s")
        )
    if args.store:
        stored = nb.GA.resume(args.store, read_only=True)
        evolved = [ind.genes for ind in stored.population]
        sizes = [stored.genome.n_modules(g) for g in evolved]
        print(
            f"the population of {args.store} at generation {stored.generation} ({len(evolved)} robots of "
            f"{min(sizes)}-{max(sizes)} modules, mean {np.mean(sizes):.1f}; its own task's profile "
            f"{stored.task.settings.motor}:{stored.task.broken}):"
        )
        for threads in (1, 2):
            for profile in profiles:
                reading = under(stored.task, *profile)
                t0 = time.perf_counter()
                outcomes = evaluate(stored.genome, reading, evolved, threads)
                wall = time.perf_counter() - t0
                print(
                    f"  {threads} thread(s), {name(profile)}: {len(evolved) / wall:6.1f} evaluations/s "
                    f"({sum(o.status == 'stacked' for o in outcomes)} stacked, "
                    f"{sum(o.status == 'broken' for o in outcomes)} broken)"
                )
                figures.append(
                    (f"evolved population, {threads} thread(s), {name(profile)}", len(evolved) / wall, "evaluations/s")
                )
        with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(2) as pool:
            copy = Path(tmp) / "run.sqlite"
            shutil.copyfile(args.store, copy)
            timed = Timed(pool)
            ga = nb.GA.resume(copy, executor=timed, progress=False)
            t0 = time.perf_counter()
            ga.run(args.generations)
            wall = time.perf_counter() - t0
            rate = args.generations * ga.children / wall
            print(
                f"  the GA resumed from it (N {ga.population_size}, C {ga.children}, its own task and store), 2 "
                f"threads: {rate:6.1f} evaluations/s over {args.generations} generations "
                f"({wall / args.generations:.2f} s/generation; the workers busy {timed.busy / (2 * wall):.1%} "
                "of the time)"
            )
            figures.append(("GA resumed from the evolved population, 2 threads", rate, "evaluations/s"))
            figures.append(("GA resumed from the evolved population, workers busy", timed.busy / (2 * wall), "share"))
    print(
        "targets: >= 30 evaluations/s on 2 threads (issue 8: 50,100 evaluations in < 28 min); an evolved "
        "population >= 45 on 2 threads (issue 21: the thesis's run in < 20 min)"
    )

    if args.memory:
        print(f"resident memory over {args.memory} evaluations of random trees (2 threads):")
        done, first = 0, None
        step = max(1, args.memory // 10)
        with ThreadPoolExecutor(2) as pool:
            while done < args.memory:
                batch = [genome.random(rng) for _ in range(step)]
                list(pool.map(lambda g: task.evaluate(genome.decode(g), nb.fitness.generic), batch))
                done += step
                now = rss_mb()
                first = now if first is None else first
                print(
                    f"  {done:>7} evaluations: {now:8.1f} MB (growth since the first {step}: {now - first:+.2f} MB)",
                    flush=True,
                )
        print("target: growth under 10 MB")
        figures.append((f"resident memory growth over {args.memory} evaluations", now - first, "MB"))
    record.write("bench_coevolution", figures)


if __name__ == "__main__":
    main()
