"""The one call per episode: spec in, Trajectory out (the pipeline of docs/architecture.md).

simulate() converts the plain-data Robot and Settings into the C++ spec, runs the whole episode in C++
with the GIL released, and wraps the arrays. simulate_many() runs independent episodes on C++ threads.
"""

from __future__ import annotations

import math
import os

from neubot import _core
from neubot.model.environment import Light, Obstacle, check_all
from neubot.model.settings import Settings
from neubot.sim.episode_spec import episode_spec
from neubot.sim.trajectory import ARRAYS, Event, Trajectory


def _as_robot(robot):
    """A Scene (or anything with to_robot) runs as the one robot it stands for."""
    return robot.to_robot() if hasattr(robot, "to_robot") else robot


def _environment(robot, lights, obstacles) -> tuple[tuple, tuple]:
    """The lights and obstacles of an episode: a Scene's own first, then those given."""
    return (
        (*getattr(robot, "lights", ()), *check_all(lights, Light, "lights")),
        (*getattr(robot, "obstacles", ()), *check_all(obstacles, Obstacle, "obstacles")),
    )


def _check_robot(robot, settings):
    robot.validate(settings, allow_overlap=True)  # overlap is data ("stacked"), not an error
    if settings.seabed:
        for i, m in enumerate(robot.modules):
            lowest = m.position[2] - m.side * math.sqrt(3) / 2
            if lowest < settings.seabed_z:
                raise ValueError(
                    f"module {i} starts below the seabed (z = {m.position[2]:g} m, seabed at "
                    f"{settings.seabed_z:g} m): move the robot up or lower Settings.seabed_z"
                )


def _trajectory(result, robot, settings, lights, obstacles) -> Trajectory:
    values = result.sensor_values
    return Trajectory(
        **{name: getattr(result, name) for name in ARRAYS},
        sensors={"depth": result.depth, **{name: values[:, k] for k, name in enumerate(robot.sensor_names)}},
        events=tuple(
            Event(e.t, e.kind, e.joint, e.detail, tuple(e.modules), tuple(e.faces), e.offset) for e in result.events
        ),
        status=result.status,
        steps=result.steps,
        tree_steps=result.tree_steps,
        lcp_errors=result.lcp_errors,
        robot=robot,
        settings=settings,
        lights=tuple(lights or ()),
        obstacles=tuple(obstacles or ()),
    )


def simulate(
    robot,
    settings=None,
    duration: float = 30.0,
    sample_every: float = 1.0,
    lights=(),
    obstacles=(),
    end_when_broken: bool = False,
    max_seconds: float | None = None,
) -> Trajectory:
    """Simulate `robot` (or a Scene) for `duration` seconds, sampling every `sample_every` seconds (one C++
    call), among `lights` (neubot.Light) and `obstacles` (neubot.Obstacle, fixed boxes), after a Scene's own.
    end_when_broken: the episode ends when a joint breaks, with status "broken" and the samples taken
    until then (what a Task whose policy fails such a robot asks: the rest could not change its score).
    max_seconds: a wall-clock budget; past it the episode ends with status "over_budget" (the clock is read
    every 32 steps, and every step once steps take over half a millisecond).

    The episode runs round(duration / dt) steps, so it ends at the whole step nearest `duration` (5 s at
    the default dt 0.0075 s is 667 steps: traj.t[-1] is 5.0025). Values outside the bounds of
    docs/physics.md raise ValueError naming the field; Ctrl-C stops the episode and raises
    KeyboardInterrupt."""
    settings = settings if settings is not None else Settings()
    lights, obstacles = _environment(robot, lights, obstacles)
    robot = _as_robot(robot)
    _check_robot(robot, settings)
    spec = episode_spec(robot, settings, duration, sample_every, lights, obstacles, end_when_broken, max_seconds)
    return _trajectory(_core.run_episode(spec), robot, settings, lights, obstacles)


def simulate_many(
    robots,
    settings=None,
    duration: float = 30.0,
    sample_every: float = 1.0,
    threads: int | None = None,
    lights=(),
    obstacles=(),
) -> list[Trajectory]:
    """Simulate independent robots on `threads` C++ threads (default: all cores). Results in input order,
    bit-identical to simulate() on each. `lights` and `obstacles`: the same for every robot, or a list
    with one sequence per robot."""
    settings = settings if settings is not None else Settings()
    robots = list(robots)
    lights, obstacles = _per_robot(lights, Light, len(robots)), _per_robot(obstacles, Obstacle, len(robots))
    worlds = [_environment(r, l, o) for r, l, o in zip(robots, lights, obstacles)]
    lights, obstacles = [w[0] for w in worlds], [w[1] for w in worlds]
    robots = [_as_robot(r) for r in robots]
    for k, r in enumerate(robots):
        try:
            _check_robot(r, settings)
        except ValueError as e:
            raise ValueError(f"robot {k}: {e}") from None
    threads = (os.cpu_count() or 1) if threads is None else int(threads)
    if threads < 1:
        raise ValueError(f"threads must be >= 1, got {threads}")
    specs = [episode_spec(r, settings, duration, sample_every, l, o) for r, l, o in zip(robots, lights, obstacles)]
    results = _core.run_episodes(specs, threads)
    return [_trajectory(res, r, settings, l, o) for res, r, l, o in zip(results, robots, lights, obstacles)]


def _per_robot(items, cls, n: int) -> list:
    """One sequence of `cls` for each of n robots: `items` itself if it is a sequence of cls, else a list
    of such sequences (one per robot)."""
    items = list(items or ())
    if all(isinstance(x, cls) for x in items):
        return [items] * n
    if len(items) != n:
        raise ValueError(f"give one list of {cls.__name__}s for all robots or one per robot ({n}), got {len(items)}")
    return [list(x) for x in items]
