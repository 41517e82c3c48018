"""Predefined robots of the thesis (ch. 8 and 10, Figs. 10.1, 10.2 and 10.7), with their oscillators.

Each builder returns a Robot whose actuated joints carry one oscillator each, numbered in joint order, and
whose `links` join the oscillators that are coupled (the link graph of Fig. 10.2 that synaptic spreading
follows). The thesis shows these robots only in pictures; the text fixes what is reproduced here:
  snake    all joints actuated, and "not a simple alignment of modules because of the rotation axis";
           oscillators in a chain.
  tetrapod six actuated joints, all in the legs (two body oscillators were too unstable); the coupling of
           the quadruped of [30]: left-right and fore-hind between the hips.
  arrow    a chain of oscillators along each of its two limbs, twelve in all, the two chains linked at
           the head "for their synchronisation".
  spiral   a snake twisted by a constant angular offset at every joint (Fig. 10.7).
Where the pictures hold details the text does not, the choice is written at the builder.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from neubot.model.parts import DEFAULT_SIDE
from neubot.model.robot import Robot

# Alternating the docking direction between +y and +x makes a staircase in the horizontal plane: the
# joints turn in turn about the y and the x axis, so each one swings the rest of the body out of line. A
# straight line of modules would only twist about its own axis (joints turn about face normals).
_STAIRCASE = ((0.0, 1.0, 0.0), (1.0, 0.0, 0.0))


def _grow_staircase(robot, start, steps, n, side, offset=0.0, every_other_rigid=False):
    """Dock n modules one after the other from `start`, cycling through the world directions `steps`."""
    prev = start
    for k in range(n):
        face = robot.face_towards(prev, steps[k % len(steps)])
        prev = robot.grow(prev, face, offset=offset, side=side, actuated=not (every_other_rigid and k % 2))
    return prev


def _chain(first: int, count: int) -> list[tuple[int, int]]:
    return [(k, k + 1) for k in range(first, first + count - 1)]


def snake(n: int = 6, side: float = DEFAULT_SIDE, half_rigid: bool = False) -> Robot:
    """A chain of `n` modules, each docked by its face 0 to its predecessor, all joints actuated (ch. 10.1);
    its oscillators form a chain. half_rigid: the same staircase with its 2nd, 4th, ... joints rigid, so
    that pairs of modules move as one body (docs/physics.md, rigid groups)."""
    if not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"a snake needs at least two modules, got n={n!r}")
    robot = Robot()
    _grow_staircase(robot, robot.add_module(side=side), _STAIRCASE, n - 1, side, every_other_rigid=half_rigid)
    robot.links = _chain(0, len(robot.actuated_joints))
    return robot


def spiral(n: int = 8, twist: float = np.pi / 4, side: float = DEFAULT_SIDE) -> Robot:
    """The snake with every joint placed at the angular offset `twist`, which coils it (Fig. 10.7 right).
    The thesis set the spiral's offsets by hand and found the GA undid them; here they are the placement."""
    if not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"a spiral needs at least two modules, got n={n!r}")
    robot = Robot()
    prev = robot.add_module(side=side)
    for k in range(n - 1):
        # steps in the module's own frame, sideways (face 2) then straight on (face 1, opposite the docked
        # face 0): the staircase of the snake, with the twist accumulating into a coil
        prev = robot.grow(prev, 2 if k % 2 == 0 else 1, offset=twist, side=side)
    robot.links = _chain(0, n - 1)
    return robot


def tetrapod(side: float = DEFAULT_SIDE) -> Robot:
    """A rigid body of three modules along x with four two-module legs hanging from the end modules.

    Each leg is an upper module docked on a side face of the body (the hip, turning about y) and a lower
    module below it (the knee, turning about z, which feathers the lower module). Hips are actuated, the
    hind knees too: six oscillators, all in the legs (ch. 10.1); the fore knees are rigid. The body's
    middle module keeps fore and hind legs apart so that they do not rub. Oscillators: 0 fore-left hip,
    1 fore-right hip, 2 hind-left hip, 3 hind-left knee, 4 hind-right hip, 5 hind-right knee.
    """
    robot = Robot()
    hind = robot.add_module(side=side)
    middle = robot.grow(hind, 0, actuated=False, side=side)
    fore = robot.grow(middle, robot.face_towards(middle, (1, 0, 0)), actuated=False, side=side)
    for body, knee_actuated in ((fore, False), (hind, True)):
        for y in (1.0, -1.0):
            hip = robot.grow(body, robot.face_towards(body, (0, y, 0)), side=side)
            robot.grow(hip, robot.face_towards(hip, (0, 0, -1)), actuated=knee_actuated, side=side)
    # The quadruped coupling of [30]: a ring over the hips (left-right, fore-hind), each knee to its hip.
    robot.links = [(0, 1), (2, 4), (0, 2), (1, 4), (2, 3), (4, 5)]
    return robot


def arrow(limb: int = 6, side: float = DEFAULT_SIDE) -> Robot:
    """A head with two limbs trailing back at 45 degrees, each a staircase of `limb` modules, every joint
    actuated: a chain of oscillators along each limb (0..limb-1 left, limb..2 limb-1 right), the two chains
    linked at the head (ch. 10.1)."""
    if not isinstance(limb, (int, np.integer)) or limb < 1:
        raise ValueError(f"a limb needs at least one module, got limb={limb!r}")
    robot = Robot()
    head = robot.add_module(side=side)
    for y in (1.0, -1.0):
        _grow_staircase(robot, head, ((0.0, y, 0.0), (-1.0, 0.0, 0.0)), limb, side)
    robot.links = _chain(0, limb) + _chain(limb, limb) + [(0, limb)]
    return robot


STRUCTURES: dict[str, Callable[..., Robot]] = {"snake": snake, "tetrapod": tetrapod, "arrow": arrow, "spiral": spiral}

# Upper limit of the projection range per structure (ch. 10.3: 3 for the tetrapod, 4 for the arrow,
# 5 or 6 for the snake; the spiral is a snake).
MAX_RANGE = {"snake": 5, "tetrapod": 3, "arrow": 4, "spiral": 5}
