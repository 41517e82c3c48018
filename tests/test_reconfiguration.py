"""Lone modules steering themselves, scenes of many modules, release and re-docking, self-assembly
(issue 11; thesis ch. 3.1, 3.2). Each episode here takes well under a second."""

import numpy as np
import pytest

import neubot as nb
from neubot.model.assembly import assembled_robot, attach_offset, is_chain, replacement_scene, self_assembly_scene

C = nb.Command
SETTINGS = nb.Settings(magnets=True, ballast=0.01, seabed=False)


def lone(position=(0, 0, 0), yaw=0.0, controller=None):
    r = nb.Robot()
    r.add_module(position=position, orientation=(np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)))
    return r.with_controller(controller)


def heading(q):
    return 2 * np.arctan2(q[3], q[0])


def test_homing_to_a_pose():
    home = nb.HomingController(target="pose", position=(0.5, -0.3, 0.2), yaw=1.0)
    traj = nb.simulate(lone(yaw=-2.0, controller=home), SETTINGS, 40.0, 1.0)
    assert traj.ok
    assert np.linalg.norm(traj.positions[-1, 0] - [0.5, -0.3, 0.2]) < 0.01
    assert abs(heading(traj.quaternions[-1, 0]) - 1.0) < 0.02


def test_homing_docks_onto_the_one_attracting_free_face_and_stops():
    seed = lone()
    for f in range(6):
        seed.set_polarity(0, f, "attract" if f == 3 else "neutral", "neutral")
    newcomer = lone((0.3, 0.6, 0.0), yaw=2.5, controller=nb.HomingController(target="face", offer=None))
    traj = nb.simulate(nb.Scene([seed, newcomer]), SETTINGS, 60.0, 1.0)
    docks = [e for e in traj.events if e.kind == "dock"]
    assert traj.ok and len(docks) == 1
    assert docks[0].modules == (0, 1) and docks[0].faces == (3, 0)  # came round to the -y face
    # The event's offset is the turn Robot.attach would give it (the C++ and Python conventions agree).
    i = int(np.searchsorted(traj.t, docks[0].t)) + 1
    q = traj.quaternions[i]
    assert abs(attach_offset(q[0], 3, q[1], 0) - docks[0].offset) < 0.02
    assert (traj.thrust[-1, 1] == 0).all()  # docked: its jets are off


def test_two_homing_modules_do_not_dock_to_each_other():
    a = lone((0, 0, 0), 0.0, nb.HomingController(target="face", offer=None))
    b = lone((0.4, 0, 0), np.pi, nb.HomingController(target="face", offer=None))
    traj = nb.simulate(nb.Scene([a, b]), SETTINGS, 20.0, 1.0)
    assert traj.ok and not traj.events  # inner rings attract, outer rings repel: the pair is neutral


def test_a_scene_lays_out_parts_in_order_each_with_its_own_controller():
    snake = nb.structures.snake(3).with_controller(nb.SineController())
    scene = nb.Scene([lone((0, -1, 0), controller=nb.JetController({0: 0.02, 1: 0.02})), snake, nb.Module((1, -1, 0))])
    assert scene.first_module == [0, 1, 4]
    traj = nb.simulate(scene, SETTINGS, 5.0, 1.0)
    assert traj.ok and traj.positions.shape[1] == 5 and traj.joint_angles.shape[1] == 2
    assert traj.positions[-1, 0, 0] > 0.2  # the lone module swam along +x
    assert np.ptp(traj.joint_angles[:, 0]) > 0.1  # the snake's sine drives its joints
    assert np.abs(traj.positions[-1, 4] - (1, -1, 0)).max() < 1e-3  # the module without controller stays
    alone = nb.simulate(snake, SETTINGS, 5.0, 1.0)  # the snake is far from the others: as if alone
    assert np.abs(alone.joint_angles - traj.joint_angles).max() < 1e-9


def test_scenes_are_deterministic_across_threads():
    scene = self_assembly_scene(4, seed=3, stagger=10.0)
    one = nb.simulate(scene, SETTINGS, 30.0, 1.0)
    many = nb.simulate_many([scene, scene], SETTINGS, 30.0, 1.0, threads=2)
    for t in many:
        assert np.array_equal(t.positions, one.positions) and t.events == one.events


