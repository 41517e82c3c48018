"""Steps per second for scenes of 10, 50 and 100 lone modules with magnets on (issue 11), and the exponent
of the time per step against the number of modules (1: linear; all pairs would tend to 2).

Two scenes per size, best of three runs of 10 s each:
- "meeting": the modules sit on a square grid 0.25 m apart (their magnets' spheres just apart), with
  random headings from a fixed seed, each swimming forward on two jets, so that they meet, push and dock
  into clusters: contacts, magnets, docking and the joints of the clusters (ODE's step of an island of
  k joints costs more than k times one) all run.
- "apart": the same grid 0.5 m apart, all swimming the same way: the broad phase alone (no pair within
  reach), the cost that should grow linearly.
Then docked clusters (issue 21): lattices of 27 to 400 lone modules face to face (nb.Scene.lattice), which
dock at the first step into one cluster of up to 1,000 joints, timed over 2 s (the first step, which docks
them all, left out): ms per step with QuickStep (above Settings.dense_joints, the default) and, up to 64
modules, with the dense solve, in the same run; the fitted exponent; targets 200 modules at most 10 ms a
step, growth at most N^1.3.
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
    print(f"{record.versions(('numpy',))}; {record.machine()}")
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
    figures += clusters()
    figures += accuracy()
    record.write("bench_scenes", figures)


def accuracy() -> list:
    """How far QuickStep's answers lie from the dense solve's: a 27-module cluster pushed and turned for
    3 s, and a 6-module sine snake stepped all by QuickStep (dense_joints=0) for 10 s."""
    print("\nQuickStep against the dense solve (largest difference of a module's position)")
    scene = nb.Scene.lattice(3, 3, 3)
    scene.parts[0].modules[0].external_force = (0.5, 0.2, 0.0)
    scene.parts[-1].modules[0].external_torque = (0.0, 0.0, 0.05)
    snake = nb.structures.snake(6).with_controller(nb.SineController())
    figures = []
    for name, thing, settings, duration in (
        ("27-module cluster, pushed", scene, CLUSTER, 3.0),
        ("6-module sine snake", snake, nb.Settings(), 10.0),
    ):
        exact = nb.simulate(thing, settings.replace(dense_joints=10**9), duration=duration)
        moved = 1000 * np.linalg.norm(exact.com[-1] - exact.com[0])
        for iterations in (20, 40, 100):
            quick = nb.simulate(thing, settings.replace(dense_joints=0, quick_iterations=iterations), duration=duration)
            off = 1000 * np.abs(quick.positions - exact.positions).max()
            print(f"  {name}, {iterations} iterations: {off:.3f} mm after {duration:g} s (it moved {moved:.0f} mm)")
            figures.append((f"{name}, QuickStep {iterations} iterations, largest offset", off, "mm"))
    return figures


CLUSTERS = ((3, 3, 3), (4, 4, 4), (5, 5, 5), (6, 6, 6), (10, 8, 5))
CLUSTER = nb.Settings(magnets=True, seabed=False)


def ms_per_step(scene: nb.Scene, settings: nb.Settings, duration: float = 2.0) -> tuple[float, int]:
    """Wall ms per step after the first (where every pair docks), and the joints the cluster ends with."""
    first = nb.simulate(scene, settings, duration=settings.dt, sample_every=settings.dt)
    t0 = time.perf_counter()
    traj = nb.simulate(scene, settings, duration=duration, sample_every=duration)
    wall = time.perf_counter() - t0
    t1 = time.perf_counter()
    nb.simulate(scene, settings, duration=settings.dt, sample_every=settings.dt)
    once = time.perf_counter() - t1  # placing and the docking step, taken out of the total
    assert traj.ok and first.ok, traj.status
    steps = round(duration / settings.dt)
    return 1000 * (wall - once) / (steps - 1), sum(e.kind == "dock" for e in traj.events)


def clusters() -> list:
    print(f"\n{'docked cluster':>15} {'modules':>8} {'joints':>7} {'QuickStep ms/step':>18} {'dense ms/step':>14}")
    figures, sizes, times = [], [], []
    for shape in CLUSTERS:
        n = shape[0] * shape[1] * shape[2]
        scene = nb.Scene.lattice(*shape)
        quick, joints = ms_per_step(scene, CLUSTER)
        dense = ms_per_step(scene, CLUSTER.replace(dense_joints=10**9))[0] if n <= 64 else None
        sizes.append(n)
        times.append(quick)
        shown = f"{dense:14.2f}" if dense is not None else f"{'(not run)':>14}"
        print(f"{'x'.join(map(str, shape)):>15} {n:>8} {joints:>7} {quick:>18.2f} {shown}")
        figures.append((f"docked cluster of {n} modules, QuickStep", quick, "ms/step"))
        if dense is not None:
            figures.append((f"docked cluster of {n} modules, dense solve", dense, "ms/step"))
    exponent = np.polyfit(np.log(sizes), np.log(times), 1)[0]
    at_200 = float(np.exp(np.interp(np.log(200), np.log(sizes), np.log(times))))
    print(
        f"docked clusters: time per step ~ N^{exponent:.2f} over N = {sizes[0]}-{sizes[-1]}; "
        f"about {at_200:.1f} ms a step at 200 modules"
    )
    print("targets: at most 10 ms a step at 200 modules, growth at most N^1.3")
    return figures + [
        ("docked clusters, exponent of time per step in N", exponent, ""),
        ("docked cluster of 200 modules (interpolated)", at_200, "ms/step"),
    ]


if __name__ == "__main__":
    main()
