"""Scenes: several robots and lone modules in one world (issue 11), simulated like one robot.

A Scene lays its parts end to end: the modules of part 0, then those of part 1, and so on, and their
joints likewise; each part keeps its own controller, which sees only its own modules and joints (a
ScheduleController's module numbers, a CPG's oscillators). simulate(scene) gives one Trajectory whose
per-module arrays follow that order (Scene.first_module says where each part begins) and whose events
("dock", "undock", "joint_broken") name modules in it. A scene may hold its own lights and obstacles
(issue 12): simulate(scene, lights=..., obstacles=...) adds those given to them.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from neubot._types import is_int
from neubot.model.controllers import SceneControllers
from neubot.model.environment import Light, Obstacle, check_all
from neubot.model.parts import MAX_MODULES, Joint, Module
from neubot.model.robot import Robot


class Scene:
    """Robots and lone modules (nb.Module, or a one-module Robot with its controller) in one world, with
    its lights (nb.Light) and obstacles (nb.Obstacle)."""

    def __init__(self, parts, lights=(), obstacles=()):
        self.lights = check_all(lights, Light, "lights")
        self.obstacles = check_all(obstacles, Obstacle, "obstacles")
        self.parts = []
        for k, p in enumerate(parts):
            if isinstance(p, Module):
                r = Robot()
                r.modules.append(replace(p))
                p = r
            if not isinstance(p, Robot):
                raise TypeError(f"scene part {k} must be a neubot Robot or Module, got {type(p).__name__}")
            if not p.modules:
                raise ValueError(f"scene part {k} has no module")
            self.parts.append(p.copy())
        if not self.parts:
            raise ValueError("a scene needs at least one robot or module")

    @classmethod
    def lattice(cls, nx: int, ny: int, nz: int, side: float = 0.1, spacing: float | None = None) -> Scene:
        """nx x ny x nz lone modules (no controller) on a cubic grid, `spacing` apart (default `side`: face to
        face, so that with Settings(magnets=True) every neighbouring pair docks at the first step into one
        cluster); module (i, j, k) at (spacing i, spacing j, spacing k), x fastest in the order."""
        for name, n in (("nx", nx), ("ny", ny), ("nz", nz)):
            if not (is_int(n) and n >= 1):
                raise ValueError(f"Scene.lattice: {name} must be a whole number >= 1, got {n!r}")
        if nx * ny * nz > MAX_MODULES:
            raise ValueError(f"Scene.lattice: {nx} x {ny} x {nz} modules, more than {MAX_MODULES:,}")
        step = side if spacing is None else spacing
        parts = []
        for k in range(nz):
            for j in range(ny):
                for i in range(nx):
                    lone = Robot()
                    lone.add_module(position=(step * i, step * j, step * k), side=side)
                    parts.append(lone)
        return cls(parts)

    @classmethod
    def heap(cls, n: int, mass: float = 1.3, spacing: float = 0.18, bottom: float = -0.82, seed: int = 1) -> Scene:
        """n lone modules `spacing` apart in rows of three and layers of nine, the lowest layer at height
        `bottom` (0.18 m above the default seabed), each turned at random (`seed`). Heavier than the
        water they displace (1 kg for the default side), they sink and pile on the seabed: the scene whose
        contacts Settings.dense_contacts is for (docs/physics.md, "Heaps")."""
        if not (is_int(n) and 1 <= n <= MAX_MODULES):
            raise ValueError(f"Scene.heap: n must be a whole number from 1 to {MAX_MODULES:,}, got {n!r}")
        if not (is_int(seed) and seed >= 0):
            raise ValueError(f"Scene.heap: seed must be a whole number >= 0, got {seed!r}")
        rng = np.random.default_rng(seed)
        parts = []
        for k in range(n):
            lone = Robot()
            q = rng.normal(size=4)
            position = (spacing * (k % 3), spacing * (k // 3 % 3), bottom + spacing * (k // 9))
            lone.add_module(position=position, mass=mass, orientation=tuple(q / np.linalg.norm(q)))
            parts.append(lone)
        return cls(parts)

    @property
    def first_module(self) -> list[int]:
        """Where each part's modules begin in the scene's (and the trajectory's) module order."""
        starts, n = [], 0
        for p in self.parts:
            starts.append(n)
            n += p.n_modules
        return starts

    def to_robot(self) -> Robot:
        """One Robot holding every part, driven by the parts' own controllers (what simulate runs)."""
        robot = Robot()
        joints_before = 0
        for start, p in zip(self.first_module, self.parts):
            robot.modules.extend(replace(m) for m in p.modules)
            robot.joints.extend(
                Joint(j.parent + start, j.parent_face, j.child + start, j.child_face, j.offset, j.actuated)
                for j in p.joints
            )
            robot.links.extend((a + joints_before, b + joints_before) for a, b in p.links)
            robot.polarity.update({(m + start, f): v for (m, f), v in p.polarity.items()})
            robot.sensors.extend(replace(s, module=s.module + start) for s in p.sensors)  # read and recorded
            joints_before += len(p.actuated_joints)
        robot.controller = SceneControllers(
            tuple(p.controller for p in self.parts),
            tuple(p.n_modules for p in self.parts),
            tuple(len(p.actuated_joints) for p in self.parts),
        )
        return robot

    def __repr__(self) -> str:
        world = "".join(
            f", {len(x)} {name}" for x, name in ((self.lights, "lights"), (self.obstacles, "obstacles")) if x
        )
        return f"Scene({len(self.parts)} parts, {sum(p.n_modules for p in self.parts)} modules{world})"
