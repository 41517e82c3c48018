"""The parts of a robot spec: a module, a joint and a face sensor, as plain data, and the checks of one
module's and one sensor's values.

Robot (robot.py) assembles them; the thesis's structure files (formats/structure_file.py) read them. Both
import this module, so neither imports the other. Face numbering follows thesis Fig. 11.2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from neubot import _core
from neubot._types import is_real
from neubot.model import geometry as geo

DEFAULT_SIDE = 0.1  # thesis: a cube module smaller than 1 dm^3
MAX_MODULES = 10_000  # the most modules a builder makes (a tree genome's robot, Scene.lattice): memory's bound
_MODULE_VECTORS = ("position", "orientation", "velocity", "angular_velocity", "external_force", "external_torque")


@dataclass
class Module:
    """One cube module. mass None: neutral buoyancy in the simulated water (Settings.module_mass)."""

    position: tuple = (0.0, 0.0, 0.0)
    orientation: tuple = (1.0, 0.0, 0.0, 0.0)  # unit quaternion (w, x, y, z)
    velocity: tuple = (0.0, 0.0, 0.0)
    angular_velocity: tuple = (0.0, 0.0, 0.0)
    mass: float | None = None
    side: float = DEFAULT_SIDE
    external_force: tuple = (0.0, 0.0, 0.0)  # constant, world frame [N], for experiments
    external_torque: tuple = (0.0, 0.0, 0.0)  # constant, world frame [N m]


@dataclass
class Joint:
    """Face `parent_face` of `parent` docked to face `child_face` of `child`.

    An actuated joint is a hinge about the parent face's normal driven by the PID (ch. 6.6); a joint that
    is not actuated is rigid. `offset` is the angle [rad] the child was turned about the normal at placement.
    """

    parent: int
    parent_face: int
    child: int
    child_face: int = 0
    offset: float = 0.0
    actuated: bool = True


SENSOR_KINDS = ("light", "proximity")


@dataclass
class Sensor:
    """A sensor on face `face` of module `module`, read every step in C++ (cpp/neubot/sensors.hpp).

    "light": sum over the lights of I cos(angle) / d^2 from the face centre, 0 from behind; with
    `occlusion`, 0 for a light that a ray from the face centre finds hidden (by another module, an obstacle
    or the seabed). "proximity": distance along the face's outward normal to the nearest module, obstacle
    or seabed, or `range` [m] when nothing is nearer.
    """

    module: int
    face: int
    kind: str = "light"
    range: float = 1.0
    occlusion: bool = False

    @property
    def name(self) -> str:
        """The key of its readings in Trajectory.sensors, e.g. "light_m0_f2"."""
        return f"{self.kind}_m{self.module}_f{self.face}"


def check_sensor(k: int, s: Sensor) -> None:
    """ValueError naming the sensor, its module and face for a kind, range or occlusion it cannot have."""
    where = f"sensor {k} (module {s.module}, face {s.face})"
    if s.kind not in SENSOR_KINDS:
        raise ValueError(f"{where}: kind must be one of {SENSOR_KINDS}, got {s.kind!r}")
    if not (is_real(s.range) and 0 < s.range <= _core.BOUNDS["max_length"]):
        raise ValueError(f"{where}: range must be in (0, {_core.BOUNDS['max_length']:g}] m, got {s.range!r}")
    if not isinstance(s.occlusion, bool):
        raise ValueError(f"{where}: occlusion must be True or False, got {s.occlusion!r}")


def make_module(
    i: int,
    position=(0.0, 0.0, 0.0),  # floats: _vec keeps tuples of floats as they are, without numpy
    orientation=(1.0, 0.0, 0.0, 0.0),
    velocity=(0.0, 0.0, 0.0),
    angular_velocity=(0.0, 0.0, 0.0),
    mass=None,
    side=DEFAULT_SIDE,
    external_force=(0.0, 0.0, 0.0),
    external_torque=(0.0, 0.0, 0.0),
) -> Module:
    """Module number `i` from user values: checked against the C++ bounds (errors name the module),
    vectors as tuples of floats, the orientation normalised."""
    b = _core.BOUNDS
    if mass is not None and not (is_real(mass) and b["min_mass"] <= mass <= b["max_mass"]):
        raise ValueError(f"module {i}: mass must be None or in [{b['min_mass']:g}, {b['max_mass']:g}] kg, got {mass!r}")
    if not (is_real(side) and b["min_side"] <= side <= b["max_side"]):
        raise ValueError(f"module {i}: side must be in [{b['min_side']:g}, {b['max_side']:g}] m, got {side!r}")
    return Module(
        position=_vec(position, 3, f"module {i}: position"),
        orientation=_unit_quaternion(orientation, f"module {i}: orientation"),
        velocity=_vec(velocity, 3, f"module {i}: velocity"),
        angular_velocity=_vec(angular_velocity, 3, f"module {i}: angular_velocity"),
        mass=None if mass is None else float(mass),
        side=float(side),
        external_force=_vec(external_force, 3, f"module {i}: external_force"),
        external_torque=_vec(external_torque, 3, f"module {i}: external_torque"),
    )


def check_module(i: int, m: Module) -> None:
    """Raise ValueError naming module `i` if a field set after make_module is not a valid value."""
    for name in _MODULE_VECTORS:
        _vec(getattr(m, name), 4 if name == "orientation" else 3, f"module {i}: {name}")
    if not ((m.mass is None or is_real(m.mass)) and is_real(m.side)):
        raise ValueError(f"module {i}: mass and side must be numbers, got {m.mass!r} and {m.side!r}")


def _vec(v, n, what):
    # The common case (a module's own tuples, checked again by every simulate) without numpy's overhead.
    if type(v) is tuple and len(v) == n and all(type(x) is float and math.isfinite(x) for x in v):
        return v
    try:
        a = np.asarray(v, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        a = None
    if a is None or a.shape != (n,) or not np.all(np.isfinite(a)):
        raise ValueError(f"{what} must be {n} finite numbers, got {v!r}")
    return tuple(float(x) for x in a)


def _unit_quaternion(q, what) -> tuple:
    """q as a unit quaternion; one that is already unit within 1e-12 is kept bit for bit (JSON round trips)."""
    v = np.asarray(_vec(q, 4, what))
    n = float(np.linalg.norm(v))
    if abs(n - 1.0) > 1e-12:
        v = geo.quat_normalize(v)
    return tuple(float(x) for x in v)
