"""The 6-module sine snake's steps per second under this neubot and under another build, side by side in
one run (issue 21: features that are off must cost nothing; the target is within 2 % of the commit of
2026-12-14 before co-evolution, f2e07be); with --store, also an evolved population's evaluations per
second on 1 and 2 threads under both (the target: 45 on 2 threads), and whether both scored it alike.

Each build runs in its own interpreter (PYTHONPATH = its site folder), the two taking turns, each figure
the best of --repeats; both run the same physics: the literal motor reading and the sine of 3 rad at 1 Hz
(lag 2.5), what f2e07be knew. An old build beside this one:

    git worktree add -f /tmp/wt-old f2e07be && cd /tmp/wt-old && \\
        /path/to/.venv/bin/python -m pip install -q --no-build-isolation --no-deps --target /tmp/old-site .
    .venv/bin/python benchmarks/bench_against.py /tmp/old-site [--repeats 7] [--store runs/set1/seed1/ga.sqlite]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

import record

# Prints the version, then steps per second of the best of `repeats` 35 s episodes.
EPISODE = """
import sys, time
import neubot as nb
from importlib.metadata import version
settings = nb.Settings(**({"motor": "literal"} if "motor" in nb.Settings.__dataclass_fields__ else {}))
robot = nb.structures.snake(6).with_controller(nb.SineController(amplitude=3.0, frequency=1.0, phase_lag=2.5))
best = 0.0
for _ in range(int(sys.argv[1])):
    t0 = time.perf_counter()
    traj = nb.simulate(robot, settings=settings, duration=35.0)
    best = max(best, traj.steps / (time.perf_counter() - t0))
assert traj.ok and not traj.events, (traj.status, traj.events)
print(version("neubot"), round(best))
"""

# Prints the version, then the evaluations per second of a stored run's last population on 1 and 2 threads
# (the best of `repeats` passes each) and the sum of its fitnesses, to compare the builds' physics.
POPULATION = """
import sys, time
from concurrent.futures import ThreadPoolExecutor
from importlib.metadata import version
import neubot as nb
from neubot.evolution.learning import assess
stored = nb.GA.resume(sys.argv[2], read_only=True)
genes = [ind.genes for ind in stored.population]
rates, total = [], None
for threads in (1, 2):
    best = 0.0
    for _ in range(int(sys.argv[1])):
        with ThreadPoolExecutor(threads) as pool:
            t0 = time.perf_counter()
            futures = [pool.submit(assess, stored.genome, stored.task, g, nb.fitness.generic) for g in genes]
            fitness = [f.result().fitness for f in futures]
            best = max(best, len(genes) / (time.perf_counter() - t0))
        total = repr(sum(fitness))
    rates.append(round(best, 1))
print(version("neubot"), *rates, total)
"""


def run_in(site: str | None, script: str, *args: str) -> list[str]:
    """What `script` prints, run by a fresh interpreter that imports neubot from `site` (None: this one's)."""
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    if site:
        env["PYTHONPATH"] = site
    return subprocess.run(
        [sys.executable, "-c", script, *args], env=env, capture_output=True, text=True, check=True
    ).stdout.split()


def steps_per_second(site: str | None, repeats: int) -> tuple[str, float]:
    out = run_in(site, EPISODE, str(repeats))
    return out[0], float(out[1])


def population(sites: dict, store: str, turns: int, repeats: int) -> list[tuple]:
    """Both builds on the store's last population, taking turns; the figures for record.write."""
    best = {who: [0.0, 0.0] for who in sites}
    sums = {}
    for _ in range(turns):
        for who, site in sites.items():
            name, one, two, sums[who] = run_in(site, POPULATION, str(repeats), store)
            best[who] = [max(best[who][0], float(one)), max(best[who][1], float(two))]
            print(
                f"  {who:5} (neubot {name}): {float(one):.1f} evaluations/s on 1 thread, {float(two):.1f} on 2",
                flush=True,
            )
    alike = "the same fitnesses, bit for bit" if len(set(sums.values())) == 1 else f"different fitnesses: {sums}"
    print(
        f"the population of {store}, best of {turns} x {repeats} passes: this {best['this'][0]:.1f} / "
        f"{best['this'][1]:.1f} evaluations/s on 1 / 2 threads, the other {best['other'][0]:.1f} / "
        f"{best['other'][1]:.1f} ({best['this'][1] / best['other'][1]:.3f} on 2 threads); {alike}"
    )
    return [
        (f"evolved population, this neubot, {k + 1} thread(s)", best["this"][k], "evaluations/s") for k in (0, 1)
    ] + [(f"evolved population, the other build, {k + 1} thread(s)", best["other"][k], "evaluations/s") for k in (0, 1)]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("other", help="the site folder of the other build (pip install --target)")
    p.add_argument("--repeats", type=int, default=7, help="episodes per turn, the best one counts")
    p.add_argument("--turns", type=int, default=3, help="turns each build takes, alternating")
    p.add_argument("--store", help="also time this GA run store's last population under both builds")
    p.add_argument("--passes", type=int, default=2, help="passes over the population a turn, the best counts")
    args = p.parse_args()
    print(f"{record.versions()}; {record.machine()}")
    here = str(Path(__file__).resolve().parents[1] / "python") if os.environ.get("PYTHONPATH") else None
    best = {"this": 0.0, "other": 0.0}
    names = {}
    for _ in range(args.turns):
        for who, site in (("this", here), ("other", args.other)):
            name, sps = steps_per_second(site, args.repeats)
            names[who] = name
            best[who] = max(best[who], sps)
            print(f"  {who:5} (neubot {name}): {sps:,.0f} steps/s", flush=True)
    ratio = best["this"] / best["other"]
    print(
        f"6-module sine snake, best of {args.turns} x {args.repeats}: this neubot {names['this']} "
        f"{best['this']:,.0f} steps/s, the other ({names['other']}, {args.other}) {best['other']:,.0f}: "
        f"{ratio:.3f} ({(ratio - 1) * 100:+.1f} %)"
    )
    figures = [
        ("this neubot", best["this"], "steps/s"),
        ("the other build", best["other"], "steps/s"),
        ("ratio", ratio, "1"),
    ]
    if args.store:
        figures += population({"this": here, "other": args.other}, args.store, args.turns, args.passes)
    record.write("bench_against", figures)


if __name__ == "__main__":
    main()
