"""Phototaxis, the thesis's future work (ch. 12): an evolved robot that turns towards a light placed at
90 degrees to its heading and reaches it, with the light sensors feeding the CPG's drive, against the
same robot with its feedback cut.

    .venv/bin/python examples/phototaxis.py snake      # or arrow
    .venv/bin/python examples/phototaxis.py snake --generations 4 --population 8   # a quick look

The robot's heading is the direction its body points at placement: from the centre of its last module to
that of its first (module 0, the head), in the horizontal plane. The GA of ch. 9.2.2 evolves the ch. 10
genome with feedback genes (CpgRobotGenome(feedback=True): gait and 2 x n_sensors gains together), each
robot evaluated four times, with a light `--distance` m ahead, behind, left and right of its start,
fitness reach_light (1 / (1 + final distance)) averaged: a robot that cannot steer can do well for one
light at most. Then the evolved robot meets 20 light positions not used in evolution, at 90 degrees +- 25
to its heading, left and right, 0.75-1.5 m away (seeded): success = its centre of mass comes within
`--reach` m of the light. Against it: the same robot with its gains set to zero (the same gait, blind), and
the same robot evolved by the same GA under the same fitness without feedback genes (the thesis's genome:
the best a fixed gait can do among the four lights), on the same lights. Robots, results, the first test's
trajectories and paths.png (the tests from above) go to runs/phototaxis-<structure>/.

With --gait-generations G the evolution is incremental (for the arrow, whose random robots all lose a
joint): first the thesis's ch. 10 genome is evolved for speed alone for G generations (fitness generic, in
the dark, --gait-duration s, robots that lose a joint ranked last), then the GA among the four lights
starts from that population (nb.GA(initial=...)), each gait with random gains for the robot with feedback
and as it is for the robot without; both robots start from the same gaits. --fitness closest scores
the smallest distance to the light instead of the final one (what the tests count): under reach_light a
fast robot that swims past a light scores below one that stays at its start. The arrow's run
(benchmarks/results/phototaxis_arrow_2026-12-14.txt):

    .venv/bin/python examples/phototaxis.py arrow --gait-generations 40 --generations 40 --duration 60 \
        --test-duration 120 --drive-range 0.2 1.3 --max-gain 0.15 --fitness closest --threads 1
"""

from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace
from pathlib import Path

import numpy as np

import neubot as nb
from neubot.sim import fitness


def seeing(robot: nb.Robot) -> nb.Robot:
    """The robot with an occludable light sensor on every free face of its first and last modules whose
    normal is horizontal at placement (the head and the tail look left, right, forwards and back)."""
    from neubot.model.geometry import face_normal_world

    robot = robot.copy()
    for m in (0, robot.n_modules - 1):
        for face in range(6):
            n = face_normal_world(robot.modules[m].orientation, face)
            if robot.neighbour(m, face) is None and abs(n[2]) < 0.5:
                robot.add_sensor(m, face, "light", occlusion=True)
    return robot


def heading(robot) -> np.ndarray:
    """Unit horizontal direction from the last module's centre to the head's (module 0), as placed."""
    d = np.subtract(robot.modules[0].position, robot.modules[-1].position)[:2]
    return d / np.linalg.norm(d)


def light_at(start, direction, angle: float, distance: float) -> nb.Light:
    """A light `distance` m from `start`, turned `angle` rad (counter-clockwise) from the horizontal
    `direction`."""
    c, s = np.cos(angle), np.sin(angle)
    d = np.array([c * direction[0] - s * direction[1], s * direction[0] + c * direction[1]])
    return nb.Light((start[0] + distance * d[0], start[1] + distance * d[1], start[2]))


def steering_arguments(doc: str) -> argparse.ArgumentParser:
    """The options the steering examples share: the structure, the GA's budget, the gains' bound, the seed
    and the threads."""
    p = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("structure", nargs="?", default="snake", choices=["snake", "arrow", "tetrapod", "spiral"])
    p.add_argument("--generations", type=int, default=30)
    p.add_argument("--population", type=int, default=30)
    p.add_argument("--children", type=int, default=15)
    p.add_argument("--max-gain", type=float, default=1.0)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--threads", type=int, default=2)
    return p


