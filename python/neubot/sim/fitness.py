"""The fitness functions of thesis Table 10.1, read from a trajectory's sample times `t` and centre of
mass `com` only (the thesis records the position once a second over 30 s of evaluation).

p_1 and p_N are the first and last samples, (x, y, z) = p_N - p_1 the net displacement projected on the
axes, integrated_traj = sum_i ||p_{i+1} - p_i|| the length of the sampled path; alpha = 1, beta = 0.3
"in order to favour the robots moving in a straight way". An episode that ended early (status other than
"ok": NaN, unstable, stacked) scores 0, as in the thesis (ch. 11.3); in a GA the task ranks such
episodes below all others whatever the function (neubot.sim.task). Any callable f(trajectory) -> float
can stand in for these.

Steering (the thesis's future work, ch. 12), read from the lights, obstacles and positions the trajectory
keeps: reach_light (final distance), closest_to_light (smallest distance), follow_light (mean distance to
a moving light), obstacle_course (reach the light without touching an obstacle). They score in (0, 1], 1
at the light, 0 for an episode that ended early. They are written with the helpers light_distance and
clearance, as a user's own function would be (traj.sensors holds the readings of the robot's sensors by
name).
"""

from __future__ import annotations

import numpy as np

from neubot._types import is_finite_real

ALPHA = 1.0
BETA = 0.3


def integrated_traj(traj) -> float:
    """Length of the sampled centre-of-mass path [m]."""
    com = np.asarray(traj.com, dtype=float)
    return float(np.sum(np.linalg.norm(np.diff(com, axis=0), axis=1)))


def _path(traj):
    """(displacement, integrated_traj), or None for an episode that gets no score."""
    if traj.status != "ok" or len(traj.t) < 2:
        return None
    return np.asarray(traj.com[-1], float) - np.asarray(traj.com[0], float), integrated_traj(traj)


def generic(traj, alpha: float = ALPHA, beta: float = BETA) -> float:
    """No. 1: alpha ||p_N - p_1|| + beta integrated_traj."""
    p = _path(traj)
    if p is None:
        return 0.0
    d, length = p
    return float(alpha * np.linalg.norm(d) + beta * length)


def _favour(traj, axis: int, alpha: float, beta: float) -> float:
    """alpha d_axis^2 - beta integrated_traj - the squares of the other two axes, as printed in Table 10.1."""
    p = _path(traj)
    if p is None:
        return 0.0
    d, length = p
    others = [k for k in range(3) if k != axis]
    return float(alpha * d[axis] ** 2 - beta * length - d[others[0]] ** 2 - d[others[1]] ** 2)


# Module-level functions (not closures), so that they pickle: GA stores and process pools need that.
def favour_x(traj, alpha: float = ALPHA, beta: float = BETA) -> float:
    """No. 2: alpha x^2 - beta integrated_traj - y^2 - z^2."""
    return _favour(traj, 0, alpha, beta)


def favour_y(traj, alpha: float = ALPHA, beta: float = BETA) -> float:
    """No. 3: alpha y^2 - beta integrated_traj - x^2 - z^2."""
    return _favour(traj, 1, alpha, beta)


def favour_z(traj, alpha: float = ALPHA, beta: float = BETA) -> float:
    """No. 4: alpha z^2 - beta integrated_traj - x^2 - y^2."""
    return _favour(traj, 2, alpha, beta)


def favour_xy_plane(traj) -> float:
    """No. 5: sqrt(x^2 + y^2) - |z| (favours the horizontal plane; no integrated distance)."""
    p = _path(traj)
    if p is None:
        return 0.0
    d, _ = p
    return float(np.hypot(d[0], d[1]) - abs(d[2]))


TABLE_10_1 = {1: generic, 2: favour_x, 3: favour_y, 4: favour_z, 5: favour_xy_plane}


# --- steering -------------------------------------------------------------------------------------------
def light_distance(traj, light: int = 0) -> np.ndarray:
    """Distance [m] from the centre of mass to light number `light` at each sample (the light where it
    was at that time)."""
    if not traj.lights:
        raise ValueError("the trajectory has no light (give lights=[...] to simulate)")
    return np.linalg.norm(np.asarray(traj.com, float) - traj.lights[light].at(traj.t), axis=-1)


def clearance(traj) -> np.ndarray:
    """Distance [m] from each sample's nearest module centre to the nearest obstacle, minus half a side (so
    about the gap between the module and the box; inf without obstacles)."""
    positions = np.asarray(traj.positions, float)
    half = 0.5 * np.array([m.side for m in traj.robot.modules]) if traj.robot is not None else 0.05
    gaps = [np.min(o.distance(positions) - half, axis=-1) for o in traj.obstacles]
    return np.min(gaps, axis=0) if gaps else np.full(len(traj.t), np.inf)


def reach_light(traj, light: int = 0) -> float:
    """1 / (1 + d_N): d_N the distance from the centre of mass to the light at the last sample."""
    if traj.status != "ok" or len(traj.t) == 0:
        return 0.0
    return float(1.0 / (1.0 + light_distance(traj, light)[-1]))


def closest_to_light(traj, light: int = 0) -> float:
    """1 / (1 + the smallest distance from the centre of mass to the light over the samples): reach it at
    some time. Where reach_light's final distance ranks a fast robot that swims past the light below one
    that stays at its start (the arrow of docs/steering.md)."""
    if traj.status != "ok" or len(traj.t) == 0:
        return 0.0
    return float(1.0 / (1.0 + np.min(light_distance(traj, light))))


def follow_light(traj, light: int = 0) -> float:
    """1 / (1 + mean distance to the light over the samples): for a light moving along its path."""
    if traj.status != "ok" or len(traj.t) == 0:
        return 0.0
    return float(1.0 / (1.0 + np.mean(light_distance(traj, light))))


def obstacle_course(traj, light: int = 0, margin: float = 0.02, power: float = 1.0) -> float:
    """reach_light times the fraction of samples in which no module came within `margin` [m] of an
    obstacle, raised to `power`: get to the light, around the boxes rather than along them. With power 1
    a graze costs only the share of the episode it lasts; a larger power charges it more (power 10: a
    graze over 5% of the samples costs 40%)."""
    if not (is_finite_real(power) and power > 0):
        raise ValueError(f"obstacle_course: power must be a finite number > 0, got {power!r}")
    if traj.status != "ok" or len(traj.t) == 0:
        return 0.0
    return reach_light(traj, light) * float(np.mean(clearance(traj) > margin)) ** power


STEERING = {
    "reach_light": reach_light,
    "closest_to_light": closest_to_light,
    "follow_light": follow_light,
    "obstacle_course": obstacle_course,
}
