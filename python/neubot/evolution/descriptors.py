"""Descriptors of a robot, the axes of a quality-diversity archive (neubot.evolution.map_elites).

Body descriptors read the decoded Robot (its modules, joints and controller); behaviour descriptors read
the scored part of an episode (Task.scored: after the settling), averaged over the task's trials. Each has
a default range and number of bins, which give an integer descriptor one cell per value.

  body
    modules       M, the number of modules                                            [1, 15]
    actuated      the joints that are actuated (not rigid)                           [0, 14]
    rotating      the joints that rotate (RotationController direction +1 or -1;
                  0 for a robot whose joints all oscillate): the thesis's propeller
                  of ch. 11.6 has 2 of its 4 modules' joints rotating                  [0, 14]
    branching     modules joined to three or more others (branch points of the body's
                  tree; 0 for any chain, whichever module is the head)                 [0, (M - 2) / 2]
    symmetry      the share of modules whose mirror image through the head's x-z plane
                  (the head's front, face 0, is +x; up is +z) is the centre of a
                  module too, within a quarter of a side: 1 for a body mirror-symmetric
                  about its head's plane, 1/M for a limb all on one side              [1/M, 1]
    extent        the largest distance between two module centres, in module sides  [0, M - 1]
  behaviour
    straightness  |net horizontal displacement| / horizontal path length of the centre
                  of mass, sample to sample (0 when it did not move)                  [0, 1]
    depth         net vertical displacement of the centre of mass per minute [m/min]
                  (negative: it sank)
    turning       |net change of heading| of module 0 per minute [rad/min]: the heading
                  is the angle of its x axis in the horizontal plane, unwrapped sample
                  to sample (so a turn faster than half a revolution per sample aliases)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from neubot.model.controllers import RotationController
from neubot.model.geometry import quat_to_matrix
from neubot.model.robot import Robot


@dataclass(frozen=True)
class Descriptor:
    """One axis: its kind ("body": value(robot); "behaviour": value(scored trajectory)), the default
    range and bins of an archive over it, and what it measures."""

    kind: str
    value: Callable
    range: tuple[float, float]
    bins: int
    doc: str


def modules(robot: Robot) -> float:
    return float(robot.n_modules)


def actuated(robot: Robot) -> float:
    return float(len(robot.actuated_joints))


def rotating(robot: Robot) -> float:
    c = robot.controller
    return float(sum(d != 0 for d in c.directions)) if isinstance(c, RotationController) else 0.0


def branching(robot: Robot) -> float:
    degree = np.zeros(robot.n_modules, int)
    for j in robot.joints:
        degree[j.parent] += 1
        degree[j.child] += 1
    return float(np.sum(degree >= 3))


def _centres_in_head_frame(robot: Robot) -> np.ndarray:
    p = np.array([m.position for m in robot.modules], float)
    head = robot.modules[0]
    return (p - p[0]) @ quat_to_matrix(head.orientation)  # rows: R^T (p - p_head)


def symmetry(robot: Robot) -> float:
    p = _centres_in_head_frame(robot)
    mirrored = p * np.array([1.0, -1.0, 1.0])
    gaps = np.linalg.norm(mirrored[:, None, :] - p[None, :, :], axis=2)
    tolerance = 0.25 * min(m.side for m in robot.modules)
    return float(np.mean(gaps.min(axis=1) <= tolerance))


def extent(robot: Robot) -> float:
    p = np.array([m.position for m in robot.modules], float)
    gaps = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2)
    return float(gaps.max() / robot.modules[0].side)


def straightness(traj) -> float:
    xy = traj.com[:, :2]
    path = float(np.sum(np.linalg.norm(np.diff(xy, axis=0), axis=1)))
    return float(np.linalg.norm(xy[-1] - xy[0]) / path) if path > 0 else 0.0


def depth(traj) -> float:
    return traj._per_minute(float(traj.com[-1, 2] - traj.com[0, 2]))


def turning(traj) -> float:
    w, x, y, z = (traj.quaternions[:, 0, k] for k in range(4))
    heading = np.arctan2(2.0 * (x * y + w * z), 1.0 - 2.0 * (y * y + z * z))  # module 0's x axis, rotated
    return traj._per_minute(abs(float(np.sum(np.diff(np.unwrap(heading))))))


DESCRIPTORS: dict[str, Descriptor] = {
    "modules": Descriptor("body", modules, (0.5, 15.5), 15, "modules"),
    "actuated": Descriptor("body", actuated, (-0.5, 14.5), 15, "actuated joints"),
    "rotating": Descriptor("body", rotating, (-0.5, 14.5), 15, "rotating joints"),
    "branching": Descriptor("body", branching, (-0.5, 6.5), 7, "modules joined to 3 or more others"),
    "symmetry": Descriptor("body", symmetry, (0.0, 1.0), 5, "share of modules mirrored about the head's x-z plane"),
    "extent": Descriptor("body", extent, (0.0, 14.0), 7, "largest distance between module centres [sides]"),
    "straightness": Descriptor("behaviour", straightness, (0.0, 1.0), 10, "net / path horizontal distance"),
    "depth": Descriptor("behaviour", depth, (-2.0, 2.0), 8, "vertical speed of the centre of mass [m/min]"),
    "turning": Descriptor("behaviour", turning, (0.0, 4.0 * math.pi), 8, "net heading change [rad/min]"),
}


def check_names(names, what: str = "descriptors") -> tuple[str, ...]:
    """The names as a tuple; ValueError naming one that is not a descriptor."""
    if isinstance(names, str) or not all(isinstance(n, str) for n in names):
        raise ValueError(f"{what} must be a list of descriptor names, got {names!r}")
    for n in names:
        if n not in DESCRIPTORS:
            raise ValueError(f"{what}: unknown descriptor {n!r}; known: {', '.join(DESCRIPTORS)}")
    return tuple(names)


def describe(names, robot: Robot, scored: list) -> tuple[float, ...]:
    """The values of the descriptors `names` for `robot`, its behaviour the mean over its scored
    trajectories (NaN when there is none: the episode failed before a trial was scored)."""
    out = []
    for n in names:
        d = DESCRIPTORS[n]
        if d.kind == "body":
            out.append(d.value(robot))
        else:
            out.append(float(np.mean([d.value(t) for t in scored])) if scored else math.nan)
    return tuple(out)
