"""Small rigid-body helpers: unit quaternions (w, x, y, z), as ODE stores them, and the face frames.

Face numbering follows thesis Fig. 11.2: 0 = +x, 1 = -x, 2 = +y, 3 = -y, 4 = +z, 5 = -z (module frame).
"""

from __future__ import annotations

import numpy as np

FACE_NORMALS = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=float)
FACE_NAMES = ("+x", "-x", "+y", "-y", "+z", "-z")


def quat_normalize(q) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    n = np.linalg.norm(q)
    if not np.isfinite(n) or n == 0:
        raise ValueError(f"orientation {tuple(q)} is not a valid quaternion")
    return q / n


def quat_multiply(a, b) -> np.ndarray:
    """Hamilton product a * b (rotation b, then a)."""
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


def quat_from_axis_angle(axis, angle: float) -> np.ndarray:
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    s = np.sin(angle / 2.0)
    return np.array([np.cos(angle / 2.0), *(s * axis)])


def quat_to_matrix(q) -> np.ndarray:
    w, x, y, z = quat_normalize(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def quat_between(u, v) -> np.ndarray:
    """The shortest rotation taking unit vector u onto unit vector v."""
    u = np.asarray(u, float) / np.linalg.norm(u)
    v = np.asarray(v, float) / np.linalg.norm(v)
    d = float(np.dot(u, v))
    if d < -1.0 + 1e-12:  # opposite: turn half a circle about any perpendicular axis
        perp = np.cross(u, [1.0, 0, 0])
        if np.linalg.norm(perp) < 1e-6:
            perp = np.cross(u, [0, 1.0, 0])
        return quat_from_axis_angle(perp, np.pi)
    c = np.cross(u, v)
    return quat_normalize(np.array([1.0 + d, *c]))


def face_normal_world(orientation, face: int) -> np.ndarray:
    return quat_to_matrix(orientation) @ FACE_NORMALS[face]


def face_towards(orientation, direction) -> int:
    """The face of a module with this orientation whose outward normal is closest to `direction`."""
    world_normals = FACE_NORMALS @ quat_to_matrix(orientation).T
    return int(np.argmax(world_normals @ np.asarray(direction, float)))


def turn_face_onto(u, v) -> np.ndarray:
    """Shortest rotation taking axis-aligned unit u onto v; a half turn about a fixed frame axis if opposite
    (how Robot.attach turns a child's face onto its parent's)."""
    if np.dot(u, v) < -0.5:
        axis = np.roll(np.abs(u), 1)  # x -> about y, y -> about z, z -> about x: fixed by the frame
        return quat_from_axis_angle(axis, np.pi)
    return quat_between(u, v)
