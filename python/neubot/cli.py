"""Command line: `neubot evolve` (the README's main job), `neubot demo` and `neubot simulate FILE`."""
from __future__ import annotations

import argparse
import sys
import time

import numpy as np


def _report(traj, wall: float) -> None:
    print(f"status            {traj.status}")
    wall_text = f", {wall * 1e3:.1f} ms wall ({traj.steps / wall:,.0f} steps/s)" if wall > 0 else ""
    print(f"simulated         {traj.duration:g} s in {traj.steps} steps{wall_text}")
    print(f"start -> end (m)  {np.round(traj.com[0], 3)} -> {np.round(traj.com[-1], 3)}")
    print(f"net speed         {traj.speed_m_per_min:.2f} m/min")
    for e in traj.events:
        print(f"event             t={e.t:.2f} s {e.kind} {'joint ' + str(e.joint) if e.joint >= 0 else ''} {e.detail}")


def _demo(args) -> int:
    import neubot as nb

    settings = nb.Settings.load(args.settings) if args.settings else nb.Settings()
    robot = nb.structures.snake(args.modules).with_controller(
        nb.SineController(amplitude=args.amplitude, frequency=args.frequency, phase_lag=args.phase_lag))
    print(f"neubot demo: a {args.modules}-module snake with a sine controller "
          f"(amplitude {args.amplitude} rad, {args.frequency} Hz, phase lag {args.phase_lag} rad), "
          f"{args.duration:g} s in water")
    t0 = time.perf_counter()
    traj = nb.simulate(robot, settings=settings, duration=args.duration, sample_every=1.0)
    _report(traj, time.perf_counter() - t0)
    return 0 if traj.ok else 1


def _simulate(args) -> int:
    import neubot as nb

    settings = nb.Settings.load(args.settings) if args.settings else nb.Settings()
    robot = nb.Robot.load(args.robot, settings)
    t0 = time.perf_counter()
    traj = nb.simulate(robot, settings=settings, duration=args.duration, sample_every=args.sample_every)
    _report(traj, time.perf_counter() - t0)
    return 0 if traj.ok else 1


def _evolve(args) -> int:
    from . import experiments
    from .settings import Settings

    settings = Settings.load(args.settings) if args.settings else Settings()
    out = args.out or f"runs/{args.structure}-{args.controller}-seed{args.seed}"
    print(f"neubot evolve: the {args.controller} controller of the {args.structure} (thesis ch. "
          f"{'10' if args.controller == 'cpg' else '8'}), fitness no. {args.fitness} of Table 10.1, "
          f"population {args.population}, {args.children} children a generation, {args.generations} "
          f"generations, seed {args.seed}, {args.threads} threads")
    result = experiments.evolve(args.structure, args.controller, args.fitness, args.generations,
                                args.population, args.children, args.seed, args.threads, settings, out=out)
    print(result.summary())
    _report(result.trajectory, 0.0)
    print(f"wrote {out}/best_genes.json, best_robot.json, best_trajectory.npz, history.csv and ga.sqlite "
          f"(the same command with more --generations continues the run)")
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="neubot", description="Simulate and evolve underwater modular robots.")
    sub = p.add_subparsers(dest="command", required=True)

    d = sub.add_parser("demo", help="simulate a predefined robot swimming and print what it did")
    d.add_argument("--modules", type=int, default=6)
    d.add_argument("--amplitude", type=float, default=3.0)
    d.add_argument("--frequency", type=float, default=1.0)
    d.add_argument("--phase-lag", type=float, default=2.5)
    d.add_argument("--duration", type=float, default=30.0)
    d.add_argument("--settings", help="a settings file (thesis Table A.1 grammar)")
    d.set_defaults(run=_demo)

    s = sub.add_parser("simulate", help="simulate a robot file (.json or thesis structure format)")
    s.add_argument("robot")
    s.add_argument("--duration", type=float, default=30.0)
    s.add_argument("--sample-every", type=float, default=1.0)
    s.add_argument("--settings")
    s.set_defaults(run=_simulate)

    e = sub.add_parser("evolve", help="evolve the controller of a predefined robot (thesis ch. 8, 10)")
    e.add_argument("--structure", default="snake", choices=["snake", "tetrapod", "arrow", "spiral"])
    e.add_argument("--controller", default="cpg", choices=["cpg", "sine"])
    e.add_argument("--fitness", type=int, default=1, choices=[1, 2, 3, 4, 5], help="Table 10.1 number")
    e.add_argument("--generations", type=int, default=30)
    e.add_argument("--population", type=int, default=100)
    e.add_argument("--children", type=int, default=50)
    e.add_argument("--seed", type=int, default=1)
    e.add_argument("--threads", type=int, default=2)
    e.add_argument("--settings")
    e.add_argument("--out", help="output folder (default runs/STRUCTURE-CONTROLLER-seedSEED)")
    e.set_defaults(run=_evolve)

    args = p.parse_args(argv)
    try:
        return args.run(args)
    except (ValueError, OSError) as e:
        print(f"neubot: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
