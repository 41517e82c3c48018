"""What a run of docking modules built (issue 11): the structure holding a module at the end of a run,
as a Robot that can be simulated again (e.g. with a CPG, once self-assembly is done).

The World's joints made by docking carry the setpoint 0 (they hold their docking angle) because the
controllers of a run are fixed at its start; a structure that should swim is taken out of the run with
assembled_robot() and given a controller of its own.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from neubot.model import geometry as geo
from neubot.model import structures
from neubot.model.controllers import Command, HomingController, ScheduleController, SineController
from neubot.model.robot import Robot
from neubot.model.scene import Scene


def attach_offset(q_parent, parent_face: int, q_child, child_face: int) -> float:
    """The `offset` of Robot.attach that turns the child to (nearly) orientation q_child on the parent
    at q_parent: the turn about the parent face's normal, in (-pi, pi] (cpp/neubot/magnets.cpp's
    dock_offset, for the events of docks)."""
    relative = geo.quat_to_matrix(q_parent).T @ geo.quat_to_matrix(q_child)
    turn = geo.quat_to_matrix(geo.turn_face_onto(geo.FACE_NORMALS[child_face], -geo.FACE_NORMALS[parent_face]))
    spin = relative @ turn.T
    n = geo.FACE_NORMALS[parent_face]
    t = geo.FACE_NORMALS[(parent_face // 2 + 1) % 3 * 2]
    st = spin @ t
    return float(np.arctan2(n @ np.cross(t, st), t @ st))


def assembled_robot(traj, root: int = 0) -> Robot:
    """The structure holding module `root` at the end of `traj`: the robot's joints that neither broke nor
    undocked and the docks of the run, rebuilt by Robot.attach from root's final pose (so that docked
    faces meet exactly), every joint actuated as docks make them. Modules are numbered breadth first
    from root, joints in the order they are reached; `links` chain the joints' oscillators in that order."""
    robot = traj.robot
    gone = {e.joint for e in traj.events if e.kind in ("undock", "joint_broken")}
    edges = [(j.parent, j.parent_face, j.child, j.child_face) for k, j in enumerate(robot.joints) if k not in gone]
    edges += [
        (e.modules[0], e.faces[0], e.modules[1], e.faces[1])
        for e in traj.events
        if e.kind == "dock" and e.joint not in gone
    ]
    q = traj.quaternions[-1]
    out = Robot()

    def add(m):
        src = robot.modules[m]
        return out.add_module(position=traj.positions[-1, m], orientation=q[m], side=src.side, mass=src.mass)

    index = {root: add(root)}
    todo = deque([root])
    while todo:
        m = todo.popleft()
        for a, fa, b, fb in edges:
            for here, face, there, there_face in ((a, fa, b, fb), (b, fb, a, fa)):
                if here == m and there not in index:
                    index[there] = add(there)
                    offset = attach_offset(q[here], face, q[there], there_face)
                    out.attach(index[here], face, index[there], there_face, offset=offset)
                    todo.append(there)
    out.links = [(k, k + 1) for k in range(len(out.joints) - 1)]
    return out


# The faces of the staircase snake (structures.snake) that each newcomer offers once docked: module k
# docks its face 0 onto the face its predecessor offers, upright; the offered faces then point to +x and
# +y of the world in turn, as structures.snake grows it. The seed offers face 2 (+y).
_SNAKE_OFFERS = (2, 3)


def self_assembly_scene(n: int = 6, seed: int = 0, stagger: float = 25.0, near: float = 0.5, far: float = 1.5):
    """n lone modules scattered (from `seed`) around a seed module at the origin, which recruit each
    other into the staircase snake of structures.snake(n): module k (k >= 1) starts homing at
    (k - 1) * stagger seconds and docks its face 0 onto the one free attracting face, the one its
    predecessor offers. Positions lie `near` to `far` metres from the seed, at least 0.3 m apart, all at
    the seed's depth, upright, with random headings. Returns a Scene (simulate it with
    Settings(magnets=True, ballast=...))."""

    rng = np.random.default_rng(seed)
    first = Robot()
    first.add_module()
    for f in range(6):
        first.set_polarity(0, f, "attract" if f == 2 else "neutral", "neutral")  # as a homing module offers
    # The seed holds its place on its jets: without it the structure, pushed by each newcomer, drifts off.
    first = first.with_controller(HomingController(target="pose"))
    parts, placed = [first], [np.zeros(3)]
    for k in range(1, n):
        while True:
            r, a = rng.uniform(near, far), rng.uniform(-np.pi, np.pi)
            p = np.array([r * np.cos(a), r * np.sin(a), 0.0])
            if min(np.linalg.norm(p - q) for q in placed) >= 0.3:
                break
        placed.append(p)
        yaw = rng.uniform(-np.pi, np.pi)
        lone = Robot()
        lone.add_module(position=p, orientation=(np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)))
        offer = _SNAKE_OFFERS[(k - 1) % 2] if k < n - 1 else None
        homing = HomingController(target="face", start=(k - 1) * stagger, offer=offer, range=4 * far)
        parts.append(lone.with_controller(homing))
    return Scene(parts)


def is_chain(robot: Robot) -> bool:
    """Whether the robot's modules form one line (each module in at most two joints)."""
    degree = np.zeros(robot.n_modules, int)
    for j in robot.joints:
        degree[[j.parent, j.child]] += 1
    return robot.n_modules >= 2 and degree.max() <= 2 and len(robot.joints) == robot.n_modules - 1


def replacement_scene(
    n: int = 6, newcomer=(0.8, -0.6, 0.0), release_at: float = 5.0, start: float = 10.0, swim_at: float = 60.0
):
    """The repair of ch. 3.2, "rejecting a broken module and its replacement by another": structures.snake(n)
    holds still, lets its tail go at `release_at` (a schedule's release: the tail's face repels) and
    drives the tail away on its jets for 20 s; a lone module at `newcomer` starts homing at `start` and
    docks onto the freed face, the only one that attracts (inner ring attract, outer neutral; the others
    are neutral, which holds joints as well: only repulsion undocks). From `swim_at` the snake swims with
    its sine wave (nb.SineController()), which drives the newcomer's joint as its last one.
    Returns (Scene, the tail's Joint)."""

    snake = structures.snake(n)
    tail = snake.joints[-1]
    for m in range(n):
        for f in range(6):
            snake.set_polarity(m, f, "neutral", "neutral")
    snake.set_polarity(tail.parent, tail.parent_face, "attract", "neutral")
    snake.set_polarity(tail.child, tail.child_face, "attract", "attract")
    away = [Command.thrust(release_at, tail.child, 0.05, jet=j) for j in (2, 3)]  # backwards, off the snake
    commands = [Command.drive(0.0, 0.0), Command.release(release_at, tail.child, tail.child_face), *away]
    commands += [Command.thrust(release_at + 20.0, tail.child, 0.0), Command.drive(swim_at, 1.0)]
    lone = Robot()
    lone.add_module(position=newcomer)
    lone = lone.with_controller(HomingController(target="face", start=start, offer=None, range=5.0))
    return Scene([snake.with_controller(ScheduleController(commands, base=SineController())), lone]), tail
