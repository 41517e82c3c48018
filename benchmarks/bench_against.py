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
        [--settings solver=tree] [--also cpg_dt=0.0075]

--settings changes the store's settings under both builds; --also adds a third run of this build with
more changes (a setting the other build may lack), so that a setting's gain and the build's are seen in
one run.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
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
# (the best of `repeats` passes each) and a hash of its fitnesses, to compare the builds' physics.
POPULATION = """
import hashlib, json, sys, time
from concurrent.futures import ThreadPoolExecutor
from importlib.metadata import version
import neubot as nb
from neubot.evolution.learning import assess
stored = nb.GA.resume(sys.argv[2], read_only=True)
genes = [ind.genes for ind in stored.population]
task = stored.task.replace(settings=stored.task.settings.replace(**json.loads(sys.argv[3])))
rates, digest = [], None
for threads in (1, 2):
    best = 0.0
    for _ in range(int(sys.argv[1])):
        with ThreadPoolExecutor(threads) as pool:
            t0 = time.perf_counter()
            futures = [pool.submit(assess, stored.genome, task, g, nb.fitness.generic) for g in genes]
            fitness = [f.result().fitness for f in futures]
            best = max(best, len(genes) / (time.perf_counter() - t0))
        digest = hashlib.sha256(repr(fitness).encode()).hexdigest()[:16]  # a sum would be -inf for all
    rates.append(round(best, 1))
print(version("neubot"), *rates, digest)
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


def settings_changes(text: str) -> dict:
    """'solver=tree,cpg_dt=0.0075' as Settings.replace's keywords (numbers as numbers)."""
    out = {}
    for item in filter(None, text.split(",")):
        key, _, value = item.partition("=")
        try:
            out[key] = int(value)
        except ValueError:
            try:
                out[key] = float(value)
            except ValueError:
                out[key] = value
    return out


def population(sites: dict, store: str, turns: int, repeats: int, changes: dict) -> list[tuple]:
    """The builds on the store's last population, taking turns, each under its task's settings with its
    changes; the figures for record.write."""
    best = {who: [0.0, 0.0] for who in sites}
    seen: dict = {who: [] for who in sites}  # each turn's 2-thread figure
    digests = {}  # each build's hash of the fitnesses
    for turn in range(turns):
        for who, site in sites.items() if turn % 2 == 0 else reversed(sites.items()):
            name, one, two, digests[who] = run_in(site, POPULATION, str(repeats), store, json.dumps(changes[who]))
            best[who] = [max(best[who][0], float(one)), max(best[who][1], float(two))]
            seen[who].append(float(two))
            print(
                f"  {who:5} (neubot {name}): {float(one):.1f} evaluations/s on 1 thread, {float(two):.1f} on 2",
                flush=True,
            )
    alike = "the same fitnesses, bit for bit" if len(set(digests.values())) == 1 else f"different fitnesses: {digests}"
    print(f"the population of {store}, best of {turns} x {repeats} passes ({alike}):")
    for who in sites:
        print(
            f"  {who:5} {json.dumps(changes[who])}: {best[who][0]:.1f} / {best[who][1]:.1f} evaluations/s on 1 / 2 "
            f"threads ({best[who][1] / best['other'][1]:.3f} of the other's on 2; the turns' median on 2: "
            f"{statistics.median(seen[who]):.1f})"
        )
    return [
        (f"evolved population, {who} {json.dumps(changes[who])}, {k + 1} thread(s)", best[who][k], "evaluations/s")
        for who in sites
        for k in (0, 1)
    ]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("other", help="the site folder of the other build (pip install --target)")
    p.add_argument("--repeats", type=int, default=7, help="episodes per turn, the best one counts")
    p.add_argument("--turns", type=int, default=3, help="turns each build takes, alternating")
    p.add_argument("--store", help="also time this GA run store's last population under both builds")
    p.add_argument("--passes", type=int, default=2, help="passes over the population a turn, the best counts")
    p.add_argument("--settings", default="", help="changes to the store's settings under both builds, e.g. solver=tree")
    p.add_argument(
        "--also",
        default="",
        help="a third run of this build with more changes, e.g. cpg_dt=0.0075 (a setting the other build lacks)",
    )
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
        both = settings_changes(args.settings)
        sites, changes = {"this": here, "other": args.other}, {"this": both, "other": both}
        if args.also:
            sites["also"], changes["also"] = here, {**both, **settings_changes(args.also)}
        figures += population(sites, args.store, args.turns, args.passes, changes)
    record.write("bench_against", figures)


if __name__ == "__main__":
    main()
