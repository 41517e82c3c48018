"""Self-assembly (issue 11): six lone modules, scattered, assemble into the 6-module snake of
structures.snake(6) with their homing controllers, then swim with its CPG. Over 20 seeds: the success
rate (the structure holding the seed at the end is that snake: six modules docked face to face as
structures.snake docks them), the time of the last dock, and the speed of the assembled snakes with an
evolved CPG, beside that of structures.snake(6) itself with the same CPG.

The CPG's genes are those of `examples/evolve_predefined.py snake` (seed 1, N = 40, C = 20, 40
generations, fitness no. 1), saved in benchmarks/results/snake_cpg_genes_2026-12-14.json.
Run: .venv/bin/python benchmarks/bench_self_assembly.py [seeds]
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np
import record

import neubot as nb
from neubot.model.assembly import assembled_robot, self_assembly_scene

SETTINGS = nb.Settings(magnets=True, ballast=0.01, seabed=False)
DURATION = 200.0  # module k starts at 25 (k - 1) s: the last at 100 s
SWIM = 30.0
GENES = json.loads((Path(__file__).parent / "results" / "snake_cpg_genes_2026-12-14.json").read_text())["genes"]


def faces(robot: nb.Robot) -> list[tuple[int, int]]:
    return [(j.parent_face, j.child_face) for j in robot.joints]


def swim_speed(robot: nb.Robot) -> float:
    cpg = nb.CpgRobotGenome(robot, max_range=2).decode(GENES)
    traj = nb.simulate(cpg, nb.Settings(), SWIM, 1.0)
    return traj.speed_m_per_min if traj.ok else float("nan")


def main(seeds: int = 20) -> None:
    snake = nb.structures.snake(6)
    times, speeds, ok = [], [], 0
    t0 = time.perf_counter()
    for seed in range(seeds):
        traj = nb.simulate(self_assembly_scene(6, seed), SETTINGS, DURATION, 1.0)
        built = assembled_robot(traj, 0)
        docks = [e.t for e in traj.events if e.kind == "dock"]
        success = traj.ok and built.n_modules == 6 and faces(built) == faces(snake)
        speed = swim_speed(built) if success else float("nan")
        print(
            f"seed {seed:2d}: {traj.status}, {len(docks)} docks, last at {max(docks, default=float('nan')):6.1f} s, "
            f"{'snake' if success else 'not the snake'}, swims at {speed:.2f} m/min"
        )
        if success:
            ok += 1
            times.append(max(docks))
            speeds.append(speed)
    wall = time.perf_counter() - t0
    print(f"success: {ok}/{seeds} ({100 * ok / seeds:.0f}%)")
    if times:
        print(
            f"time to assemble (last dock): mean {np.mean(times):.1f} s, min {min(times):.1f} s, max {max(times):.1f} s"
        )
        print(
            f"assembled snakes swim with the CPG at {np.mean(speeds):.2f} m/min"
            f" ({min(speeds):.2f} to {max(speeds):.2f})"
        )
        print(f"structures.snake(6) with the same CPG: {swim_speed(snake):.2f} m/min")
    print(f"wall time {wall:.1f} s for {seeds} assemblies of {DURATION:g} s simulated")
    figures = [("seeds", seeds, ""), ("success rate", ok / seeds, "")]
    if times:
        figures += [("time to assemble, mean", np.mean(times), "s"), ("time to assemble, min", min(times), "s")]
        figures += [
            ("time to assemble, max", max(times), "s"),
            ("swim speed with the CPG, mean", np.mean(speeds), "m/min"),
        ]
    record.write("bench_self_assembly", figures)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20)