def write_result(out: Path, args, **figures) -> None:
    """The run's options and figures, as result.json in `out`."""
    (out / "result.json").write_text(json.dumps({"args": vars(args), **figures}, indent=1))


def evolve(genome, task: nb.Task, fitness_function, args, seed: int, generations: int | None = None, initial=()):
    """The GA (no store: nothing here resumes) of `genome` on `task`, run for --generations (or
    `generations`) on --threads threads."""
    with ThreadPoolExecutor(args.threads) as pool:
        ga = nb.GA(
            genome,
            task,
            fitness_function,
            population=args.population,
            children=args.children,
            seed=seed,
            executor=pool,
            progress=False,
            initial=initial,
        )
        ga.run(args.generations if generations is None else generations)
    return ga


def evolve_gait(structure: str, args):
    """Stage 1 of the incremental evolution (--gait-generations): the thesis's ch. 10 genome (no feedback
    genes) evolved for speed alone, as in ch. 10: fitness generic, in the dark, --gait-duration s
    episodes, robots that lose a joint ranked last. Its final population, best first, and how long it took."""
    t0 = time.time()
    robot = seeing(nb.structures.STRUCTURES[structure]())
    genome = nb.CpgRobotGenome(robot, max_range=nb.structures.MAX_RANGE[structure])
    task = nb.Task(duration=args.gait_duration)
    ga = evolve(genome, task, fitness.generic, args, args.seed, generations=args.gait_generations)
    best = genome.decode(ga.best.genes)
    dark = nb.simulate(best, duration=args.gait_duration)
    print(
        f"{structure}, gait (stage 1, {args.gait_generations} generations): evolved fitness {ga.best.fitness:.3f} "
        f"(generic, {args.gait_duration:g} s); {dark.speed_m_per_min:.2f} m/min; "
        f"{sum(np.isfinite(i.fitness) for i in ga.population)}/{len(ga.population)} of its population intact "
        f"[{time.time() - t0:.0f} s]",
        flush=True,
    )
    return [i.genes for i in ga.population]


FITNESS = {"reach": fitness.reach_light, "closest": fitness.closest_to_light}


def reached(traj, radius: float) -> bool:
    return traj.ok and float(np.min(fitness.light_distance(traj))) < radius


def start_of(robot) -> np.ndarray:
    """The centre of the placed robot's modules (equal masses: its centre of mass)."""
    return np.mean([m.position for m in robot.modules], axis=0)


def evolve_among_lights(structure: str, args, feedback: bool, gaits=()):
    """The ch. 10 genome (with feedback genes or without) evolved among four lights: the best robot and its
    fitness. gaits (stage 1's population): the initial population, each with random gains when feedback."""
    robot = seeing(nb.structures.STRUCTURES[structure]())
    start, direction = start_of(robot), heading(robot)
    around = tuple(nb.Trial((light_at(start, direction, a, args.distance),)) for a in np.arange(4) * np.pi / 2)
    task = nb.Task(duration=args.duration, trials=around, broken="fail" if args.keep_intact else "pieces")
    genome = nb.CpgRobotGenome(
        robot,
        max_range=nb.structures.MAX_RANGE[structure],
        **(dict(feedback=True, max_gain=args.max_gain, drive_range=args.drive_range) if feedback else {}),
    )
    rng = np.random.default_rng([args.seed, 1])  # the seeded gains
    initial = [np.concatenate([g, rng.uniform(-args.max_gain, args.max_gain, genome.n_gains)]) for g in gaits]
    ga = evolve(genome, task, FITNESS[args.fitness], args, args.seed, initial=initial)
    broken = sum(i.outcome is not None and i.outcome.status == "broken" for i in ga.population)
    return genome.decode(ga.best.genes), ga.best.fitness, broken


