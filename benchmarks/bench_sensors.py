"""What the face sensors cost: physics steps per second of a 6-module CPG snake with and without them.

Target (issue 12): sensors cost under 10% of the step. Compared: no sensor; 6 light sensors (head and tail);
the same with occlusion (a ray test per sensor and light each step); 6 proximity sensors (a ray test each)
among 4 obstacles; and the light sensors feeding the CPG's drive with zero gains (the feedback computed
every step, the motion unchanged: the base drive is 1.0, inside the clip). Every case moves the same way, so
the differences are the sensors' cost. Times are the process's CPU time (time.process_time: an episode runs
in the calling thread), so that time spent descheduled by other load on the machine does not count; the
cases are timed in turn, REPEATS rounds, the best of each kept. Prints a table and writes the figures to
benchmarks/results/bench_sensors.csv (record.py); asserts nothing.
Run: .venv/bin/python benchmarks/bench_sensors.py
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np
import record

import neubot as nb

DURATION = 35.0
REPEATS = 25
HEAD_TAIL = [(0, 0), (0, 1), (0, 3), (5, 1), (5, 2), (5, 3)]  # free faces of the snake's first and last modules
LIGHTS = [nb.Light((1.5, -1.0, 0.0))]
OBSTACLES = [nb.Obstacle((x, y, 0.0), (0.3, 0.3, 0.6)) for x, y in ((1, 1), (-1, 1), (1, -1), (-1, -1))]


def snake(kind=None, occlusion=False, feedback=False):
    genome = nb.CpgRobotGenome(nb.structures.snake(6))
    genes = genome.random(np.random.default_rng(1))
    genes[:2] = 1.0  # BS_l, BS_r inside the feedback's clip: zero gains leave the motion as it is
    robot = genome.decode(genes)
    for m, f in HEAD_TAIL if kind else ():
        robot.add_sensor(m, f, kind, occlusion=occlusion)
    if feedback:
        robot.controller = replace(robot.controller, feedback=(0.0,) * (2 * len(robot.sensors)))
    return robot


def seconds(robot, env) -> tuple[float, object]:
    t0 = time.process_time()
    traj = nb.simulate(robot, duration=DURATION, **env)
    return time.process_time() - t0, traj


def main() -> None:
    cases = [
        ("no sensors", snake(), {}),
        ("no sensors, 1 light and 4 obstacles", snake(), dict(lights=LIGHTS, obstacles=OBSTACLES)),
        ("6 light sensors, 1 light", snake("light"), dict(lights=LIGHTS)),
        ("6 light sensors with occlusion", snake("light", occlusion=True), dict(lights=LIGHTS)),
        ("6 occluded light sensors feeding the CPG", snake("light", True, feedback=True), dict(lights=LIGHTS)),
        ("6 proximity sensors, 4 obstacles", snake("proximity"), dict(obstacles=OBSTACLES)),
    ]
    best = [float("inf")] * len(cases)
    for _ in range(REPEATS):
        for k, (_, robot, env) in enumerate(cases):
            wall, traj = seconds(robot, env)
            best[k] = min(best[k], wall)
            assert traj.ok, traj.status
    reference = nb.simulate(cases[0][1], duration=DURATION)
    figures = []
    print(f"{'6-module CPG snake, 35 s episodes':<42} {'steps/s':>10} {'us/step':>8} {'cost':>7}")
    for (name, robot, env), wall in zip(cases, best):
        traj = nb.simulate(robot, duration=DURATION, **env)
        assert np.array_equal(traj.positions, reference.positions), f"{name}: the motion changed"
        sps = traj.steps / wall
        base = reference.steps / best[0]
        cost = 100 * (base / sps - 1)
        print(f"{name:<42} {sps:>10,.0f} {1e6 / sps:>8.2f} {cost:>+6.1f}%", flush=True)
        figures += [(f"{name}: steps per second", sps, "steps/s"), (f"{name}: cost", cost, "%")]
    print("target: sensors cost < 10% of the step")
    record.write("bench_sensors", figures)


if __name__ == "__main__":
    main()
