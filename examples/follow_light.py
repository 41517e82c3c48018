"""An evolved robot that follows a light moving on a circle (issue 12; the thesis's future work, ch. 12).

    .venv/bin/python examples/follow_light.py snake          # or arrow
    .venv/bin/python examples/follow_light.py snake --generations 3 --population 6   # a quick look

The light goes round a horizontal circle of `--radius` m about the robot's start, counter-clockwise,
starting `--radius` m along +x, once per `--period` s; the episode lasts `--duration` s. The GA evolves the
ch. 10 genome with feedback genes (gait and gains together, as examples/phototaxis.py does) under
follow_light (1 / (1 + mean distance to the light)). Prints the mean distance of the evolved robot and of
the same robot with its gains set to zero, and draws both paths seen from above and from the side
(neubot.viz.plots.trajectory_views) into runs/follow-light-<structure>/paths.png.
"""

from __future__ import annotations

import time
from dataclasses import replace
from pathlib import Path

from phototaxis import evolve, seeing, start_of, steering_arguments

import neubot as nb
from neubot.sim import fitness


def main() -> None:
    p = steering_arguments(__doc__)
    p.add_argument("--radius", type=float, default=1.0)
    p.add_argument("--period", type=float, default=240.0)
    p.add_argument("--duration", type=float, default=120.0)
    p.add_argument("--out", default=None, help="folder (default runs/follow-light-<structure>)")
    args = p.parse_args()
    out = Path(args.out or f"runs/follow-light-{args.structure}")
    out.mkdir(parents=True, exist_ok=True)

    t0 = time.time()
    robot = seeing(nb.structures.STRUCTURES[args.structure]())
    light = nb.Light.circle(start_of(robot), args.radius, args.period, args.duration)
    genome = nb.CpgRobotGenome(
        robot,
        max_range=nb.structures.MAX_RANGE[args.structure],
        feedback=True,
        max_gain=args.max_gain,
    )
    ga = evolve(genome, nb.Task.of(lights=[light], duration=args.duration), fitness.follow_light, args, args.seed)
    best = genome.decode(ga.best.genes)
    blind = best.with_controller(replace(best.controller, feedback=(0.0,) * genome.n_gains))
    print(
        f"{args.structure}: light on a circle of {args.radius} m, {args.period:g} s per turn, {args.duration:g} s "
        f"episodes; evolved fitness {ga.best.fitness:.3f} [{time.time() - t0:.0f} s]",
        flush=True,
    )
    from neubot.viz import plots

    for r, name in ((best, "feedback"), (blind, "no feedback")):
        traj = nb.simulate(r, duration=args.duration, lights=[light])
        d = fitness.light_distance(traj)
        print(
            f"  {name:>11}: distance to the light mean {d.mean():.2f} m, final {d[-1]:.2f} m, max {d.max():.2f} m; "
            f"{traj.speed_m_per_min:.2f} m/min",
            flush=True,
        )
        fig = plots.trajectory_views(traj, title=f"{args.structure} {name}: mean distance {d.mean():.2f} m")
        path = out / f"paths-{name.replace(' ', '_')}.png"
        fig.savefig(path, dpi=90)
        traj.save(out / f"{name.replace(' ', '_')}.npz")
        print(f"     picture: {path}")
    best.save(out / "robot.json")


if __name__ == "__main__":
    main()