def test_lights(start, direction, n: int, seed: int):
    """n light positions, half on each side: 90 degrees +- 25, 0.75-1.5 m away."""
    rng = np.random.default_rng(seed)
    sides = np.repeat([1, -1], n // 2)
    angles = sides * (np.pi / 2 + rng.uniform(-1, 1, n) * np.radians(25))
    distances = rng.uniform(0.75, 1.5, n)
    return [light_at(start, direction, a, d) for a, d in zip(angles, distances)]


def main() -> None:
    p = steering_arguments(__doc__)
    p.add_argument("--duration", type=float, default=60.0, help="episode length [s]")
    p.add_argument(
        "--test-duration", type=float, default=None, help="of the 20 test episodes [s] (default: --duration)"
    )
    p.add_argument(
        "--gait-generations",
        type=int,
        default=0,
        help="incremental evolution: first evolve the gait alone for speed for this many generations (ch. 10: "
        "fitness generic, in the dark, --gait-duration s), then start the GA among the lights from that "
        "population (with random gains); 0: from random robots",
    )
    p.add_argument("--gait-duration", type=float, default=30.0, help="episode length of the gait's evolution [s]")
    p.add_argument("--distance", type=float, default=1.0, help="of the training lights [m]")
    p.add_argument(
        "--fitness",
        choices=sorted(FITNESS),
        default="reach",
        help="among the training lights: reach (reach_light, 1 / (1 + final distance)) or closest "
        "(1 / (1 + smallest distance))",
    )
    p.add_argument(
        "--drive-range", type=float, nargs=2, default=None, help="clip of the fed-back drive (default 0.8 1.3)"
    )
    p.add_argument("--reach", type=float, default=0.3, help="success radius [m]")
    p.add_argument("--tests", type=int, default=20)
    p.add_argument("--no-baseline", dest="baseline", action="store_false", help="skip the robot without feedback")
    p.add_argument(
        "--allow-broken",
        dest="keep_intact",
        action="store_false",
        help="a robot that loses a joint still scores (by default it ranks last, as in the ch. 10 runs)",
    )
    p.add_argument(
        "--load",
        action="store_true",
        help="test the robots of a previous run (robot-*.json); evolve only those missing",
    )
    args = p.parse_args()
    test_duration = args.duration if args.test_duration is None else args.test_duration
    staged = f"-staged{args.gait_generations}" if args.gait_generations else ""
    out = Path(f"runs/phototaxis-{args.structure}{staged}{'' if args.keep_intact else '-allow-broken'}")
    out.mkdir(parents=True, exist_ok=True)

    t0 = time.time()
    evolved, scores = {}, {}
    kinds = (("feedback", True),) + ((("evolved without feedback", False),) if args.baseline else ())
    gaits: list = []
    for name, feedback in kinds:
        path = out / f"robot-{name.replace(' ', '_')}.json"
        if args.load and path.exists():  # the robot a previous run evolved: its tests and picture again
            evolved[name], scores[name] = nb.Robot.load(path), float("nan")
            broken = ""
        else:
            if args.gait_generations and not gaits:  # one gait population for both robots
                gaits = evolve_gait(args.structure, args)
            evolved[name], scores[name], n_broken = evolve_among_lights(args.structure, args, feedback, gaits)
            evolved[name].save(path)
            broken = f"; {n_broken}/{args.population} of its final population lost a joint"
        dark = nb.simulate(evolved[name], duration=args.duration)
        print(
            f"{args.structure}, {name}: evolved fitness {scores[name]:.3f} (mean "
            f"{FITNESS[args.fitness].__name__} over the 4 training lights{broken}); in the dark "
            f"{dark.speed_m_per_min:.2f} m/min [{time.time() - t0:.0f} s]",
            flush=True,
        )
    seeing_robot = evolved["feedback"]
    gains = np.reshape(seeing_robot.controller.feedback, (2, -1))
    blind_robot = seeing_robot.with_controller(replace(seeing_robot.controller, feedback=(0.0,) * gains.size))
    direction, start = heading(seeing_robot), start_of(seeing_robot)
    print(
        f"{len(seeing_robot.sensors)} light sensors {seeing_robot.sensor_names}, heading "
        f"({direction[0]:+.2f}, {direction[1]:+.2f}); gains {np.round(gains, 2).tolist()}",
        flush=True,
    )
    lights = test_lights(start, direction, args.tests, args.seed + 100)
    rows, paths = [], {}
    tested = (
        (seeing_robot, "feedback"),
        (blind_robot, "feedback cut"),
        *(((evolved["evolved without feedback"], "evolved without feedback"),) if args.baseline else ()),
    )
    for robot_, name in tested:
        trajs = nb.simulate_many(
            [robot_] * len(lights), duration=test_duration, threads=args.threads, lights=[[x] for x in lights]
        )
        hits = [reached(t, args.reach) for t in trajs]
        lost = sum(any(e.kind == "joint_broken" for e in t.events) for t in trajs)
        final = [float(fitness.light_distance(t)[-1]) for t in trajs]
        first = [float(fitness.light_distance(t)[0]) for t in trajs]
        closest = [float(np.min(fitness.light_distance(t))) for t in trajs]
        left = len(lights) // 2  # test_lights puts the left ones first
        rows.append(
            {
                "robot": name,
                "success": int(sum(hits)),
                "final_distance": final,
                "start_distance": first,
                "closest_distance": closest,
                "lost_a_joint": int(lost),
            }
        )
        halved = sum(f < d / 2 for f, d in zip(final, first))
        print(
            f"  {name:>24}: reached {sum(hits)}/{len(lights)} lights (within {args.reach} m), ended nearer than "
            f"half the start distance for {halved}/{len(lights)}; distance to the light: median "
            f"{np.median(first):.2f} m at the start, {np.median(final):.2f} m at the end; lost a joint in "
            f"{lost}/{len(lights)}; closest approach: median {np.median(closest):.2f} m; reached "
            f"{sum(hits[:left])} on the left, {sum(hits[left:])} on the right",
            flush=True,
        )
        trajs[0].save(out / f"test0-{name.replace(' ', '_')}.npz")
        paths[name] = (trajs, hits)
    picture(paths, start, direction, args, test_duration).savefig(out / "paths.png", dpi=90)
    if not args.load:  # the evolution's record stays that of the run that evolved the robot
        write_result(
            out,
            args,
            heading=direction.tolist(),
            fitness=scores,
            gains=gains.tolist(),
            tests=rows,
            seconds=time.time() - t0,
        )
    print(f"written to {out} (paths.png: the 20 tests from above) [{time.time() - t0:.0f} s]")


def picture(paths, start, direction, args, duration: float):
    """The test episodes from above, one panel per robot: each light (a star, filled when reached) and the
    centre of mass's path to it, in the same colour."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(5.5 * len(paths), 5.2))
    axes = fig.subplots(1, len(paths), sharex=True, sharey=True)
    for ax, (name, (trajs, hits)) in zip(axes, paths.items()):
        for k, (traj, hit) in enumerate(zip(trajs, hits)):
            color = f"C{k % 10}"
            light = traj.lights[0].position
            ax.plot(traj.com[:, 0], traj.com[:, 1], color=color, lw=1)
            ax.plot(light[0], light[1], "*", ms=11, color=color, mfc=color if hit else "white")
        ax.arrow(*start[:2], *(0.3 * direction), width=0.01, color="k")
        ax.set(title=f"{args.structure}, {name}: reached {sum(hits)}/{len(hits)}", xlabel="x [m]", aspect="equal")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("y [m]")
    fig.suptitle(f"{duration:g} s episodes; the arrow: the heading at the start; filled star: within {args.reach} m")
    return fig


if __name__ == "__main__":
    main()
