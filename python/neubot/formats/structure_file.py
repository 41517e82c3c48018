"""The thesis's structure files (appendix A, Tables A.2 and A.3).

How we read the grammar (the printed tables are garbled in places): every token line starts with '#',
followed by numbers separated by spaces; anything after '//' and every line not starting with '#' is a
comment. In order:

    #nbModules  #size  #mass  #nbJoints  [#nbLinks]      one number each; nbLinks only in Table A.3 files
    per module: #x y z   #w qx qy qz   #vx vy vz   #wx wy wz   #e0 e1 e2 e3 e4 e5
    per joint:  #a b     (modules numbered from 1, in the order they appear)
    per link:   #i j     (oscillators numbered from 0: the actuated joints in order)

`size` and `mass` are the same for every module. `e_f` = 1 says the motor of face f is enabled; a joint is
actuated when the motor of either of its faces is (the thesis drives a joint with one motor). The docked
faces are not in the file: they are found from the geometry (the faces of the two modules that look at
each other), as is the angular offset of the joint.
"""

from __future__ import annotations

import numpy as np

from neubot.model import geometry as geo
from neubot.model.parts import Joint, Module, make_module


class _Lines:
    def __init__(self, text: str, name: str):
        self.name = name
        self.items = []
        for lineno, raw in enumerate(text.splitlines(), start=1):
            line = raw.split("//", 1)[0].strip()
            if line.startswith("#"):
                self.items.append((lineno, line[1:].split()))
        self.pos = 0

    def peek_len(self):
        return len(self.items[self.pos][1]) if self.pos < len(self.items) else None

    def take(self, n: int, what: str, integer=False):
        if self.pos >= len(self.items):
            last = self.items[-1][0] if self.items else 0
            raise ValueError(f"{self.name}:{last}: file ends before {what}")
        lineno, tokens = self.items[self.pos]
        self.pos += 1
        if len(tokens) != n:
            raise ValueError(f"{self.name}:{lineno}: {what} needs {n} number(s), found {len(tokens)}")
        try:
            values = [float(t) for t in tokens]
        except ValueError:
            raise ValueError(f"{self.name}:{lineno}: {what}: not a number in {' '.join(tokens)!r}") from None
        if not all(np.isfinite(values)):
            raise ValueError(f"{self.name}:{lineno}: {what}: numbers must be finite")
        if integer:
            if any(v != int(v) for v in values):
                raise ValueError(f"{self.name}:{lineno}: {what} must be integer(s)")
            values = [int(v) for v in values]
        return (values[0] if n == 1 else values), lineno


def parse_structure(text: str, name: str = "<structure>") -> tuple[list[Module], list[Joint], list[tuple]]:
    """(modules, joints, links) of a Table A.2 or A.3 file; errors name the file and line."""
    lines = _Lines(text, name)
    n_modules, ln = lines.take(1, "nbModules", integer=True)
    if n_modules < 1:
        raise ValueError(f"{name}:{ln}: nbModules must be at least 1")
    side, ln = lines.take(1, "size")
    if side <= 0:
        raise ValueError(f"{name}:{ln}: size must be positive")
    mass, ln = lines.take(1, "mass")
    if mass <= 0:
        raise ValueError(f"{name}:{ln}: mass must be positive")
    n_joints, _ = lines.take(1, "nbJoints", integer=True)
    n_links = 0
    if lines.peek_len() == 1:  # Table A.3 has a fifth line of generalities
        n_links, _ = lines.take(1, "nbLinks", integer=True)

    modules, joints, links = [], [], []
    enabled = []
    for i in range(1, n_modules + 1):
        pos, _ = lines.take(3, f"module {i} position")
        quat, ln = lines.take(4, f"module {i} quaternion")
        vel, _ = lines.take(3, f"module {i} velocity")
        ang, _ = lines.take(3, f"module {i} angular velocity")
        bits, ln_bits = lines.take(6, f"module {i} enabled motors", integer=True)
        if any(b not in (0, 1) for b in bits):
            raise ValueError(f"{name}:{ln_bits}: module {i} enabled motors: each is 0 or 1")
        try:
            modules.append(make_module(i - 1, pos, quat, vel, ang, mass, side))
        except ValueError as e:
            raise ValueError(f"{name}:{ln}: {e}") from None
        enabled.append(bits)

    for k in range(n_joints):
        (a, b), ln = lines.take(2, f"joint {k + 1}", integer=True)
        for m in (a, b):
            if not 1 <= m <= n_modules:
                raise ValueError(f"{name}:{ln}: joint {k + 1}: module {m} does not exist (1 to {n_modules})")
        pa, pb = modules[a - 1], modules[b - 1]
        d = np.asarray(pb.position) - np.asarray(pa.position)
        fa, fb = geo.face_towards(pa.orientation, d), geo.face_towards(pb.orientation, -d)
        actuated = bool(enabled[a - 1][fa] or enabled[b - 1][fb])
        offset = _offset(pa.orientation, fa, pb.orientation, fb)
        joints.append(Joint(a - 1, fa, b - 1, fb, offset, actuated))

    n_osc = sum(j.actuated for j in joints)
    for k in range(n_links):
        (i, j), ln = lines.take(2, f"link {k + 1}", integer=True)
        for o in (i, j):
            if not 0 <= o < n_osc:
                raise ValueError(f"{name}:{ln}: link {k + 1}: oscillator {o} does not exist (0 to {n_osc - 1})")
        links.append((i, j))
    if lines.pos < len(lines.items):
        raise ValueError(
            f"{name}:{lines.items[lines.pos][0]}: unexpected line after the last {'link' if n_links else 'joint'}"
        )
    return modules, joints, links


