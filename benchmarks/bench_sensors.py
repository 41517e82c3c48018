"""What the face sensors cost: physics steps per second of a 6-module CPG snake with and without them.

Target (issue 12): sensors cost under 10% of the step. Compared: no sensor; 6 light sensors (head and tail);
the same with occlusion (a ray test per sensor and light each step); 6 proximity sensors (a ray test each)
among 4 obstacles; and the light sensors feeding the CPG's drive. Prints a table; asserts nothing.
Run: .venv/bin/python benchmarks/bench_sensors.py
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

import neubot as nb

DURATION = 35.0
REPEATS = 7
HEAD_TAIL = [(0, 0), (0, 1), (0, 3), (5, 1), (5, 2), (5, 3)]  # free faces of the snake's first and last modules
LIGHTS = [nb.Light((1.5, -1.0, 0.0))]
OBSTACLES = [nb.Obstacle((x, y, 0.0), (0.3, 0.3, 0.6)) for x, y in ((1, 1), (-1, 1), (1, -1), (-1, -1))]


def snake(kind=None, occlusion=False, feedback=False):
    genome = nb.CpgRobotGenome(nb.structures.snake(6))
    robot = genome.decode(genome.random(np.random.default_rng(1)))
    for m, f in HEAD_TAIL if kind else ():
        robot.add_sensor(m, f, kind, occlusion=occlusion)
    if feedback:
        gains = tuple(np.random.default_rng(2).uniform(-0.3, 0.3, 2 * len(robot.sensors)))
        robot.controller = replace(robot.controller, feedback=gains, feedback_normalise=True)
    return robot


def steps_per_second(robot, **env) -> float:
    best = float("inf")
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        traj = nb.simulate(robot, duration=DURATION, **env)
        best = min(best, time.perf_counter() - t0)
    assert traj.ok, traj.status
    return traj.steps / best


def main() -> None:
    cases = [
        ("no sensors", snake(), {}),
        ("no sensors, 1 light and 4 obstacles", snake(), dict(lights=LIGHTS, obstacles=OBSTACLES)),
        ("6 light sensors, 1 light", snake("light"), dict(lights=LIGHTS)),
        ("6 light sensors with occlusion", snake("light", occlusion=True), dict(lights=LIGHTS)),
        ("6 light sensors feeding the CPG", snake("light", feedback=True), dict(lights=LIGHTS)),
        ("6 proximity sensors, 4 obstacles", snake("proximity"), dict(obstacles=OBSTACLES)),
    ]
    base = None
    print(f"{'6-module CPG snake, 35 s episodes':<40} {'steps/s':>10} {'us/step':>8} {'cost':>7}")
    for name, robot, env in cases:
        sps = steps_per_second(robot, **env)
        base = base or sps
        print(f"{name:<40} {sps:>10,.0f} {1e6 / sps:>8.2f} {100 * (base / sps - 1):>+6.1f}%", flush=True)
    print("target: sensors cost < 10% of the step")


if __name__ == "__main__":
    main()
