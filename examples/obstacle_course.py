"""An obstacle course, the thesis's future work (ch. 12, "sensory feedback to try to avoid obstacles"): an
evolved snake that swims round a pillar to a light behind it, with light and proximity sensors feeding the
CPG's drive, against the same robot with its feedback cut, and with only its proximity feedback cut.

    .venv/bin/python examples/obstacle_course.py --threads 1
    .venv/bin/python examples/obstacle_course.py --generations 3 --population 6 --duration 20   # a quick look

A course: a light `--distance` m from the robot's start and a square pillar (`--pillar` m wide, from the
seabed to 1.5 m above the start: the robot can swim neither over nor under it) halfway between them,
turned to face the start, so that the straight line to the light runs into it. The robot: the 6-module
snake with examples/phototaxis.py's occluded light sensors on the free horizontal faces of its head and tail
(the pillar hides the light from those behind it) and a proximity sensor (`--range` m) on each of the same
faces. The GA of ch. 9.2.2 evolves the ch. 10 genome with feedback genes (gait and 2 x 12 gains together),
each robot evaluated on four courses, the light ahead, behind, left and right of its heading (each with its
own pillar: one nb.Trial(lights, obstacles) of the task each), fitness obstacle_course (reach_light times the
fraction of samples, every `--sample-every` s, in which no module came within `--margin` m of the pillar)
averaged.

Then it meets 20 courses not used in evolution (seeded from --seed + 100): the light in a random direction,
0.75-1.25 x `--distance` m away, the pillar halfway with a random sideways offset of up to a quarter of its
width (the straight line still runs into it). Success = the centre of mass comes within `--reach` m of the
light and no module ever touches the pillar (fitness.clearance > margin at every sample, sampled every
`--test-sample` s, finer than in evolution). Against it: the same robot with all its gains set to zero
(blind: the same gait), with only its proximity gains set to zero (light alone), and with the proximity
sensors' constant part kept but their sensing cut ("proximity constant": they read their range when nothing
is near, so their gains also shift the drive by range x gain; that shift is added to the drive genes and
the gains set to zero). Robots, results, the
first test's trajectories and paths.png (the tests from above, pillars drawn) go to
runs/obstacle-course-<structure>/.
"""

from __future__ import annotations

import time
from dataclasses import replace
from functools import partial
from pathlib import Path

import numpy as np
from phototaxis import evolve, heading, light_at, reached, seeing, start_of, steering_arguments, write_result

import neubot as nb
from neubot.sim import fitness

PILLAR_TOP = 1.5  # [m] above the start


def sensing(robot: nb.Robot, range_: float) -> nb.Robot:
    """phototaxis.seeing()'s robot (occluded light sensors on the free horizontal faces of head and tail)
    with a proximity sensor on each of those faces too, after the light sensors."""
    robot = seeing(robot)
    for s in list(robot.sensors):
        robot.add_sensor(s.module, s.face, "proximity", range=range_)
    return robot


def course(start, direction, angle: float, distance: float, offset: float, args) -> tuple[nb.Light, nb.Obstacle]:
    """The light `distance` m from `start`, turned `angle` rad from `direction`, and a square pillar
    halfway to it, `offset` m to its left (negative: right), a face towards the start; from the seabed to
    PILLAR_TOP m above the start."""
    light = light_at(start, direction, angle, distance)
    along = (np.asarray(light.position) - start)[:2] / distance
    side = np.array([-along[1], along[0]])
    x, y = start[:2] + 0.5 * distance * along + offset * side
    bottom, top = nb.Settings().seabed_z, start[2] + PILLAR_TOP
    yaw = np.arctan2(along[1], along[0])
    pillar = nb.Obstacle(
        (x, y, (bottom + top) / 2),
        (args.pillar, args.pillar, top - bottom),
        (np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)),
    )
    return light, pillar


def training_courses(start, direction, args):
    """Four courses: the light `--distance` m ahead, left, behind and right, a pillar halfway on the line."""
    return [course(start, direction, a, args.distance, 0.0, args) for a in np.arange(4) * np.pi / 2]


def test_courses(start, direction, n: int, seed: int, args):
    """n courses: a random direction, 0.75-1.25 x --distance m, the pillar's sideways offset up to a
    quarter of its width."""
    rng = np.random.default_rng(seed)
    angles = rng.uniform(0, 2 * np.pi, n)
    distances = rng.uniform(0.75, 1.25, n) * args.distance
    offsets = rng.uniform(-0.25, 0.25, n) * args.pillar
    return [course(start, direction, a, d, o, args) for a, d, o in zip(angles, distances, offsets)]


