"""What one episode recorded: NumPy arrays sampled every `sample_every` seconds, events and a status."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from neubot import _core
from neubot._types import is_int
from neubot.model.environment import Light, Obstacle
from neubot.model.robot import Robot
from neubot.model.settings import Settings

# The speed measures [m/min]: run-store column -> Trajectory property.
SPEEDS = {
    "speed": "speed_m_per_min",
    "speed_xy": "horizontal_speed_m_per_min",
    "path_speed": "path_speed_m_per_min",
    "head_speed": "head_speed_m_per_min",
}
STATUSES = tuple(_core.STATUSES)  # name -> meaning in _core.STATUSES (cpp/neubot/fields.hpp)
# The recorded arrays come from C++ (cpp/neubot/fields.hpp); these go into the `sensors` dict (the face
# sensors' columns one key each, named by Sensor.name), the rest are fields of Trajectory.
SENSORS = ("depth", "sensor_values")
ARRAYS = tuple(name for name in _core.EpisodeResult.arrays if name not in SENSORS)


class Event(NamedTuple):
    """Something that happened during an episode. For "dock", "undock" and "joint_broken": `joint` is the
    joint's index (docks number theirs after the robot's joints, in order), `modules` and `faces` the two
    modules (parent, child) and their faces; a dock's `offset` is the child's turn about the parent
    face's normal [rad], as Robot.attach(offset=) takes it."""

    t: float  # simulated time [s]
    kind: str  # "dock", "undock", "joint_broken", "nan", "unstable", "ode_error"
    joint: int  # joint index, or -1
    detail: str
    modules: tuple = (-1, -1)
    faces: tuple = (-1, -1)
    offset: float = 0.0


