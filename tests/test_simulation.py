"""Episodes from Python: the snake swims, results are deterministic, failures are data."""

import numpy as np
import pytest

import neubot as nb


def body_axis(robot):
    a = np.subtract(robot.modules[-1].position, robot.modules[0].position)
    return a / np.linalg.norm(a)


def test_sine_snake_swims_along_its_body():
    # Show (issue 2): speeds for more parameter choices are printed by examples/sine_snake.py.
    robot = nb.structures.snake(6)
    traj = nb.simulate(robot.with_controller(nb.SineController()), duration=30.0)
    print(f"sine snake: {traj.speed_m_per_min:.2f} m/min, displacement {np.round(traj.displacement, 3)} m")
    assert traj.ok and not traj.events
    assert traj.speed_m_per_min > 2.0
    d = traj.displacement
    assert d @ body_axis(robot) / np.linalg.norm(d) > 0.85  # along its own axis, within 32 degrees (28 now)
    held = nb.simulate(robot, duration=30.0)  # without a controller nothing moves
    assert held.speed_m_per_min < 1e-6


def test_trajectory_arrays():
    robot = nb.structures.snake(4).with_controller(nb.SineController())
    traj = nb.simulate(robot, duration=5.0, sample_every=0.5)
    assert traj.t.shape == (11,) and np.allclose(traj.t, np.arange(11) * 0.5, atol=0.004)
    assert traj.com.shape == (11, 3) and traj.positions.shape == (11, 4, 3)
    assert traj.quaternions.shape == (11, 4, 4) and traj.joint_angles.shape == (11, 3)
    assert traj.sensors["depth"].shape == (11, 4)
    assert np.allclose(np.linalg.norm(traj.quaternions, axis=2), 1.0)
    s = nb.Settings()
    assert np.allclose(traj.com, traj.positions.mean(axis=1))  # equal masses
    assert np.allclose(traj.sensors["depth"], s.surface_z - traj.positions[:, :, 2])
    amp = nb.SineController().amplitude
    assert np.max(np.abs(traj.setpoints)) <= amp + 1e-12 and np.max(np.abs(traj.setpoints)) > 0.5 * amp


def test_same_inputs_give_identical_results_also_on_threads():
    # Show (issue 2): bit-identical trajectories, alone and through simulate_many with 2 threads.
    robots = [nb.structures.snake(6).with_controller(nb.SineController(amplitude=a)) for a in (0.5, 0.75, 1.0)]
    alone = [nb.simulate(r, duration=10.0) for r in robots]
    again = nb.simulate(robots[2], duration=10.0)
    assert np.array_equal(alone[2].positions, again.positions)
    many = nb.simulate_many(robots * 2, duration=10.0, threads=2)
    for a, b in zip(alone * 2, many):
        for name in ("t", "com", "positions", "quaternions", "joint_angles", "setpoints"):
            assert np.array_equal(getattr(a, name), getattr(b, name), equal_nan=True), name
    assert not np.array_equal(many[0].positions, many[1].positions)


def test_unstable_and_nan_are_statuses_not_crashes():
    r = nb.Robot()
    r.add_module(external_force=(1e9, 0, 0))
    assert nb.simulate(r, duration=5.0).status in ("unstable", "nan")
    spin = nb.Robot()
    spin.add_module(external_torque=(0, 0, 5.0))  # spins up past the guard's 30 rad/s
    traj = nb.simulate(spin, duration=30.0)
    assert traj.status == "unstable" and traj.events[-1].kind == "unstable"
    assert traj.t[-1] < 30.0
    bad = nb.structures.snake(3).with_controller(nb.SineController(amplitude=float("nan")))
    assert nb.simulate(bad, duration=2.0).status == "nan"
    # An episode that ends while settling leaves its scored part empty: its speeds are 0, not an IndexError.
    task = nb.Task(duration=5.0, settle=10.0)
    scored = task.scored(task.simulate(spin))
    assert scored.status == "unstable" and len(scored.t) == 0
    assert scored.speeds() == dict.fromkeys(scored.speeds(), 0.0) and len(scored.speeds()) == 4


def test_joint_break_is_an_event():
    r = nb.Robot()
    r.add_module(external_force=(-20, 0, 0))
    r.grow(0, 0, external_force=(20, 0, 0))
    traj = nb.simulate(r, settings=nb.Settings(seabed=False), duration=2.0)
    assert traj.ok
    assert [e.kind for e in traj.events] == ["joint_broken"] and traj.events[0].joint == 0
    assert np.isnan(traj.joint_angles[-1, 0])
    apart = np.linalg.norm(traj.positions[-1, 1] - traj.positions[-1, 0])
    assert apart > 0.2


