"""Steps per second for scenes of 10, 50 and 100 lone modules with magnets on (issue 11), and the exponent
of the time per step against the number of modules (1: linear; all pairs would tend to 2).

Two scenes per size, best of three runs of 10 s each:
- "meeting": the modules sit on a square grid 0.25 m apart (their magnets' spheres just apart), with
  random headings from a fixed seed, each swimming forward on two jets, so that they meet, push and dock
  into clusters: contacts, magnets, docking and the joints of the clusters (ODE's step of an island of
  k joints costs more than k times one) all run.
- "apart": the same grid 0.5 m apart, all swimming the same way: the broad phase alone (no pair within
  reach), the cost that should grow linearly.
Prints a table; asserts nothing.
Run: .venv/bin/python benchmarks/bench_scenes.py
"""

from __future__ import annotations

import time

import numpy as np
import record

import neubot as nb

DURATION = 10.0
REPEATS = 3
SETTINGS = nb.Settings(magnets=True, ballast=0.01, seabed=False)


def scene(n: int, meeting: bool, seed: int = 0) -> nb.Scene:
    rng = np.random.default_rng(seed)
    spacing = 0.25 if meeting else 0.5
    side = int(np.ceil(np.sqrt(n)))
    parts = []
    for k in range(n):
        yaw = rng.uniform(-np.pi, np.pi) if meeting else 0.0
        lone = nb.Robot()
        position = (spacing * (k % side), spacing * (k // side), 0.0)
        lone.add_module(position=position, orientation=(np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)))
        parts.append(lone.with_controller(nb.JetController({0: 0.01, 1: 0.01})))
    return nb.Scene(parts)


def measure(n: int, meeting: bool) -> tuple[float, int]:
    s = scene(n, meeting)
    best = float("inf")
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        traj = nb.simulate(s, SETTINGS, DURATION, sample_every=1.0)
        best = min(best, time.perf_counter() - t0)
    assert traj.ok, traj.status
    return traj.steps / best, sum(e.kind == "dock" for e in traj.events)


def main() -> None:
    sizes = (10, 50, 100)
    print(f"{'scene':>8} {'modules':>8} {'steps/s':>10} {'us/step':>9} {'us/step/module':>15} {'docks in 10 s':>14}")
    figures = []
    for meeting in (False, True):
        name = "meeting" if meeting else "apart"
        per_step = []
        for n in sizes:
            sps, docks = measure(n, meeting)
            per_step.append(1.0 / sps)
            print(f"{name:>8} {n:>8} {sps:>10,.0f} {1e6 / sps:>9.1f} {1e6 / sps / n:>15.2f} {docks:>14}")
            figures += [(f"{name}, {n} modules", sps, "steps/s"), (f"{name}, {n} modules, docks", docks, "in 10 s")]
        exponent = np.polyfit(np.log(sizes), np.log(per_step), 1)[0]
        print(f"{name:>8}: time per step ~ N^{exponent:.2f} (fitted over N = {', '.join(map(str, sizes))})")
        figures.append((f"{name}, exponent of time per step in N", exponent, ""))
    record.write("bench_scenes", figures)


if __name__ == "__main__":
    main()
