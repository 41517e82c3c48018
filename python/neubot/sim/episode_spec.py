"""The C++ EpisodeSpec of a robot, its settings, lights and obstacles: plain data in, plain data out.

Apart from simulation.py (which runs the spec and wraps the result in a Trajectory) so that Robot can ask
the C++ core about its own spec (Robot.overlaps) without importing the simulation and trajectory layer.
"""

from __future__ import annotations

import math
import os
import stat
from functools import lru_cache

from neubot import _core
from neubot.model.environment import Light, Obstacle, check_all
from neubot.model.settings import Settings

MAX_SHAPE_BYTES = 64 * 2**20  # a collision shape of a module: far below this


def check_shape(shape: str) -> tuple[str, int]:
    """(absolute path, mtime) of a readable .obj shape file; OSError or ValueError naming it if not."""
    path = os.path.abspath(shape)
    try:
        info = os.stat(path)
    except OSError as e:
        raise OSError(f"{shape}: cannot read the .obj shape ({e.strerror})") from e
    if not stat.S_ISREG(info.st_mode):  # /dev/zero, a FIFO: reading would never end
        raise ValueError(f"{shape}: the .obj shape must be a regular file")
    if info.st_size > MAX_SHAPE_BYTES:
        raise ValueError(f"{shape}: the .obj shape is {info.st_size:,} bytes, over {MAX_SHAPE_BYTES:,}")
    return path, info.st_mtime_ns


@lru_cache(maxsize=16)
def _mesh(path: str, mtime_ns: int):
    return _core.read_obj(path)


def _controller_spec(controller, n_actuated: int, settings):
    if controller is None:
        return _core.ControllerSpec()  # "none": every joint holds its placement angle
    if not hasattr(controller, "to_spec"):
        raise TypeError(f"{type(controller).__name__} is not a neubot controller (it has no to_spec method)")
    return controller.to_spec(n_actuated, settings)


def episode_spec(
    robot,
    settings=None,
    duration=30.0,
    sample_every=1.0,
    lights=(),
    obstacles=(),
    end_when_broken: bool = False,
    max_seconds: float | None = None,
):
    """The C++ EpisodeSpec for this robot, settings, lights and obstacles (checks what the C++ side would
    reject); end_when_broken: a joint that breaks ends the episode with status "broken"; max_seconds: a
    wall-clock budget (None: none), past which it ends with status "over_budget"."""
    settings = settings if settings is not None else Settings()
    settings.validate()
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration >= 0):
        raise ValueError(f"duration must be a finite number >= 0, got {duration!r}")
    if not (isinstance(sample_every, (int, float)) and math.isfinite(sample_every) and sample_every > 0):
        raise ValueError(f"sample_every must be a finite number > 0, got {sample_every!r}")
    spec = _core.EpisodeSpec()
    spec.end_when_broken = bool(end_when_broken)
    if max_seconds is not None:
        if not (isinstance(max_seconds, (int, float)) and math.isfinite(max_seconds) and max_seconds > 0):
            raise ValueError(f"max_seconds must be None or a finite number > 0, got {max_seconds!r}")
        spec.max_seconds = float(max_seconds)
    spec.settings = settings.physics_spec()
    rs = _core.RobotSpec()
    modules: list = []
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
        try:
            rs.mesh = _mesh(*check_shape(settings.shape))
        except OSError as e:
            raise OSError(f"{settings.shape}: cannot read the .obj shape ({e.strerror or e})") from e
    spec.robot = rs
    spec.lights = [x.to_spec() for x in check_all(lights, Light, "lights")]
    spec.obstacles = [x.to_spec() for x in check_all(obstacles, Obstacle, "obstacles")]
    spec.duration = float(duration)
    spec.sample_every = float(sample_every)
    return spec
