"""Pairs of modules that one hinge keeps apart are not tested for contact (World::mark_out_of_reach); a
robot that folds onto itself must still collide with itself."""

import numpy as np

import neubot as nb


def hook() -> nb.Robot:
    """Rigid 0-1-2 along x; a hinge about z on 2's top face; rigid 3-4 along x and 4-5 down: 5 starts
    beside 2 and, as the hinge turns towards half a circle, swings through the place of 1."""
    r = nb.Robot()
    m = [r.add_module()]
    for step, actuated in (((1, 0, 0), False), ((1, 0, 0), False), ((0, 0, 1), True), ((1, 0, 0), False)):
        m.append(r.grow(m[-1], r.face_towards(m[-1], step), actuated=actuated))
    m.append(r.grow(m[-1], r.face_towards(m[-1], (0, 0, -1)), actuated=False))
    return r.with_controller(nb.SineController(amplitude=0.0, offset=3.0))  # hold the hinge at 3 rad


def test_folding_robot_collides_with_itself():
    robot = hook()
    assert np.allclose(robot.modules[5].position, (0.3, 0, 0)) and np.allclose(robot.modules[1].position, (0.1, 0, 0))
    # The literal reading's soft joint swings 5 slowly onto 1; per_step would slam it there and break the hinge.
    traj = nb.simulate(robot, settings=nb.Settings(seabed=False, motor="literal"), duration=6.0, sample_every=0.05)
    assert traj.ok, traj.status
    hinge = traj.joint_angles[:, 2]
    gap = np.linalg.norm(traj.positions[:, 5] - traj.positions[:, 1], axis=1)
    print(f"hinge reaches {np.max(np.abs(hinge)):.2f} rad; modules 1 and 5 come within {gap.min():.3f} m")
    assert np.max(np.abs(hinge)) > np.pi / 2  # 5 has swung past 2's side towards 1
    assert gap.min() > 0.08  # stopped against 2 and 1: without those contacts it would end at 1's place
    assert abs(hinge[-1]) < 2.8  # short of the setpoint


def stacked_pair() -> nb.Scene:
    """Two heavy lone modules on the seabed, the upper one turned by 0.3 rad about z and resting on the lower."""
    lower, upper = nb.Robot(), nb.Robot()
    lower.add_module(position=(0, 0, -0.9), mass=1.3)
    upper.add_module(position=(0, 0, -0.79), mass=1.3, orientation=(np.cos(0.15), 0, 0, np.sin(0.15)))
    return nb.Scene([lower, upper])


def test_fewer_contact_points_keep_the_patch_stiff():
    """Settings.module_contacts thins a module pair's contacts to the deepest and most spread ones
    (contact_patch.hpp), each kept point softer by kept / found so that the patch holds as before."""
    run = {
        keep: nb.simulate(stacked_pair(), nb.Settings(module_contacts=keep), duration=3.0, sample_every=0.5)
        for keep in (0, 1000, 3)
    }
    assert all(t.status == "ok" for t in run.values())
    # Taking every point through the thinning path changes nothing, bit for bit.
    assert np.array_equal(run[1000].positions, run[0].positions)
    assert np.array_equal(run[1000].quaternions, run[0].quaternions)
    assert not np.array_equal(run[3].positions, run[0].positions)  # points were dropped
    gap = {keep: t.positions[-1, 1, 2] - t.positions[-1, 0, 2] for keep, t in run.items()}
    print(f"rest gap between the centres: all points {gap[0]:.5f} m, three {gap[3]:.5f} m")
    assert 0.09 < gap[0] < 0.1  # the soft contact (module_cfm) sinks the upper module by a few mm
    assert abs(gap[3] - gap[0]) < 1e-3  # fewer springs, each stiffer by found / kept


def test_a_folding_robot_collides_with_itself_through_four_points_a_pair():
    traj = nb.simulate(
        hook(), settings=nb.Settings(seabed=False, motor="literal", module_contacts=4), duration=6.0, sample_every=0.05
    )
    gap = np.linalg.norm(traj.positions[:, 5] - traj.positions[:, 1], axis=1)
    assert traj.ok and np.max(np.abs(traj.joint_angles[:, 2])) > np.pi / 2 and gap.min() > 0.08
