"""Rigid groups as one body (cpp/neubot/rigid_group.hpp) against the ODE fixed joints they replace
(Settings(merge_rigid=False), the code path from before the merge), and what merging changes on purpose."""

import numpy as np
import pytest

import neubot as nb

# ODE's fixed joints are soft (world_cfm 1e-3, world_erp 0.2): they give by a fraction of a millimetre
# under the motors' torques, which a single body does not. Over 10 s this moves the half-rigid snake below
# by 0.1 mm under the literal reading's soft motors on its fastest sine (it travels 31 mm), by 0.5 mm and
# 0.003 rad under per_step's quicker ones on the default sine (it travels 49 mm); any change of the
# physics (a 1% change of the drag) moves it by millimetres.
TOLERANCE = {"literal": 5e-4, "per_step": 5e-3}  # [m], [rad]
GAIT = {"literal": nb.SineController(3.0, 1.0, 2.5), "per_step": nb.SineController()}


def half_rigid(n: int, motor: str = "per_step") -> nb.Robot:
    """The staircase snake with every other joint rigid, on a sine gait that swims intact under `motor`."""
    return nb.structures.snake(n, half_rigid=True).with_controller(GAIT[motor])


def test_the_half_rigid_snake_is_the_snake_with_every_other_joint_rigid():
    robot, snake = nb.structures.snake(6, half_rigid=True), nb.structures.snake(6)
    assert [j.actuated for j in robot.joints] == [True, False, True, False, True]
    assert [m.position for m in robot.modules] == [m.position for m in snake.modules]
    assert robot.links == [(0, 1), (1, 2)]  # a chain of its three oscillators


@pytest.mark.parametrize("motor", sorted(TOLERANCE))
def test_one_body_follows_the_fixed_joints_within_tolerance(motor):
    robot, tolerance = half_rigid(6, motor), TOLERANCE[motor]
    merged = nb.simulate(robot, settings=nb.Settings(merge_rigid=True, motor=motor), duration=10.0, sample_every=0.5)
    fixed = nb.simulate(robot, settings=nb.Settings(merge_rigid=False, motor=motor), duration=10.0, sample_every=0.5)
    assert merged.ok and fixed.ok and not merged.events and not fixed.events
    assert np.linalg.norm(merged.com[-1] - merged.com[0]) > 8 * tolerance  # it swims
    for key in ("positions", "quaternions", "joint_angles"):
        worst = np.max(np.abs(getattr(merged, key) - getattr(fixed, key)))
        print(f"{key}: one body differs from fixed joints by {worst:.3g}")
        assert worst < tolerance, key


def test_rigid_modules_stay_docked_face_to_face():
    traj = nb.simulate(half_rigid(6), duration=5.0)
    for j, joint in enumerate(half_rigid(6).joints):
        if not joint.actuated:
            gap = np.linalg.norm(traj.positions[:, joint.parent] - traj.positions[:, joint.child], axis=1)
            assert np.allclose(gap, 0.1, atol=1e-12), j


@pytest.mark.parametrize("merge", [True, False])
def test_only_fixed_joints_break(merge):
    robot = nb.Robot()
    robot.add_module(external_force=(-30, 0, 0))
    robot.grow(0, 0, actuated=False, external_force=(30, 0, 0))
    traj = nb.simulate(robot, settings=nb.Settings(seabed=False, merge_rigid=merge), duration=1.0)
    assert traj.ok
    assert [e.kind for e in traj.events] == ([] if merge else ["joint_broken"])