def test_bad_input_raises_clearly():
    with pytest.raises(ValueError, match=r"module 0: mass must be None or in \[1e-06, 1e\+09\] kg"):
        nb.Robot().add_module(mass=-1)
    with pytest.raises(ValueError, match="position must be 3 finite numbers"):
        nb.Robot().add_module(position=(0, float("nan"), 0))
    low = nb.Robot()
    low.add_module(position=(0, 0, -5))
    with pytest.raises(ValueError, match="module 0 starts below the seabed"):
        nb.simulate(low, duration=1.0)
    with pytest.raises(ValueError, match="the robot has no module"):
        nb.simulate(nb.Robot(), duration=1.0)
    with pytest.raises(ValueError, match="duration"):
        nb.simulate(nb.structures.snake(2), duration=-1)
    with pytest.raises(ValueError, match="robot 1: "):
        nb.simulate_many([nb.structures.snake(2), low], duration=1.0)


def test_obj_mesh_shape(tmp_path):
    # A unit cube as a trimesh, in units of the side: the pushed module behaves as with the boxes.
    obj = tmp_path / "cube.obj"
    v = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
    faces = [(1, 3, 4, 2), (5, 6, 8, 7), (1, 2, 6, 5), (3, 7, 8, 4), (1, 5, 7, 3), (2, 4, 8, 6)]
    obj.write_text(
        "".join(f"v {x} {y} {z}\n" for x, y, z in v) + "".join(f"f {a} {b} {c} {d}\n" for a, b, c, d in faces)
    )
    r = nb.Robot()
    r.add_module(position=(0, 0, -0.9))  # resting a little above the seabed, heavier: it lands
    r.modules[0].mass = 1.5
    traj = nb.simulate(r, settings=nb.Settings(shape=str(obj)), duration=3.0)
    assert traj.ok
    assert traj.positions[-1, 0, 2] == pytest.approx(-1.0 + 0.05, abs=0.01)  # on the seabed
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nf 1 2 3\n")
    with pytest.raises(ValueError, match=r"bad\.obj:2: face index 2 out of range"):
        nb.simulate(r, settings=nb.Settings(shape=str(bad)), duration=1.0)


def test_a_task_runs_settle_plus_duration_and_scores_the_part_after_settle():
    """nb.Task holds the episode conditions (issue 18); its episode is simulate()'s, bit for bit."""
    robot = nb.structures.snake(4).with_controller(nb.SineController())
    settings = nb.Settings(seabed=False)
    light = nb.Light((1, 0, 0))
    task = nb.Task.of(lights=[light], settings=settings, duration=2.0, settle=1.0, sample_every=0.5)
    traj = task.simulate(robot)
    by_hand = nb.simulate(robot, settings, duration=3.0, sample_every=0.5, lights=[light])
    assert np.array_equal(traj.positions, by_hand.positions) and traj.lights == (light,)
    assert np.array_equal(task.simulate(robot, sample_every=0.25).t, nb.simulate(robot, settings, 3.0, 0.25).t)
    scored = task.scored(traj)
    kept = traj.t >= 1.0 - 1e-9  # the samples from 1 s on (the one at step 133, 0.9975 s, is settling)
    assert 0 < kept.sum() < len(traj.t) and np.array_equal(scored.com, traj.com[kept])
    outcome = task.evaluate(robot, nb.fitness.generic)
    assert outcome == nb.Outcome(nb.fitness.generic(scored), "ok", modules=4, **scored.speeds())
    assert outcome.speed == scored.speed_m_per_min and not outcome.broken
    assert task.evaluate(robot, lambda t: t.t[0]).fitness == scored.t[0]  # the fitness sees the scored part
    for name, bad in (("duration", -1.0), ("settle", float("nan")), ("sample_every", 0.0)):
        with pytest.raises(ValueError, match=f"Task.{name} must be a finite number"):
            task.replace(**{name: bad})
    with pytest.raises(TypeError, match="Task.settings must be a neubot.Settings"):
        nb.Task(settings={"dt": 0.01})
    with pytest.raises(TypeError, match="not a real number"):
        task.evaluate(robot, lambda t: "fast")


