"""Rigid groups as one body (cpp/neubot/rigid_group.hpp) against the ODE fixed joints they replace
(Settings(merge_rigid=False), the code path from before the merge), and what merging changes on purpose."""

import numpy as np
import pytest

import neubot as nb

# ODE's fixed joints are soft (world_cfm 1e-3, world_erp 0.2): they give by a fraction of a millimetre
# under the motors' torques, which a single body does not. Over 10 s this moves the half-rigid snake below
# by 0.1 mm (it travels 30 mm), and any change of the physics (a 1% change of the drag) by millimetres.
TOLERANCE = 5e-4  # [m], [rad]


def half_rigid(n: int) -> nb.Robot:
    """The staircase snake with every other joint rigid, on a sine gait."""
    sine = nb.SineController(amplitude=3.0, frequency=1.0, phase_lag=2.5)
    return nb.structures.snake(n, half_rigid=True).with_controller(sine)


def test_the_half_rigid_snake_is_the_snake_with_every_other_joint_rigid():
    robot, snake = nb.structures.snake(6, half_rigid=True), nb.structures.snake(6)
    assert [j.actuated for j in robot.joints] == [True, False, True, False, True]
    assert [m.position for m in robot.modules] == [m.position for m in snake.modules]
    assert robot.links == [(0, 1), (1, 2)]  # a chain of its three oscillators


def test_one_body_follows_the_fixed_joints_within_tolerance():
    robot = half_rigid(6)
    merged = nb.simulate(robot, settings=nb.Settings(merge_rigid=True), duration=10.0, sample_every=0.5)
    fixed = nb.simulate(robot, settings=nb.Settings(merge_rigid=False), duration=10.0, sample_every=0.5)
    assert merged.ok and fixed.ok and not merged.events and not fixed.events
    assert np.linalg.norm(merged.com[-1] - merged.com[0]) > 20 * TOLERANCE  # it swims
    for key in ("positions", "quaternions", "joint_angles"):
        worst = np.max(np.abs(getattr(merged, key) - getattr(fixed, key)))
        print(f"{key}: one body differs from fixed joints by {worst:.3g}")
        assert worst < TOLERANCE, key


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
