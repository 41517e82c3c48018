"""Simulated physics steps per second on one core, for snakes of 1, 6 and 15 modules.

Target (issue 2): at least 100,000 steps/s for a 6-module robot (a 35 s episode in under 50 ms), and time
per step growing no faster than linearly with the number of modules. Prints a table; asserts nothing.
Run: .venv/bin/python benchmarks/bench_physics.py
"""

from __future__ import annotations

import time

import neubot as nb

DURATION = 35.0
REPEATS = 5


def steps_per_second(n_modules: int) -> tuple[float, float]:
    if n_modules == 1:
        robot = nb.Robot()
        robot.add_module()
    else:
        robot = nb.structures.snake(n_modules)
    robot = robot.with_controller(nb.SineController(amplitude=3.0, frequency=1.0, phase_lag=2.5))
    best = float("inf")
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        traj = nb.simulate(robot, duration=DURATION, sample_every=1.0)
        best = min(best, time.perf_counter() - t0)
    assert traj.ok, traj.status
    return traj.steps / best, best


def main() -> None:
    print(f"{'modules':>8} {'steps/s':>12} {'us/step':>9} {'us/step/module':>15} {'35 s episode':>13}")
    for n in (1, 6, 15):
        sps, wall = steps_per_second(n)
        print(f"{n:>8} {sps:>12,.0f} {1e6 / sps:>9.2f} {1e6 / sps / n:>15.2f} {wall * 1e3:>10.1f} ms")
    print("target: >= 100,000 steps/s at 6 modules (35 s episode < 50 ms)")


if __name__ == "__main__":
    main()
