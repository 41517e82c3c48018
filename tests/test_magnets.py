"""Magnetic faces, docking and undocking (thesis ch. 6.4), lone modules on their jets (ch. 3.1)."""

import numpy as np
import pytest

import neubot as nb

C = nb.Command
SETTINGS = nb.Settings(magnets=True, ballast=0.01, seabed=False)


def facing_pair(gap=0.3, neutral=False):
    """Two lone modules on the x axis, their faces 0 looking at each other `gap` apart."""
    robot = nb.Robot()
    robot.add_module(position=(0, 0, 0))
    robot.add_module(position=(0.1 + gap, 0, 0), orientation=(0, 0, 0, 1))  # turned half a circle about z
    if neutral:
        for m in range(2):
            for f in range(6):
                robot.set_polarity(m, f, "neutral", "neutral")
    return robot


def forward(t=0.0, value=0.01):
    """Both modules swim forward (+x of each: towards the other) on jets 0 and 1."""
    return [C.thrust(t, m, value, jet=j) for m in range(2) for j in (0, 1)]


def separation(traj):
    return np.linalg.norm(traj.positions[:, 1] - traj.positions[:, 0], axis=1)


def test_two_modules_swimming_together_dock():
    traj = nb.simulate(facing_pair().with_controller(nb.JetController({0: 0.01, 1: 0.01})), SETTINGS, 10.0, 0.5)
    assert traj.ok
    docks = [e for e in traj.events if e.kind == "dock"]
    assert len(docks) == 1
    e = docks[0]
    assert e.modules == (0, 1) and e.faces == (0, 0) and 0 < e.t < 10
    # Module 1 is upright, turned about z: in Robot.attach's terms, a half turn about the face normal.
    assert abs(abs(e.offset) - np.pi) < 0.05
    # From then on they move as one: the distance between centres stays put at one side (and the gap).
    after = separation(traj)[traj.t > e.t + 0.5]
    assert np.ptp(after) < 1e-3 and abs(after[0] - 0.1) < SETTINGS.dock_distance


def test_with_neutral_faces_they_touch_and_do_not_dock():
    robot = facing_pair(neutral=True).with_controller(nb.JetController({0: 0.01, 1: 0.01}))
    traj = nb.simulate(robot, SETTINGS, 10.0, 0.5)
    assert traj.ok and not traj.events
    assert abs(separation(traj)[-1] - 0.1) < 2e-3  # pressed face to face by the jets


def test_without_magnets_there_is_no_dock():
    robot = facing_pair().with_controller(nb.JetController({0: 0.01, 1: 0.01}))
    traj = nb.simulate(robot, SETTINGS.replace(magnets=False), 10.0, 0.5)
    assert traj.ok and not traj.events


def test_repel_after_docking_separates_them():
    commands = forward() + [C.thrust(6, 0, 0.0), C.thrust(6, 1, 0.0), C.release(8, 0, 0)]
    traj = nb.simulate(facing_pair().with_controller(nb.ScheduleController(commands)), SETTINGS, 12.0, 0.5)
    assert traj.ok
    assert [e.kind for e in traj.events] == ["dock", "undock"]
    undock = traj.events[1]
    assert undock.modules == (0, 1) and undock.faces == (0, 0) and abs(undock.t - 8.0) < SETTINGS.dt
    d = separation(traj)
    assert d[traj.t == 7.5][0] < 0.11 and d[-1] > 0.5  # docked, then pushed well apart
    assert (traj.polarity[-1, 0, :2] == -1).all() and (traj.polarity[-1, 1] == 1).all()


def test_a_docked_joint_still_breaks_above_the_force_limit():
    # Once docked, the jets stop and a strong pull on module 1 tears the pair apart.
    pull = [C.thrust(7, 1, 8.0, jet=2), C.thrust(7, 1, 8.0, jet=3)]  # module 1 backs away at 16 N
    commands = forward() + [C.thrust(6, 0, 0.0), C.thrust(6, 1, 0.0)] + pull
    settings = SETTINGS.replace(jet_max_thrust=10.0, joint_force_limit=5.0)
    traj = nb.simulate(facing_pair().with_controller(nb.ScheduleController(commands)), settings, 9.0, 0.5)
    kinds = [e.kind for e in traj.events]
    assert kinds[:2] == ["dock", "joint_broken"], kinds
    assert traj.events[1].modules == (0, 1) and traj.events[1].t > 7.0


