"""What every view draws, as plain arrays: module poses over time, cube corners, face centres, joints,
and the episode's lights and obstacles.

The viewer (plotly), the video (matplotlib) and the 3D snapshot all read a Scene, so that they agree on
geometry. Face numbering follows thesis Fig. 11.2: 0 = +x, 1 = -x, 2 = +y, 3 = -y, 4 = +z, 5 = -z.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from neubot import _core
from neubot.model.geometry import FACE_NORMALS
from neubot.model.parts import Joint

if TYPE_CHECKING:
    from neubot.model.robot import Robot

# Corner k of a unit cube sits at the signs of bits (x, y, z) = (k & 1, k & 2, k & 4).
CORNER_SIGNS = np.array([[1 if k & b else -1 for b in (1, 2, 4)] for k in range(8)], dtype=float)
# The four corners of each face, in order around it, faces in Fig. 11.2 order.
FACE_CORNERS = np.array([[1, 3, 7, 5], [0, 4, 6, 2], [2, 6, 7, 3], [0, 1, 5, 4], [4, 5, 7, 6], [0, 2, 3, 1]])
CUBE_EDGES = np.array([(a, a | b) for a in range(8) for b in (1, 2, 4) if not a & b])


def rotations(q) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of unit quaternions (..., 4) in (w, x, y, z) order."""
    q = np.asarray(q, dtype=float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        -2,
    )