def test_an_outcome_fixed_by_a_break_ends_the_episode_there():
    # Issue 21, item 4: under the "fail" policy a broken joint fixes the robot's score, so its episode
    # ends at the break (status "broken"); "pieces" runs on; an episode without a break is bit-identical.
    pulled = nb.structures.snake(2)
    pulled.modules[0].external_force = (-30.0, 0.0, 0.0)
    pulled.modules[1].external_force = (30.0, 0.0, 0.0)
    fail = nb.Task(duration=5.0, sample_every=0.1, broken="fail")
    ended = nb.simulate(pulled, duration=5.0, sample_every=0.1, end_when_broken=True)
    assert ended.status == "broken" and [e.kind for e in ended.events] == ["joint_broken", "broken"]
    assert ended.t[-1] < 0.2 and not ended.ok
    outcome = fail.evaluate(pulled, nb.fitness.generic)
    assert (outcome.status, outcome.fitness, outcome.broken) == ("broken", -np.inf, True)
    pieces = fail.replace(broken="pieces").evaluate(pulled, nb.fitness.generic)
    assert pieces.status == "ok" and pieces.broken and np.isfinite(pieces.fitness)
    swimmer = nb.structures.snake(4).with_controller(nb.SineController())
    a = nb.simulate(swimmer, duration=5.0, end_when_broken=True)
    b = nb.simulate(swimmer, duration=5.0)
    assert a.status == "ok" and np.array_equal(a.positions, b.positions) and np.array_equal(a.com, b.com)


def test_joints_hold_until_joint_break_after():
    # issue 17: joint_strength.py measures the loads of the swimming apart from the gait's start-up
    pulled = nb.structures.snake(2)
    pulled.modules[0].external_force = (-30.0, 0.0, 0.0)
    pulled.modules[1].external_force = (30.0, 0.0, 0.0)
    at_once = nb.simulate(pulled, duration=2.0, sample_every=0.1)
    later = nb.simulate(pulled, settings=nb.Settings(joint_break_after=1.0), duration=2.0, sample_every=0.1)
    (first,), (second,) = ([e.t for e in t.events if e.kind == "joint_broken"] for t in (at_once, later))
    assert first < 0.1 and 1.0 <= second < 1.01
    i = int(np.searchsorted(at_once.t, 0.5))  # held until 1 s, where the first had already broken
    assert (
        np.linalg.norm(later.positions[i, 0] - later.positions[i, 1])
        < 0.2
        < np.linalg.norm(at_once.positions[i, 0] - at_once.positions[i, 1])
    )


def test_a_wall_clock_budget_ends_an_episode_with_its_own_status():
    # Issue 21, item 2: a budget per episode, for searches that may meet robots too costly to simulate
    import time

    snake = nb.structures.snake(6).with_controller(nb.SineController())
    t0 = time.perf_counter()
    traj = nb.simulate(snake, duration=100_000.0, sample_every=10.0, max_seconds=0.3)
    assert time.perf_counter() - t0 < 3.0 and traj.status == "over_budget" and not traj.ok
    task = nb.Task(duration=100_000.0, sample_every=10.0, max_seconds=0.3)
    outcome = task.evaluate(snake, nb.fitness.generic)
    assert (outcome.status, outcome.fitness) == ("over_budget", -np.inf)
    assert nb.Task.from_dict(task.to_dict()) == task
    assert "max_seconds" not in nb.Task().to_dict()  # the tasks of earlier stores keep their JSON
    with pytest.raises(ValueError, match="Task.max_seconds must be None or a finite number > 0"):
        nb.Task(max_seconds=0)


def test_a_joint_breaks_on_its_whole_force_or_only_on_the_part_pulling_its_modules_apart():
    """Settings.joint_break: two modules pulled apart break their joint under both readings; pressed
    together with the same force, only under "total" (ch. 6.4 speaks of a force that separates them)."""
    broke = {}
    for sign, what in ((1, "apart"), (-1, "together")):
        robot = nb.Robot()
        a = robot.add_module(external_force=(-sign * 20.0, 0, 0))
        b = robot.add_module(position=(0.1, 0, 0), external_force=(sign * 20.0, 0, 0))
        robot.attach(a, robot.face_towards(a, (1, 0, 0)), b, robot.face_towards(b, (-1, 0, 0)))
        for reading in ("total", "separating"):
            traj = nb.simulate(robot, nb.Settings(joint_break=reading, seabed=False), duration=0.5)
            broke[what, reading] = [e.kind for e in traj.events] == ["joint_broken"]
    assert nb.Settings().joint_break == "total"
    assert broke == {
        ("apart", "total"): True,
        ("apart", "separating"): True,
        ("together", "total"): True,
        ("together", "separating"): False,
    }