def main() -> None:
    p = steering_arguments(__doc__)
    p.add_argument("--duration", type=float, default=150.0, help="episode length [s]")
    p.add_argument("--distance", type=float, default=1.5, help="of the training lights [m]")
    p.add_argument("--pillar", type=float, default=0.2, help="the pillar's width [m]")
    p.add_argument("--range", type=float, default=0.5, help="of the proximity sensors [m]")
    p.add_argument("--margin", type=float, default=0.02, help="closer than this to the pillar is a touch [m]")
    p.add_argument(
        "--power", type=float, default=1.0, help="of obstacle_course's clear fraction (> 1: a graze costs more)"
    )
    p.add_argument(
        "--drive-range", type=float, nargs=2, default=None, help="clip of the fed-back drive (default 0.8 1.3)"
    )
    p.add_argument("--reach", type=float, default=0.3, help="success radius [m]")
    p.add_argument("--tests", type=int, default=20)
    p.add_argument("--sample-every", type=float, default=0.25, help="sampling of the episodes in evolution [s]")
    p.add_argument("--test-sample", type=float, default=0.1, help="sampling of the test episodes [s]")
    p.add_argument("--load", action="store_true", help="test the robot of a previous run (robot.json)")
    args = p.parse_args()
    out = Path(f"runs/obstacle-course-{args.structure}")
    out.mkdir(parents=True, exist_ok=True)

    t0 = time.time()
    robot = sensing(nb.structures.STRUCTURES[args.structure](), args.range)
    start, direction = start_of(robot), heading(robot)
    score = partial(fitness.obstacle_course, margin=args.margin, power=args.power)
    path = out / "robot.json"
    if args.load and path.exists():
        best, best_fitness = nb.Robot.load(path), float("nan")
    else:
        genome = nb.CpgRobotGenome(
            robot,
            max_range=nb.structures.MAX_RANGE[args.structure],
            feedback=True,
            max_gain=args.max_gain,
            drive_range=args.drive_range,
        )
        task = nb.Task(
            duration=args.duration,
            sample_every=args.sample_every,
            trials=tuple(nb.Trial((light,), (pillar,)) for light, pillar in training_courses(start, direction, args)),
        )
        ga = evolve(genome, task, score, args, args.seed)
        best, best_fitness = genome.decode(ga.best.genes), ga.best.fitness
        best.save(path)
        marks = sorted({0, *range(10, args.generations + 1, 10), args.generations})
        print("best fitness by generation: " + ", ".join(f"{g}: {ga.history.best[g]:.3f}" for g in marks))
    gains = np.reshape(best.controller.feedback, (2, -1))
    proximity = np.array([s.kind == "proximity" for s in best.sensors])
    print(
        f"{args.structure}: evolved fitness {best_fitness:.3f} (mean obstacle_course over the 4 training courses, "
        f"light {args.distance} m, pillar {args.pillar} m wide) [{time.time() - t0:.0f} s]",
        flush=True,
    )
    print(
        f"{len(best.sensors)} sensors {best.sensor_names}, heading ({direction[0]:+.2f}, {direction[1]:+.2f}); "
        f"gains {np.round(gains, 2).tolist()}",
        flush=True,
    )
    blind = best.with_controller(replace(best.controller, feedback=(0.0,) * gains.size))
    light_only = best.with_controller(
        replace(best.controller, feedback=tuple(np.where(proximity, 0.0, gains).reshape(-1).tolist()))
    )
    # proximity sensors read their range when nothing is near, so their gains also shift the drive by a
    # constant (range x gain): keep that and cut the sensing, to tell avoiding from a mere drive offset
    ranges = np.array([s.range for s in best.sensors])
    constant = np.array(best.controller.drive) + (gains * ranges)[:, proximity].sum(1)
    proximity_constant = light_only.with_controller(replace(light_only.controller, drive=tuple(constant.tolist())))
    courses = test_courses(start, direction, args.tests, args.seed + 100, args)
    rows, paths = [], {}
    tested = (
        (best, "feedback"),
        (blind, "feedback cut"),
        (light_only, "proximity cut"),
        (proximity_constant, "proximity constant"),
    )
    for robot_, name in tested:
        trajs = nb.simulate_many(
            [robot_] * len(courses),
            duration=args.duration,
            sample_every=args.test_sample,
            threads=args.threads,
            lights=[[light] for light, _ in courses],
            obstacles=[[pillar] for _, pillar in courses],
        )
        near = [reached(t, args.reach) for t in trajs]
        gap = [float(np.min(fitness.clearance(t))) for t in trajs]
        touched = [g <= args.margin for g in gap]
        hits = [n and not t for n, t in zip(near, touched)]
        final = [float(fitness.light_distance(t)[-1]) for t in trajs]
        first = [float(fitness.light_distance(t)[0]) for t in trajs]
        broken = [any(e.kind == "joint_broken" for e in t.events) for t in trajs]
        z = np.concatenate([np.asarray(t.com)[:, 2] for t in trajs])
        rows.append(
            {
                "robot": name,
                "success": int(sum(hits)),
                "reached": int(sum(near)),
                "touched": int(sum(touched)),
                "lost_a_joint": int(sum(broken)),
                "final_distance": final,
                "start_distance": first,
                "closest_to_pillar": gap,
            }
        )
        print(
            f"  {name:>18}: success {sum(hits)}/{len(courses)} (within {args.reach} m of the light, pillar not "
            f"touched); reached {sum(near)}, touched the pillar {sum(touched)}; distance to the light: median "
            f"{np.median(first):.2f} m at the start, {np.median(final):.2f} m at the end; closest to the pillar: "
            f"median {np.median(gap):.3f} m; lost a joint in {sum(broken)}; centre of mass z "
            f"{z.min():+.2f}..{z.max():+.2f} m [{time.time() - t0:.0f} s]",
            flush=True,
        )
        trajs[0].save(out / f"test0-{name.replace(' ', '_')}.npz")
        paths[name] = (trajs, hits, touched)
    picture(paths, start, direction, args).savefig(out / "paths.png", dpi=90)
    if not args.load:
        write_result(
            out,
            args,
            heading=direction.tolist(),
            fitness=best_fitness,
            gains=gains.tolist(),
            tests=rows,
            seconds=time.time() - t0,
        )
    print(f"written to {out} (paths.png: the {len(courses)} tests from above) [{time.time() - t0:.0f} s]")