@dataclass(eq=False)
class Trajectory:
    """Samples of one episode. Shapes: S samples, M modules, J joints.

    t (S,), com (S, 3) mass-weighted centre, positions (S, M, 3), quaternions (S, M, 4) as (w, x, y, z),
    joint_angles (S, J) hinge angle since placement [rad] (0 for rigid joints, NaN once broken),
    setpoints (S, J) the controller's target per joint, sensors {"depth": (S, M)} pressure sensors [m] and
    one (S,) array per face sensor of the robot, named by Sensor.name ("light_m0_f2": module 0, face 2),
    neural (S, K) the controller's signals: for a CPG, each oscillator's output x(M_l) - x(M_r);
    thrust (S, M, 8) each jet's thrust [N], polarity (S, M, 12) each face's ring polarities
    [face * 2 + ring] (1 attract, 0 neutral, -1 repel), contacts (S,) contact points a step, the mean
    over the steps since the previous sample (0 at the first; NaN when unknown: files written before it
    existed, hand-made trajectories). J counts the robot's joints; joints made by docking are in `events`
    (see Event).
    status: "ok", or why the episode ended early: "nan", "unstable" (thesis 11.3), "stacked" (modules
    overlapping at placement, nothing simulated), "ode_error" (ODE itself reported an error: a last
    resort, see docs/physics.md). Fitness functions give such episodes 0, and robot genomes rank them last.
    steps: the physics steps taken; tree_steps: of them, those the tree solver took (Settings.solver =
    "tree"; ODE steps the others, where the joints close a loop: docs/physics.md); lcp_errors: of them,
    those whose contacts ODE's dense solve (dWorldStep) could not solve ("LCP internal error": it goes on
    with a solution that is not the LCP's; docs/physics.md), None where not counted (files written before).
    """

    t: np.ndarray
    com: np.ndarray
    positions: np.ndarray
    quaternions: np.ndarray
    joint_angles: np.ndarray
    setpoints: np.ndarray
    sensors: dict
    neural: np.ndarray
    thrust: np.ndarray
    polarity: np.ndarray
    events: tuple
    status: str
    steps: int = 0
    tree_steps: int = 0
    lcp_errors: int | None = None
    robot: Robot | None = field(default=None, repr=False)
    settings: Settings | None = field(default=None, repr=False)
    lights: tuple = ()  # the neubot.Light and neubot.Obstacle of the episode
    obstacles: tuple = ()
    # Contact points a step: what robots that press on themselves pay for (docs/physics.md, "Speed").
    contacts: np.ndarray | None = None

    def __post_init__(self):
        if self.contacts is None:
            self.contacts = np.full(len(self.t), np.nan)

    def after(self, start: float) -> Trajectory:
        """The samples from time `start` on (e.g. to leave out the thesis's 5 s of stabilisation, ch. 11.3)."""
        keep = self.t >= start - 1e-9
        return replace(
            self, **{k: getattr(self, k)[keep] for k in ARRAYS}, sensors={k: v[keep] for k, v in self.sensors.items()}
        )

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0]) if len(self.t) > 1 else 0.0

    @property
    def displacement(self) -> np.ndarray:
        """Net displacement of the centre of mass from the first to the last sample [m]; zero without samples
        (the scored part of an episode that ended while settling)."""
        return self.com[-1] - self.com[0] if len(self.com) else np.zeros(3)

    @property
    def speed_m_per_min(self) -> float:
        """Net 3-D speed of the centre of mass [m/min] (the thesis's unit; it counts sinking and rising);
        0 if too short. The other measures: horizontal_speed_m_per_min, path_speed_m_per_min,
        head_speed_m_per_min (docs/coevolution.md says which one is compared with the thesis)."""
        return self._per_minute(float(np.linalg.norm(self.displacement)))

    @property
    def horizontal_speed_m_per_min(self) -> float:
        """Net speed of the centre of mass in the horizontal plane [m/min]: swimming, not sinking."""
        return self._per_minute(float(np.linalg.norm(self.displacement[:2])))

    @property
    def path_speed_m_per_min(self) -> float:
        """Length of the centre of mass's path, sample to sample, per minute [m/min] (a robot that swims in
        a circle scores here and not in the net speeds; it grows with the sampling rate)."""
        return self._per_minute(float(np.sum(np.linalg.norm(np.diff(self.com, axis=0), axis=1))))

    @property
    def head_speed_m_per_min(self) -> float:
        """Length of the path of module 0 (the head of a tree robot), sample to sample, per minute [m/min]."""
        steps = np.diff(self.positions[:, 0, :], axis=0) if self.positions.shape[1] else np.zeros((0, 3))
        return self._per_minute(float(np.sum(np.linalg.norm(steps, axis=1))))

    def speeds(self) -> dict[str, float]:
        """Every speed measure [m/min], by the names the run store uses."""
        return {name: getattr(self, attribute) for name, attribute in SPEEDS.items()}

    def _per_minute(self, metres: float) -> float:
        return metres / self.duration * 60.0 if self.duration > 0 else 0.0

    def save(self, path) -> Path:
        """Write to a NumPy .npz file (atomically), robot and settings included."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        arrays = {k: getattr(self, k) for k in ARRAYS}
        arrays.update({f"sensor_{k}": v for k, v in self.sensors.items()})
        arrays["events"] = np.array([json.dumps(e._asdict()) for e in self.events], dtype=str)
        arrays["meta"] = np.array(
            json.dumps(
                {
                    "status": self.status,
                    "steps": self.steps,
                    "tree_steps": self.tree_steps,
                    "lcp_errors": self.lcp_errors,
                    "robot": None if self.robot is None else self.robot.to_dict(),
                    "settings": None if self.settings is None else self.settings.dumps(),
                    "lights": [x.to_dict() for x in self.lights],
                    "obstacles": [x.to_dict() for x in self.obstacles],
                }
            )
        )
        tmp = path.with_name(f".{path.name}.tmp")
        with open(tmp, "wb") as f:
            np.savez_compressed(f, **arrays)
        os.replace(tmp, path)
        return path

    @classmethod
    def load(cls, path) -> Trajectory:
        with np.load(path, allow_pickle=False) as z:
            meta = json.loads(str(z["meta"]))
            return cls(
                **{k: z[k] if k in z.files else _missing(k, z) for k in ARRAYS},
                sensors={k[len("sensor_") :]: z[k] for k in z.files if k.startswith("sensor_")},
                events=tuple(_event(json.loads(e)) for e in z["events"]),
                status=meta["status"],
                steps=_count(meta, "steps", path),
                tree_steps=_count(meta, "tree_steps", path, 0),
                lcp_errors=_count(meta, "lcp_errors", path, None),
                robot=None if meta["robot"] is None else Robot.from_dict(meta["robot"], str(path)),
                settings=None if meta["settings"] is None else Settings.parse(meta["settings"], str(path)),
                lights=tuple(Light(**x) for x in meta.get("lights", [])),
                obstacles=tuple(Obstacle(**x) for x in meta.get("obstacles", [])),
            )

    def __repr__(self) -> str:
        return (
            f"Trajectory(status={self.status!r}, samples={len(self.t)}, modules={self.positions.shape[1]}, "
            f"duration={self.duration:g} s, speed={self.speed_m_per_min:.3g} m/min, events={len(self.events)})"
        )


def _count(meta: dict, key: str, path, default=...):
    """A count of steps from a trajectory file's meta: an integer >= 0, or `default` where it is absent
    (files written before it) or null (not counted); without a default it is required."""
    v: Any = meta.get(key)
    if v is None and default is not ...:
        return default
    if not (is_int(v) and v >= 0):
        raise ValueError(f"{path}: meta {key!r} must be an integer >= 0, got {v!r}")
    return v


def _event(d: dict) -> Event:
    for k in ("modules", "faces"):
        if k in d:
            d[k] = tuple(d[k])
    return Event(**d)


def _missing(name: str, z) -> np.ndarray:
    """An array that files written before it existed lack: no jet fired, every ring attracts, contacts
    unknown (NaN)."""
    samples, modules = z["positions"].shape[:2]
    if name == "contacts":
        return np.full(samples, np.nan)
    width = {"thrust": 8, "polarity": 12}[name]
    return np.full((samples, modules, width), 0.0 if name == "thrust" else 1.0)
