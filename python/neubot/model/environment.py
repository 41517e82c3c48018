"""What a robot swims among: point lights (which may move along a path) and fixed boxes (obstacles).

Plain data, given to simulate(..., lights=[...], obstacles=[...]); the C++ World builds them for one
episode. The robot's face sensors (Robot.add_sensor) read the lights and see the obstacles
(cpp/neubot/sensors.hpp has the formulas).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from neubot import _core
from neubot.model import geometry as geo

_BOUNDS = _core.BOUNDS


def _point(v, what) -> tuple:
    try:
        a = np.asarray(v, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        a = None
    if a is None or a.shape != (3,) or not np.all(np.abs(a) <= _BOUNDS["max_length"]):
        raise ValueError(f"{what} must be 3 finite numbers within {_BOUNDS['max_length']:g} m, got {v!r}")
    return tuple(float(x) for x in a)


@dataclass(frozen=True)
class Light:
    """A point light of intensity I: a light sensor facing it at distance d reads I / d^2 (I cos(angle) / d^2
    off its normal, 0 from behind).

    Give either `position` (fixed) or `path`: rows (t, x, y, z) with t increasing; the light moves along
    the points, linearly interpolated, and stays at the first before the first time and at the last after
    the last one. Light.circle() makes a circular path.
    """

    position: tuple | None = None
    intensity: float = 1.0
    path: tuple | None = None

    def __post_init__(self):
        if (self.position is None) == (self.path is None):
            raise ValueError("a Light needs either a position or a path (rows t, x, y, z), not both")
        i = self.intensity
        if not (isinstance(i, (int, float)) and not isinstance(i, bool) and 0 <= i <= _BOUNDS["max_intensity"]):
            raise ValueError(f"light intensity must be in [0, {_BOUNDS['max_intensity']:g}], got {i!r}")
        object.__setattr__(self, "intensity", float(i))
        if self.position is not None:
            object.__setattr__(self, "position", _point(self.position, "light position"))
            return
        rows = np.asarray(self.path, dtype=float)
        if rows.ndim != 2 or rows.shape[1] != 4 or len(rows) == 0:
            raise ValueError(f"a light's path must be rows (t, x, y, z), got shape {rows.shape}")
        if not np.all(np.isfinite(rows[:, 0])) or np.any(np.diff(rows[:, 0]) <= 0):
            raise ValueError("a light's path times must be finite and increasing")
        for k, row in enumerate(rows):
            _point(row[1:], f"light path point {k}")
        object.__setattr__(self, "path", tuple(tuple(float(x) for x in row) for row in rows))

    @classmethod
    def circle(
        cls, centre, radius: float, period: float, duration: float, intensity: float = 1.0, phase: float = 0.0
    ) -> Light:
        """A light going round a horizontal circle (counter-clockwise seen from above) once per `period`
        seconds from angle `phase`, for `duration` seconds (a point every 1/64 of a turn)."""
        if not (radius > 0 and period > 0 and duration > 0):
            raise ValueError("radius, period and duration must be > 0")
        t = np.linspace(0.0, duration, max(2, math.ceil(64 * duration / period) + 1))
        a = phase + 2 * np.pi * t / period
        c = np.asarray(_point(centre, "circle centre"))
        rows = np.column_stack([t, c[0] + radius * np.cos(a), c[1] + radius * np.sin(a), np.full_like(t, c[2])])
        return cls(intensity=intensity, path=tuple(map(tuple, rows)))

    def at(self, t) -> np.ndarray:
        """Where the light is at time(s) t: (3,) for a scalar t, (len(t), 3) for an array."""
        t = np.asarray(t, dtype=float)
        if self.path is None:
            return np.broadcast_to(np.asarray(self.position), t.shape + (3,)).copy()
        rows = np.asarray(self.path)
        return np.stack([np.interp(t, rows[:, 0], rows[:, k]) for k in (1, 2, 3)], axis=-1)

    def to_spec(self):
        spec = _core.LightSpec()
        spec.intensity = self.intensity
        if self.path is None:
            spec.position = self.position
        else:
            spec.position = self.path[0][1:]
            spec.times = [row[0] for row in self.path]
            spec.points = [row[1:] for row in self.path]
        return spec

    def to_dict(self) -> dict:
        return {
            "position": None if self.position is None else list(self.position),
            "intensity": self.intensity,
            "path": None if self.path is None else [list(r) for r in self.path],
        }


@dataclass(frozen=True)
class Obstacle:
    """A fixed box: `size` its edge lengths along its own axes, centred at `position`, turned by the unit
    quaternion `orientation` (w, x, y, z). Modules collide with it; proximity sensors and the light
    sensors' occlusion see it."""

    position: tuple
    size: tuple
    orientation: tuple = (1.0, 0.0, 0.0, 0.0)

    def __post_init__(self):
        object.__setattr__(self, "position", _point(self.position, "obstacle position"))
        size = _point(self.size, "obstacle size")
        if min(size) <= 0:
            raise ValueError(f"obstacle size must be > 0 on every axis, got {self.size!r}")
        object.__setattr__(self, "size", size)
        q = np.asarray(self.orientation, dtype=float).reshape(-1)
        if q.shape != (4,) or not np.all(np.isfinite(q)) or np.linalg.norm(q) == 0:
            raise ValueError(f"obstacle orientation must be a quaternion (w, x, y, z), got {self.orientation!r}")
        object.__setattr__(self, "orientation", tuple(float(x) for x in geo.quat_normalize(q)))

    def distance(self, points) -> np.ndarray:
        """Distance from each point (..., 3) to the box (0 inside)."""
        r = geo.quat_to_matrix(self.orientation)
        local = (np.asarray(points, dtype=float) - np.asarray(self.position)) @ r  # into the box's frame
        outside = np.maximum(np.abs(local) - np.asarray(self.size) / 2, 0.0)
        return np.linalg.norm(outside, axis=-1)

    def to_spec(self):
        spec = _core.ObstacleSpec()
        spec.position, spec.size, spec.orientation = self.position, self.size, self.orientation
        return spec

    def to_dict(self) -> dict:
        return {"position": list(self.position), "size": list(self.size), "orientation": list(self.orientation)}


def check_all(items, cls, what: str) -> tuple:
    """`items` as a tuple of `cls`, or TypeError naming the first that is not one."""
    try:
        items = tuple(items or ())
    except TypeError:
        raise TypeError(f"{what} must be a list of neubot.{cls.__name__}, got {type(items).__name__}") from None
    for k, x in enumerate(items):
        if not isinstance(x, cls):
            raise TypeError(f"{what}[{k}] must be a neubot.{cls.__name__}, got {type(x).__name__}")
    return items
