"""The fitness functions of thesis Table 10.1, read from a trajectory's sample times `t` and centre of
mass `com` only (the thesis records the position once a second over 30 s of evaluation).

p_1 and p_N are the first and last samples, (x, y, z) = p_N - p_1 the net displacement projected on the
axes, integrated_traj = sum_i ||p_{i+1} - p_i|| the length of the sampled path; alpha = 1, beta = 0.3
"in order to favour the robots moving in a straight way". An episode that ended early (status other than
"ok": NaN, unstable, stacked) scores 0, as in the thesis (ch. 11.3); in a GA the robot genomes rank such
episodes below all others whatever the function (neubot.genome.robots). Any callable f(trajectory) -> float
can stand in for these.
"""

from __future__ import annotations

import numpy as np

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