@dataclass(frozen=True)
class Scene:
    """Poses of M modules at S times. rotations (S, M, 3, 3) map module frame to world frame."""

    t: np.ndarray
    positions: np.ndarray
    rotations: np.ndarray
    sides: np.ndarray
    com: np.ndarray
    robot: Robot
    seabed_z: float | None = None
    status: str = "ok"
    # (S, J) True where a joint does not hold: broken or undocked (its angle is NaN), or a dock not yet made
    broken: np.ndarray | None = None
    joints: tuple = ()  # the robot's joints, then those docks made during the run (magnets, ch. 6.4)
    thrust: np.ndarray | None = None  # (S, M, 8) each jet's thrust as a fraction of the maximum
    polarity: np.ndarray | None = None  # (S, M, 12) ring polarities, [face * 2 + ring]: 1, 0, -1
    jets: tuple = ()  # ((position in sides, thrust direction), ...) in the module frame, per jet
    events: tuple = ()  # the run's dock, undock and joint_broken events
    lights: tuple = ()  # neubot.Light
    obstacles: tuple = ()  # neubot.Obstacle

    def __post_init__(self):
        if not self.joints:
            object.__setattr__(self, "joints", tuple(self.robot.joints))

    def intact(self, i: int) -> np.ndarray:
        """(J,) True for the joints holding at frame i."""
        n = len(self.joints)
        return np.ones(n, bool) if self.broken is None else ~self.broken[i]

    @property
    def docked(self) -> list[int]:
        """The joints made by docks during the run."""
        return list(range(len(self.robot.joints), len(self.joints)))

    @classmethod
    def from_robot(cls, robot, settings=None) -> Scene:
        """The robot as placed, at t = 0."""
        if not robot.modules:
            raise ValueError("the robot has no module to show")
        pos = np.array([m.position for m in robot.modules], dtype=float)[None]
        rot = rotations(np.array([m.orientation for m in robot.modules], dtype=float))[None]
        sides = np.array([m.side for m in robot.modules], dtype=float)
        settings = _settings(settings)
        mass = np.array([m.mass if m.mass is not None else settings.mass_for(m.side) for m in robot.modules])
        com = (pos[0] * mass[:, None]).sum(0, keepdims=True) / mass.sum()
        return cls(np.zeros(1), pos, rot, sides, com, robot, _seabed(settings))

    @classmethod
    def from_trajectory(cls, traj, max_frames: int | None = None) -> Scene:
        """The recorded samples (those before any non-finite one), at most max_frames of them, evenly spread."""
        n = len(traj.t)
        if n == 0:
            raise ValueError("the trajectory has no sample to show")
        if traj.robot is None:
            raise ValueError("the trajectory does not carry its robot (Trajectory.robot is None)")
        finite = np.isfinite(traj.positions).all(axis=(1, 2)) & np.isfinite(traj.quaternions).all(axis=(1, 2))
        if not finite[0]:
            raise ValueError(f"the trajectory's first sample is not finite (status {traj.status!r})")
        n = int(np.argmin(finite)) if not finite.all() else n
        keep = np.arange(n)
        if max_frames is not None and n > max_frames:
            keep = np.unique(np.linspace(0, n - 1, max_frames).round().astype(int))
        sides = np.array([m.side for m in traj.robot.modules], dtype=float)
        joints, broken = _joints_over_time(traj)
        max_thrust = traj.settings.jet_max_thrust if traj.settings is not None else 1.0
        magnets = traj.settings is not None and traj.settings.magnets  # else every face would show "attract"
        return cls(
            np.asarray(traj.t, float)[keep],
            np.asarray(traj.positions, float)[keep],
            rotations(np.asarray(traj.quaternions, float)[keep]),
            sides,
            np.asarray(traj.com, float)[keep],
            traj.robot,
            _seabed(traj.settings),
            traj.status,
            broken[keep],
            joints,
            np.asarray(traj.thrust, float)[keep] / max(max_thrust, 1e-12),
            np.asarray(traj.polarity, float)[keep] if magnets else None,
            _core.JETS,
            tuple(e for e in traj.events if e.kind in _RECONFIGURATION),
            tuple(traj.lights),
            tuple(traj.obstacles),
        )

    @property
    def n_frames(self) -> int:
        return len(self.t)

    def corners(self, i: int) -> np.ndarray:
        """(M, 8, 3) world corners of every cube at frame i."""
        local = CORNER_SIGNS[None] * (self.sides[:, None, None] / 2)
        return self.positions[i][:, None] + np.einsum("mij,mkj->mki", self.rotations[i], local)

    def face_points(self, i: int, push: float = 1.0) -> np.ndarray:
        """(M, 6, 3) centres of the faces at frame i, `push` half-sides out from the module centre."""
        local = FACE_NORMALS[None] * (push * self.sides[:, None, None] / 2)
        return self.positions[i][:, None] + np.einsum("mij,mkj->mki", self.rotations[i], local)

    def joint_points(self, i: int) -> np.ndarray:
        """(J, 3) where each joint sits at frame i: the centre of the parent's docked face."""
        faces = self.face_points(i)
        return np.array([faces[j.parent, j.parent_face] for j in self.joints]).reshape(-1, 3)

    def joint_rings(self, i: int, radius: float = 0.75, points: int = 16):
        """Each joint drawn as a ring around the seam of its two faces (outside the cubes, so it shows), and a
        point just above the ring for its label: (J, points, 3) rings and (J, 3) label points, at frame i."""
        joints = self.joints
        centre = self.joint_points(i)
        rings, tags = np.zeros((len(joints), points, 3)), np.zeros((len(joints), 3))
        angle = np.linspace(0, 2 * np.pi, points, endpoint=False)
        for k, j in enumerate(joints):
            rot, side = self.rotations[i, j.parent], self.sides[j.parent]
            axis = j.parent_face // 2  # the hinge turns about this local axis
            u, v = (rot[:, a] for a in range(3) if a != axis)
            n = rot[:, axis]
            up = u if abs(u[2]) >= abs(v[2]) else v  # the in-plane axis nearest the vertical
            up = up if up[2] >= 0 else -up
            w = np.cross(n, up)
            rings[k] = centre[k] + radius * side * (np.cos(angle)[:, None] * up + np.sin(angle)[:, None] * w)
            tags[k] = centre[k] + (radius + 0.25) * side * up
        return rings, tags

    def last_event(self, i: int) -> str:
        """The latest dock, undock or break up to frame i, as a caption ("" if none)."""
        past = [e for e in self.events if e.t <= self.t[i] + 1e-9]
        if not past:
            return ""
        e = past[-1]
        return (
            f"{e.kind} of modules {e.modules[0]} and {e.modules[1]} (faces {e.faces[0]}, {e.faces[1]}) at {e.t:.1f} s"
        )

    def jet_streams(self, i: int, length: float = 2.0) -> np.ndarray:
        """(K, 2, 3) the water of each firing jet at frame i: from the jet backwards, up to `length` sides
        long at full thrust."""
        if self.thrust is None or not len(self.jets):
            return np.zeros((0, 2, 3))
        pos = np.array([p for p, _ in self.jets], float)
        direction = np.array([d for _, d in self.jets], float)
        out = []
        for m, k in zip(*np.nonzero(self.thrust[i] > 0)):
            rot, side = self.rotations[i, m], self.sides[m]
            start = self.positions[i, m] + rot @ (side * pos[k])
            out.append((start, start - rot @ direction[k] * length * side * self.thrust[i, m, k]))
        return np.array(out, float).reshape(-1, 2, 3)

    def magnet_faces(self, i: int):
        """The free faces whose magnets act at frame i: (K, 3) points just off the face, (K,) net
        polarity (inner + outer: positive attracts its like), and a label for each."""
        if self.polarity is None:
            return np.zeros((0, 3)), np.zeros(0), []
        covered = {(j.parent, j.parent_face) for j, on in zip(self.joints, self.intact(i)) if on}
        covered |= {(j.child, j.child_face) for j, on in zip(self.joints, self.intact(i)) if on}
        names = {1: "attract", 0: "neutral", -1: "repel"}
        pts, net, text = [], [], []
        faces = self.face_points(i, push=1.08)
        for m in range(len(self.sides)):
            for f in range(6):
                inner, outer = self.polarity[i, m, 2 * f], self.polarity[i, m, 2 * f + 1]
                if (m, f) in covered or (inner == 0 and outer == 0):
                    continue
                pts.append(faces[m, f])
                net.append(inner + outer)
                text.append(f"module {m}, face {f}: inner {names[int(inner)]}, outer {names[int(outer)]}")
        return np.array(pts, float).reshape(-1, 3), np.array(net, float), text

    def free_faces(self) -> np.ndarray:
        """(K, 2) (module, face) pairs of the faces that no joint covers."""
        docked = {(j.parent, j.parent_face) for j in self.robot.joints}
        docked |= {(j.child, j.child_face) for j in self.robot.joints}
        return np.array(
            [(m, f) for m in range(len(self.sides)) for f in range(6) if (m, f) not in docked], dtype=int
        ).reshape(-1, 2)

    @property
    def oscillators(self) -> list[int]:
        """The joint carrying each oscillator: oscillator k drives the k-th actuated joint."""
        return [k for k, j in enumerate(self.robot.joints) if j.actuated]

    def light_points(self, i: int) -> np.ndarray:
        """(L, 3) where each light is at frame i."""
        return np.array([light.at(self.t[i]) for light in self.lights]).reshape(-1, 3)

    def light_paths(self, points: int = 200) -> list[np.ndarray]:
        """(points, 3) positions of each light from the first frame's time to the last's."""
        t = np.linspace(self.t[0], self.t[-1], points)
        return [light.at(t) for light in self.lights]

    def obstacle_corners(self) -> np.ndarray:
        """(K, 8, 3) world corners of each obstacle box (corners ordered as a cube's, CORNER_SIGNS)."""
        out = np.zeros((len(self.obstacles), 8, 3))
        for k, o in enumerate(self.obstacles):
            local = CORNER_SIGNS * (np.asarray(o.size) / 2)
            out[k] = np.asarray(o.position) + local @ rotations(np.asarray(o.orientation)).T
        return out

    def bounds(self, seabed: bool = True) -> np.ndarray:
        """(2, 3) lower and upper corner of a box holding every cube at every frame, the lights and the
        obstacles (and the seabed)."""
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        points = [self.corners(i).reshape(-1, 3) for i in range(self.n_frames)]
        points += self.light_paths() + [self.obstacle_corners().reshape(-1, 3)]
        for c in points:
            if len(c):
                lo, hi = np.minimum(lo, c.min(0)), np.maximum(hi, c.max(0))
        if seabed and self.seabed_z is not None:
            lo[2] = min(lo[2], self.seabed_z)
        return np.array([lo, hi])


_RECONFIGURATION = ("dock", "undock", "joint_broken")


def _joints_over_time(traj):
    """The robot's joints and then one per dock of the run, and (S, J) where each does not hold."""
    robot = traj.robot
    joints = list(robot.joints)
    t = np.asarray(traj.t, float)
    n = len(joints)
    docks = [e for e in traj.events if e.kind == "dock"]
    ends = {e.joint: e.t for e in traj.events if e.kind in ("undock", "joint_broken")}
    broken = np.zeros((len(t), n + len(docks)), bool)
    broken[:, :n] = np.isnan(np.asarray(traj.joint_angles, float))
    for k, e in enumerate(docks):
        joints.append(Joint(e.modules[0], e.faces[0], e.modules[1], e.faces[1], e.offset))
        broken[:, n + k] = (t < e.t) | (t > ends.get(e.joint, np.inf))
    return tuple(joints), broken


def _settings(settings):
    if settings is None:
        from neubot.model.settings import Settings

        return Settings()
    return settings


def _seabed(settings):
    settings = _settings(settings)
    return float(settings.seabed_z) if settings.seabed else None