def test_a_schedule_release_detaches_the_tail_of_a_snake_without_magnets():
    snake = nb.structures.snake(3)
    tail = snake.joints[-1]
    robot = snake.with_controller(nb.ScheduleController([C.release(1.0, tail.child, tail.child_face)]))
    traj = nb.simulate(robot, nb.Settings(), 2.0, 0.5)
    assert [(e.kind, e.joint) for e in traj.events] == [("undock", 1)]
    assert np.isnan(traj.joint_angles[-1, 1]) and not np.isnan(traj.joint_angles[-1, 0])


def test_jets_push_a_lone_ballasted_module_as_their_layout_says():
    robot = nb.Robot()
    robot.add_module(orientation=(np.cos(0.2), np.sin(0.2), 0, 0))  # tilted 0.4 rad about x
    traj = nb.simulate(robot.with_controller(nb.JetController({0: 0.02, 1: 0.02})), SETTINGS, 20.0, 1.0)
    assert traj.ok
    v = (traj.positions[-1, 0] - traj.positions[-2, 0]) / 1.0
    # Two jets of 0.02 N along +x against the drag of one face: v = sqrt(2 F / (rho A C_D)).
    assert abs(v[0] - np.sqrt(2 * 0.04 / (1000 * 0.01))) < 0.01 * 0.09
    _, x, y, _ = traj.quaternions[-1, 0]
    assert 1 - 2 * (x * x + y * y) > 0.999  # the ballast has turned its +z face back up
    assert (traj.thrust[-1, 0] == [0.02, 0.02, 0, 0, 0, 0, 0, 0]).all()


def test_jets_turn_the_module_when_unbalanced():
    robot = nb.Robot()
    robot.add_module()
    traj = nb.simulate(robot.with_controller(nb.JetController({1: 0.02})), SETTINGS, 3.0, 1.0)
    w, _, _, z = traj.quaternions[-1, 0]
    assert 2 * np.arctan2(z, w) > 0.3  # jet 1 turns it anticlockwise seen from above


def test_polarity_and_commands_are_validated_naming_module_and_face():
    robot = facing_pair()
    with pytest.raises(ValueError, match="module 1, face 3: inner ring: polarity must be one of"):
        robot.set_polarity(1, 3, inner="sticky")
    with pytest.raises(ValueError, match="face 7 does not exist"):
        robot.set_polarity(1, 7)
    with pytest.raises(ValueError, match="jet 9 does not exist"):
        nb.JetController({9: 0.1})
    with pytest.raises(ValueError, match="thrust must be a finite number"):
        C.thrust(0, 0, float("nan"))
    bad = robot.with_controller(nb.ScheduleController([C.release(1.0, 5, 0)]))
    with pytest.raises(ValueError, match=r"schedule command 0 \(t = 1 s\): module 5 does not exist"):
        nb.simulate(bad, SETTINGS, 1.0)
    with pytest.raises(ValueError, match="Settings.dock_angle"):
        nb.Settings(dock_angle=4.0)
    with pytest.raises(ValueError, match=r"module 0: ballast \* mass \* g = 1e\+12 N m must be at most 1e\+09"):
        nb.simulate(robot, SETTINGS.replace(ballast=1e3, module_mass=1e3, g=1e6), 1.0)


def test_polarity_and_schedules_round_trip_through_json_and_files(tmp_path):
    robot = facing_pair()
    robot.set_polarity(0, 2, "repel", "neutral")
    robot = robot.with_controller(nb.ScheduleController(forward() + [C.release(3, 0, 0)], base=None))
    again = nb.Robot.from_json(robot.to_json())
    assert again == robot and again.polarity == {(0, 2): (-1, 0)}
    assert "polarity" not in nb.structures.snake(2).to_dict()  # robots without magnets keep their JSON
    traj = nb.simulate(robot, SETTINGS, 5.0, 0.5)
    back = nb.Trajectory.load(traj.save(tmp_path / "t.npz"))
    assert back.events == traj.events and (back.polarity == traj.polarity).all()
    assert back.polarity[0, 0, 4:6].tolist() == [-1, 0]


def test_trajectories_saved_before_jets_and_magnets_still_load(tmp_path):
    traj = nb.simulate(nb.structures.snake(2), nb.Settings(), 1.0, 0.5)
    path = traj.save(tmp_path / "new.npz")
    with np.load(path) as z:  # a file of the earlier format: no thrust, no polarity, events without faces
        old = {k: z[k] for k in z.files if k not in ("thrust", "polarity")}
    np.savez(tmp_path / "old.npz", **old)
    back = nb.Trajectory.load(tmp_path / "old.npz")
    assert back.thrust.shape == (3, 2, 8) and not back.thrust.any()
    assert back.polarity.shape == (3, 2, 12) and (back.polarity == 1).all()
    assert np.array_equal(back.positions, traj.positions)
