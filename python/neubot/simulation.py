"""The one call per episode: spec in, Trajectory out (DESIGN.md's pipeline).

simulate() converts the plain-data Robot and Settings into the C++ spec, runs the whole episode in C++
with the GIL released, and wraps the arrays. simulate_many() runs independent episodes on C++ threads.
"""

from __future__ import annotations

import math
import os
from functools import lru_cache

from . import _core
from .environment import Light, Obstacle, check_all
from .settings import Settings
from .trajectory import ARRAYS, Event, Trajectory


@lru_cache(maxsize=16)
def _mesh(path: str, mtime_ns: int):
    return _core.read_obj(path)


def _controller_spec(controller, n_actuated: int, settings):
    if controller is None:
        return _core.ControllerSpec()  # "none": every joint holds its placement angle
    if not hasattr(controller, "to_spec"):
        raise TypeError(f"{type(controller).__name__} is not a neubot controller (it has no to_spec method)")
    return controller.to_spec(n_actuated, settings)


def episode_spec(robot, settings=None, duration=30.0, sample_every=1.0, lights=(), obstacles=()):
    """The C++ EpisodeSpec for this robot, settings, lights and obstacles (checks what the C++ side would
    reject)."""
    settings = settings if settings is not None else Settings()
    settings.validate()
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration >= 0):
        raise ValueError(f"duration must be a finite number >= 0, got {duration!r}")
    if not (isinstance(sample_every, (int, float)) and math.isfinite(sample_every) and sample_every > 0):
        raise ValueError(f"sample_every must be a finite number > 0, got {sample_every!r}")
    spec = _core.EpisodeSpec()
    spec.settings = settings.physics_spec()
    rs = _core.RobotSpec()
    modules = []
    for m in robot.modules:
        ms = _core.ModuleSpec()
        ms.position, ms.orientation = m.position, m.orientation
        ms.velocity, ms.angular_velocity = m.velocity, m.angular_velocity
        ms.side = m.side
        ms.mass = m.mass if m.mass is not None else settings.mass_for(m.side)
        ms.external_force, ms.external_torque = m.external_force, m.external_torque
        ms.polarity = robot.polarity_of(len(modules))
        modules.append(ms)
    rs.modules = modules
    joints = []
    for j in robot.joints:
        js = _core.JointSpec()
        js.parent, js.parent_face, js.child, js.child_face = j.parent, j.parent_face, j.child, j.child_face
        js.actuated = j.actuated
        joints.append(js)
    rs.joints = joints
    rs.controller = _controller_spec(robot.controller, len(robot.actuated_joints), settings)
    sensors = []
    for s in robot.sensors:
        ss = _core.SensorSpec()
        ss.module, ss.face, ss.kind, ss.range, ss.occlusion = s.module, s.face, s.kind, float(s.range), s.occlusion
        sensors.append(ss)
    rs.sensors = sensors
    if settings.shape:
        path = os.path.abspath(settings.shape)
        try:
            rs.mesh = _mesh(path, os.stat(path).st_mtime_ns)
        except OSError as e:
            raise OSError(f"{settings.shape}: cannot read the .obj shape ({e.strerror})") from e
    spec.robot = rs
    spec.lights = [x.to_spec() for x in check_all(lights, Light, "lights")]
    spec.obstacles = [x.to_spec() for x in check_all(obstacles, Obstacle, "obstacles")]
    spec.duration = float(duration)
    spec.sample_every = float(sample_every)
    return spec


def _as_robot(robot):
    """A Scene (or anything with to_robot) runs as the one robot it stands for."""
    return robot.to_robot() if hasattr(robot, "to_robot") else robot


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
        robot=robot,
        settings=settings,
        lights=tuple(lights or ()),
        obstacles=tuple(obstacles or ()),
    )


def simulate(
    robot, settings=None, duration: float = 30.0, sample_every: float = 1.0, lights=(), obstacles=()
) -> Trajectory:
    """Simulate `robot` (or a Scene) for `duration` seconds, sampling every `sample_every` seconds (one C++
    call), among `lights` (neubot.Light) and `obstacles` (neubot.Obstacle, fixed boxes).

    The episode runs round(duration / dt) steps, so it ends at the whole step nearest `duration` (5 s at
    the default dt 0.0075 s is 667 steps: traj.t[-1] is 5.0025). Values outside the bounds of
    docs/physics.md raise ValueError naming the field; Ctrl-C stops the episode and raises
    KeyboardInterrupt."""
    settings = settings if settings is not None else Settings()
    robot = _as_robot(robot)
    _check_robot(robot, settings)
    spec = episode_spec(robot, settings, duration, sample_every, lights, obstacles)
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
    robots = [_as_robot(r) for r in robots]
    for k, r in enumerate(robots):
        try:
            _check_robot(r, settings)
        except ValueError as e:
            raise ValueError(f"robot {k}: {e}") from None
    threads = (os.cpu_count() or 1) if threads is None else int(threads)
    if threads < 1:
        raise ValueError(f"threads must be >= 1, got {threads}")
    lights, obstacles = _per_robot(lights, Light, len(robots)), _per_robot(obstacles, Obstacle, len(robots))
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
