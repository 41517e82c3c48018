"""Steps per second for scenes of 10, 50 and 100 lone modules with magnets on (issue 11), and the exponent
of the time per step against the number of modules (1: linear; all pairs would tend to 2).

The modules sit on a square grid 0.25 m apart (their magnets' spheres just apart), with random headings
from a fixed seed, each swimming forward on two jets, so that they meet, push, and some dock: contacts,
magnets and docking all run. Best of three runs of 10 s each. Prints a table; asserts nothing.
Run: .venv/bin/python benchmarks/bench_scenes.py
"""

from __future__ import annotations

import time

import numpy as np

import neubot as nb

DURATION = 10.0
REPEATS = 3
SETTINGS = nb.Settings(magnets=True, ballast=0.01, seabed=False)


def scene(n: int, seed: int = 0) -> nb.Scene:
    rng = np.random.default_rng(seed)
    side = int(np.ceil(np.sqrt(n)))
    parts = []
    for k in range(n):
        yaw = rng.uniform(-np.pi, np.pi)
        lone = nb.Robot()
        lone.add_module(
            position=(0.25 * (k % side), 0.25 * (k // side), 0.0), orientation=(np.cos(yaw / 2), 0, 0, np.sin(yaw / 2))
        )
        parts.append(lone.with_controller(nb.JetController({0: 0.01, 1: 0.01})))
    return nb.Scene(parts)


def measure(n: int) -> tuple[float, int]:
    s = scene(n)
    best = float("inf")
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        traj = nb.simulate(s, SETTINGS, DURATION, sample_every=1.0)
        best = min(best, time.perf_counter() - t0)
    assert traj.ok, traj.status
    return traj.steps / best, sum(e.kind == "dock" for e in traj.events)


def main() -> None:
    sizes = (10, 50, 100)
    print(f"{'modules':>8} {'steps/s':>10} {'us/step':>9} {'us/step/module':>15} {'docks in 10 s':>14}")
    per_step = []
    for n in sizes:
        sps, docks = measure(n)
        per_step.append(1.0 / sps)
        print(f"{n:>8} {sps:>10,.0f} {1e6 / sps:>9.1f} {1e6 / sps / n:>15.2f} {docks:>14}")
    exponent = np.polyfit(np.log(sizes), np.log(per_step), 1)[0]
    print(f"time per step ~ N^{exponent:.2f} (fitted over N = {', '.join(map(str, sizes))})")


if __name__ == "__main__":
    main()