def test_a_snake_releases_its_tail_and_a_lone_module_takes_its_place():
    scene, tail = replacement_scene(swim_at=60.0)
    traj = nb.simulate(scene, SETTINGS, 100.0, 1.0)
    assert traj.ok
    kinds = [(e.kind, e.modules, e.faces) for e in traj.events]
    assert kinds == [("undock", (4, 5), (3, 0)), ("dock", (4, 6), (tail.parent_face, 0))]
    assert np.linalg.norm(traj.positions[-1, 5] - traj.positions[-1, 4]) > 1.0  # the tail swam away
    rebuilt = assembled_robot(traj, 0)
    assert rebuilt.n_modules == 6 and is_chain(rebuilt)
    snake = nb.structures.snake(6)
    assert [(j.parent_face, j.child_face) for j in rebuilt.joints] == [
        (j.parent_face, j.child_face) for j in snake.joints
    ]
    # From 60 s the snake swims on, its sine driving the newcomer's joint in the tail's place.
    newcomer_joint = [attach_offset(traj.quaternions[k, 4], 3, traj.quaternions[k, 6], 0) for k in range(60, 100)]
    assert np.ptp(newcomer_joint[:1]) == 0 and np.ptp(newcomer_joint) > 0.3
    body = traj.positions[:, [0, 1, 2, 3, 4, 6]].mean(axis=1)
    speed = np.linalg.norm(body[100] - body[65]) / 35 * 60
    alone = nb.simulate(snake.with_controller(nb.SineController()), SETTINGS, 40.0, 1.0)
    reference = np.linalg.norm(alone.com[40] - alone.com[5]) / 35 * 60
    assert speed > 0.5 * reference  # 1.5 against 2.1 m/min: the newcomer docked 3 mm into its neighbour


@pytest.mark.parametrize("seed", [0, 1])
def test_six_lone_modules_assemble_into_the_snake(seed):
    traj = nb.simulate(self_assembly_scene(6, seed), SETTINGS, 160.0, 2.0)
    assert traj.ok and [e.kind for e in traj.events] == ["dock"] * 5
    built = assembled_robot(traj, 0)
    snake = nb.structures.snake(6)
    assert [(j.parent_face, j.child_face) for j in built.joints] == [
        (j.parent_face, j.child_face) for j in snake.joints
    ]
    assert all(abs(j.offset) < 0.05 for j in built.joints)  # upright, as structures.snake grows it


def test_homing_and_scene_inputs_are_checked():
    with pytest.raises(ValueError, match="target must be"):
        nb.HomingController(target="moon")
    with pytest.raises(ValueError, match="offer must be a face 1 to 5"):
        nb.HomingController(offer=0)
    with pytest.raises(TypeError, match="scene part 1 must be a neubot Robot or Module"):
        nb.Scene([lone(), "snake"])
    scene = nb.Scene([lone(), lone((1, 0, 0), controller=nb.ScheduleController([C.release(1.0, 1, 0)]))])
    with pytest.raises(ValueError, match=r"scene part 1: schedule command 0 \(t = 1 s\): module 1 does not exist"):
        nb.simulate(scene, SETTINGS, 1.0)


def test_a_scene_round_trips_through_json():
    robot = self_assembly_scene(3, seed=0).to_robot()
    assert nb.Robot.from_json(robot.to_json()) == robot


def test_the_views_show_jets_magnets_and_docks():
    from neubot.viz.scene import Scene as View

    pair = nb.Robot()
    pair.add_module(position=(0, 0, 0))
    pair.add_module(position=(0.4, 0, 0), orientation=(0, 0, 0, 1))
    commands = [C.thrust(0, m, 0.01, jet=j) for m in (0, 1) for j in (0, 1)] + [C.thrust(6, 0, 0), C.thrust(6, 1, 0)]
    traj = nb.simulate(
        pair.with_controller(nb.ScheduleController([*commands, C.release(8, 0, 0)])), SETTINGS, 10.0, 1.0
    )
    view = View.from_trajectory(traj)
    assert view.docked == [0] and [view.intact(i)[0] for i in (3, 5, 9)] == [False, True, False]
    assert len(view.jet_streams(2)) == 4 and len(view.jet_streams(7)) == 0  # two jets on each, then off
    points, net, _ = view.magnet_faces(5)
    assert len(points) == 10 and (net > 0).all()  # docked faces leave the field
    assert (view.magnet_faces(9)[1] < 0).sum() == 1  # the releasing face repels
    assert view.last_event(2) == "" and view.last_event(9).startswith("undock of modules 0 and 1")
    assert View.from_trajectory(nb.simulate(pair, nb.Settings(seabed=False), 1.0)).magnet_faces(0)[1].size == 0


@pytest.mark.parametrize("merge_rigid", [True, False])
def test_releasing_a_rigid_joint_needs_separate_bodies(merge_rigid):
    """A rigid joint inside a merged group has no ODE joint to release: the command leaves it (and the
    process) whole; with merge_rigid=False the fixed joint undocks as a hinge does."""
    bar = nb.Robot()
    bar.add_module()
    bar.grow(0, 0, actuated=False)
    robot = bar.with_controller(nb.ScheduleController([C.release(0.5, 0, 0)]))
    traj = nb.simulate(robot, SETTINGS.replace(merge_rigid=merge_rigid), 2.0, 0.5)
    assert traj.status == "ok"
    assert [e.kind for e in traj.events] == ([] if merge_rigid else ["undock"])