def pillar_outline(pillar: nb.Obstacle) -> np.ndarray:
    """(4, 2) corners of the pillar seen from above."""
    from neubot.model.geometry import quat_to_matrix

    half = np.asarray(pillar.size) / 2
    local = np.array([[1, 1, 0], [-1, 1, 0], [-1, -1, 0], [1, -1, 0]]) * half
    return (np.asarray(pillar.position) + local @ quat_to_matrix(pillar.orientation).T)[:, :2]


def picture(paths, start, direction, args):
    """The test courses from above, one panel per robot: each light (a star, filled on success), its pillar
    (outlined in red when touched) and the centre of mass's path, in one colour per course."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(5.5 * len(paths), 5.4))
    axes = fig.subplots(1, len(paths), sharex=True, sharey=True)
    for ax, (name, (trajs, hits, touched)) in zip(axes, paths.items()):
        for k, (traj, hit, touch) in enumerate(zip(trajs, hits, touched)):
            color = f"C{k % 10}"
            light = traj.lights[0].position
            outline = pillar_outline(traj.obstacles[0])
            edge = dict(edgecolor="red", lw=2) if touch else dict(edgecolor=color, lw=0.5)
            ax.fill(*outline.T, facecolor=color, alpha=0.45, **edge)
            ax.plot(traj.com[:, 0], traj.com[:, 1], color=color, lw=1)
            ax.plot(light[0], light[1], "*", ms=11, color=color, mfc=color if hit else "white")
        ax.arrow(*start[:2], *(0.3 * direction), width=0.01, color="k")
        ax.set(
            title=f"{args.structure}, {name}: {sum(hits)}/{len(hits)} (touched {sum(touched)})",
            xlabel="x [m]",
            aspect="equal",
        )
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("y [m]")
    fig.suptitle(
        f"{args.duration:g} s episodes; arrow: the heading at the start; filled star: within {args.reach} m "
        f"without touching the pillar (red outline: touched)"
    )
    return fig


if __name__ == "__main__":
    main()
