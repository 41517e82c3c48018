"""The same robot in MuJoCo, for benchmarks/bench_physics.py: an MJCF model built from a neubot Robot.

What is matched (thesis ch. 6, appendix A defaults): each module a body of the module's mass and inertia
(m s^2 / 6) with neubot's three collision boxes (box_ratio 0.7); actuated joints hinges about the parent
face's normal through the docked faces' centre, driven by a position actuator with neubot's PD gains
(kp = C K_P, kv = C K_D read as Settings.motor reads it, MuJoCo's implicit-in-velocity integrator, as
neubot's implicit PD); rigid joints
welded (no joint); water as MuJoCo's inertia-based fluid model (density 1000: quadratic drag of each
body's equivalent box, which for a cube is the cube itself) and buoyancy as gravity compensation
(gravcomp = rho s^3 / m, which that model leaves out: without it the modules sink); gravity, the seabed plane at z = -1,
dt = 0.0075 s. MuJoCo's solver keeps its defaults (Newton, pyramidal cones). Not matched: MuJoCo's drag
does not know that docked faces are out of the flow, and its contacts are its own.
"""

from __future__ import annotations

import numpy as np

import neubot as nb

FACE_NORMALS = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)


def _rotation(q) -> np.ndarray:
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _quat_of(R: np.ndarray) -> np.ndarray:
    """Quaternion (w, x, y, z) of a rotation matrix (Shepperd's method, the largest pivot)."""
    t = np.trace(R)
    if t > 0:
        s = 2 * np.sqrt(1 + t)
        return np.array([s / 4, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s])
    i = int(np.argmax(np.diag(R)))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2 * np.sqrt(1 + R[i, i] - R[j, j] - R[k, k])
    q = np.empty(4)
    q[0] = (R[k, j] - R[j, k]) / s
    q[1 + i] = s / 4
    q[1 + j] = (R[j, i] + R[i, j]) / s
    q[1 + k] = (R[k, i] + R[i, k]) / s
    return q


def _fmt(v) -> str:
    return " ".join(f"{x:.17g}" for x in v)


def damping(s: nb.Settings) -> float:
    """The joint's damping as neubot's PID applies it (cpp/neubot/motor.cpp): C K_D, times dt per step."""
    return s.force * s.kd * (s.dt if s.motor == "per_step" else 1.0)


def mjcf(robot: nb.Robot, settings: nb.Settings | None = None) -> str:
    """MJCF text of `robot` (a tree of joints, or lone modules) in neubot's water."""
    s = settings or nb.Settings()
    pos = [np.array(m.position, float) for m in robot.modules]
    rot = [_rotation(m.orientation) for m in robot.modules]
    children: dict[int, list] = {}
    has_parent = set()
    for j in robot.joints:
        children.setdefault(j.parent, []).append(j)
        has_parent.add(j.child)
    actuators = []

    def body(i: int, parent: int | None, joint, depth: int) -> str:
        m = robot.modules[i]
        side = m.side
        mass = m.mass if m.mass is not None else (s.module_mass or s.rho * side**3)
        a = s.box_ratio * side
        pad = "  " * depth
        buoyancy = f'gravcomp="{s.rho * side**3 / mass:.17g}"'
        if parent is None:
            head = (
                f'{pad}<body name="m{i}" pos="{_fmt(pos[i])}" quat="{_fmt(robot.modules[i].orientation)}" {buoyancy}>'
            )
            dof = f"{pad}  <freejoint/>"
        else:
            rel_p = rot[parent].T @ (pos[i] - pos[parent])
            rel_q = _quat_of(rot[parent].T @ rot[i])
            head = f'{pad}<body name="m{i}" pos="{_fmt(rel_p)}" quat="{_fmt(rel_q)}" {buoyancy}>'
            dof = ""
            if joint.actuated:
                n = rot[parent] @ FACE_NORMALS[joint.parent_face]
                anchor = pos[parent] + 0.5 * robot.modules[parent].side * n
                dof = (
                    f'{pad}  <joint name="j{i}" type="hinge" pos="{_fmt(rot[i].T @ (anchor - pos[i]))}" '
                    f'axis="{_fmt(rot[i].T @ n)}"/>'
                )
                actuators.append(f'    <position joint="j{i}" kp="{s.force * s.kp:g}" kv="{damping(s):g}"/>')
        inertia = mass * side**2 / 6
        lines = [head, dof, f'{pad}  <inertial pos="0 0 0" mass="{mass:g}" diaginertia="{_fmt([inertia] * 3)}"/>']
        for size in ((side, a, a), (a, side, a), (a, a, side)):
            lines.append(f'{pad}  <geom type="box" size="{_fmt(np.array(size) / 2)}" friction="{s.module_mu:g}"/>')
        for jj in children.get(i, []):
            lines.append(body(jj.child, i, jj, depth + 1))
        lines.append(f"{pad}</body>")
        return "\n".join(x for x in lines if x)

    bodies = [body(i, None, None, 2) for i in range(len(robot.modules)) if i not in has_parent]
    seabed = f'    <geom type="plane" pos="0 0 {s.seabed_z:g}" size="0 0 1"/>' if s.seabed else ""
    return "\n".join(
        [
            "<mujoco>",
            f'  <option timestep="{s.dt:g}" gravity="0 0 {-s.g:g}" density="{s.rho:g}" viscosity="0"'
            ' integrator="implicitfast"/>',
            "  <worldbody>",
            seabed,
            *bodies,
            "  </worldbody>",
            "  <actuator>",
            *actuators,
            "  </actuator>",
            "</mujoco>",
        ]
    )


def sine_controls(n_joints: int, n_steps: int, dt: float, amplitude: float, frequency: float, lag: float):
    """neubot's SineController setpoints for each step, in actuator (joint) order: (n_steps, n_joints)."""
    t = np.arange(n_steps)[:, None] * dt
    return amplitude * np.sin(2 * np.pi * frequency * t - np.arange(n_joints)[None, :] * lag)
