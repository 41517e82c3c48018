"""Predefined robots of the thesis (ch. 8 and 10, Fig. 10.1)."""
from __future__ import annotations

from .robot import DEFAULT_SIDE, Robot

# Alternating the docking direction between +y and +x makes a staircase in the horizontal plane: the
# joints turn in turn about the y and the x axis, so each one swings the rest of the body out of line. A
# straight line of modules would only twist about its own axis (joints turn about face normals), which is
# why the thesis's snake "is not a simple alignment of modules" (Fig. 10.1).
_SNAKE_STEPS = ((0.0, 1.0, 0.0), (1.0, 0.0, 0.0))


def snake(n: int = 6, side: float = DEFAULT_SIDE, actuated: bool = True) -> Robot:
    """A chain of `n` modules, each docked by its face 0 to its predecessor, all joints actuated (ch. 10.1)."""
    if not isinstance(n, int) or n < 1:
        raise ValueError(f"a snake needs at least one module, got n={n!r}")
    robot = Robot()
    prev = robot.add_module(side=side)
    for k in range(1, n):
        face = robot.face_towards(prev, _SNAKE_STEPS[(k - 1) % 2])
        prev = robot.grow(prev, face, actuated=actuated, side=side)
    return robot
