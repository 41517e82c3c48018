"""What one episode recorded: NumPy arrays sampled every `sample_every` seconds, events and a status."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

STATUSES = ("ok", "nan", "unstable", "stacked")


class Event(NamedTuple):
    t: float       # simulated time [s]
    kind: str      # "joint_broken", "nan", "unstable", "ode_error"
    joint: int     # joint index, or -1
    detail: str


@dataclass(eq=False)
class Trajectory:
    """Samples of one episode. Shapes: S samples, M modules, J joints.

    t (S,), com (S, 3) mass-weighted centre, positions (S, M, 3), quaternions (S, M, 4) as (w, x, y, z),
    joint_angles (S, J) hinge angle since placement [rad] (0 for rigid joints, NaN once broken),
    setpoints (S, J) the controller's target per joint, sensors {"depth": (S, M)} pressure sensors [m].
    status: "ok", or why the episode ended early: "nan", "unstable" (thesis 11.3), "stacked" (modules
    overlapping at placement, nothing simulated). Fitness functions give such episodes 0.
    """

    t: np.ndarray
    com: np.ndarray
    positions: np.ndarray
    quaternions: np.ndarray
    joint_angles: np.ndarray
    setpoints: np.ndarray
    sensors: dict
    events: tuple
    status: str
    steps: int = 0
    robot: object = field(default=None, repr=False)
    settings: object = field(default=None, repr=False)

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0]) if len(self.t) > 1 else 0.0

    @property
    def displacement(self) -> np.ndarray:
        """Net displacement of the centre of mass from the first to the last sample [m]."""
        return self.com[-1] - self.com[0]

    @property
    def speed_m_per_min(self) -> float:
        """Net speed of the centre of mass over the episode [m/min] (the thesis's unit); 0 if too short."""
        if self.duration <= 0:
            return 0.0
        return float(np.linalg.norm(self.displacement) / self.duration * 60.0)

    def __repr__(self) -> str:
        return (f"Trajectory(status={self.status!r}, samples={len(self.t)}, modules={self.positions.shape[1]}, "
                f"duration={self.duration:g} s, speed={self.speed_m_per_min:.3g} m/min, events={len(self.events)})")