def _offset(q_parent, parent_face, q_child, child_face) -> float:
    """The placement angle about the parent face normal, as Robot.attach defines it."""
    n = geo.FACE_NORMALS[parent_face]
    turn = geo.turn_face_onto(geo.FACE_NORMALS[child_face], -n)
    q_p_inv = np.array(q_parent) * [1, -1, -1, -1]
    turn_inv = turn * [1, -1, -1, -1]
    spin = geo.quat_multiply(geo.quat_multiply(q_p_inv, q_child), turn_inv)
    angle = 2.0 * np.arctan2(float(np.dot(spin[1:], n)), spin[0])
    return float((angle + np.pi) % (2 * np.pi) - np.pi)


def dumps_structure(robot, rho: float = 1000.0) -> str:
    """The robot in Table A.2 form (Table A.3 when it has oscillator links).

    Raises ValueError when the robot holds what the format cannot say (use JSON for those).
    """
    if not robot.modules:
        raise ValueError("the robot has no module")
    sides = {m.side for m in robot.modules}
    if len(sides) > 1:
        raise ValueError("the thesis format has one size for all modules: save as .json instead")
    side = sides.pop()
    # Neutral buoyancy is written to 15 digits: 1000 * 0.1**3 is 1.0000000000000002 in binary.
    neutral = float(f"{rho * side**3:.15g}")
    masses = {m.mass if m.mass is not None else neutral for m in robot.modules}
    if len(masses) > 1:
        raise ValueError("the thesis format has one mass for all modules: save as .json instead")
    if any(any(m.external_force) or any(m.external_torque) for m in robot.modules):
        raise ValueError("the thesis format has no external forces: save as .json instead")
    if robot.controller is not None:
        raise ValueError("the thesis format has no controller: save as .json instead")
    n_links = len(robot.links)
    out = [
        f"#{len(robot.modules)} // nbModules",
        f"#{side!r} // size",
        f"#{masses.pop()!r} // mass",
        f"#{len(robot.joints)} // nbJoints",
    ]
    if n_links:
        out.append(f"#{n_links} // nbLinks")
    enabled = [[0] * 6 for _ in robot.modules]
    for j in robot.joints:
        if j.actuated:
            enabled[j.parent][j.parent_face] = 1
    for i, m in enumerate(robot.modules):
        out.append(f"#{' '.join(repr(float(x)) for x in m.position)} // module {i + 1} position")
        out.append(f"#{' '.join(repr(float(x)) for x in m.orientation)} // quaternion")
        out.append(f"#{' '.join(repr(float(x)) for x in m.velocity)} // velocity")
        out.append(f"#{' '.join(repr(float(x)) for x in m.angular_velocity)} // angular velocity")
        out.append(f"#{' '.join(str(b) for b in enabled[i])} // enabled motors, faces 0-5")
    for k, j in enumerate(robot.joints):
        out.append(f"#{j.parent + 1} {j.child + 1} // joint {k + 1}")
    for k, (a, b) in enumerate(robot.links):
        out.append(f"#{a} {b} // link {k + 1}")
    return "\n".join(out) + "\n"
