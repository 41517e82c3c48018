"""Face sensors (light, proximity), lights and obstacles: readings against the formulas at known poses."""

import math
from dataclasses import replace

import numpy as np
import pytest

import neubot as nb

S = nb.Settings()


def one_module(orientation=(1, 0, 0, 0), position=(0, 0, 0)):
    r = nb.Robot()
    r.add_module(position=position, orientation=orientation)
    return r


def first(traj, name):
    return float(traj.sensors[name][0])


def test_a_face_facing_a_light_reads_intensity_over_distance_squared():
    r = one_module()
    r.add_sensor(0, 0, "light")
    for d, i in ((0.5, 1.0), (2.0, 3.0), (4.0, 0.25)):
        traj = nb.simulate(r, S, duration=0.0, lights=[nb.Light((0.05 + d, 0, 0), intensity=i)])
        assert first(traj, "light_m0_f0") == pytest.approx(i / d**2, rel=1e-12)


def test_cosine_of_the_angle_zero_from_behind_and_lights_add():
    r = one_module()
    for face in range(6):
        r.add_sensor(0, face, "light")
    d, angle = 1.5, 0.6  # the light off face 2's normal (+y) by `angle`, towards +x
    centre = np.array([0, 0.05, 0])
    light = centre + d * np.array([math.sin(angle), math.cos(angle), 0])
    traj = nb.simulate(r, S, duration=0.0, lights=[nb.Light(light)])
    assert first(traj, "light_m0_f2") == pytest.approx(math.cos(angle) / d**2, rel=1e-12)
    assert first(traj, "light_m0_f3") == 0.0  # behind
    assert first(traj, "light_m0_f4") == 0.0 and first(traj, "light_m0_f5") == 0.0  # in the face's plane or behind
    two = nb.simulate(r, S, duration=0.0, lights=[nb.Light(light), nb.Light(light, intensity=2.0)])
    assert first(two, "light_m0_f2") == pytest.approx(3 * first(traj, "light_m0_f2"), rel=1e-12)


def test_the_reading_follows_the_module_pose():
    # Turned by 90 degrees about z, face 0 (+x in the module frame) looks along +y in the world.
    q = (math.cos(math.pi / 4), 0, 0, math.sin(math.pi / 4))
    r = one_module(orientation=q, position=(1, 2, 0))
    r.add_sensor(0, 0, "light")
    traj = nb.simulate(r, S, duration=0.0, lights=[nb.Light((1, 2.05 + 2.0, 0))])
    assert first(traj, "light_m0_f0") == pytest.approx(0.25, rel=1e-9)


def test_occlusion_by_another_module_and_by_an_obstacle():
    r = nb.Robot()
    r.add_module(position=(0, 0, 0))
    r.add_module(position=(0.5, 0, 0))  # free, between the sensor and the light
    r.add_sensor(0, 0, "light", occlusion=True)
    r.add_sensor(0, 2, "light", occlusion=True)
    lights = [nb.Light((2.05, 0, 0)), nb.Light((0, 2.05, 0))]
    traj = nb.simulate(r, S, duration=0.0, lights=lights)
    assert first(traj, "light_m0_f0") == 0.0  # the module hides the first light; the second is in its plane
    assert first(traj, "light_m0_f2") == pytest.approx(0.25, rel=1e-12)  # the second light is in full view
    blocked = nb.simulate(r, S, duration=0.0, lights=lights, obstacles=[nb.Obstacle((0, 1, 0), (0.3, 0.1, 0.3))])
    assert first(blocked, "light_m0_f2") == 0.0
    r.sensors[0].occlusion = False  # without the ray test the module does not hide it
    assert first(nb.simulate(r, S, duration=0.0, lights=lights), "light_m0_f0") == pytest.approx(0.25, rel=1e-12)


def test_proximity_sees_modules_obstacles_and_the_seabed_within_its_range():
    r = nb.Robot()
    r.add_module(position=(0, 0, 0))
    r.add_module(position=(0, 0.6, 0))
    r.add_sensor(0, 0, "proximity", range=2.0)  # +x: the obstacle
    r.add_sensor(0, 2, "proximity", range=2.0)  # +y: module 1's face at 0.55
    r.add_sensor(0, 5, "proximity", range=2.0)  # -z: the seabed
    r.add_sensor(0, 1, "proximity", range=0.5)  # -x: nothing within range
    traj = nb.simulate(r, S, duration=0.0, obstacles=[nb.Obstacle((1.0, 0, 0), (0.2, 1, 1))])
    assert first(traj, "proximity_m0_f0") == pytest.approx(0.85, abs=1e-9)
    assert first(traj, "proximity_m0_f2") == pytest.approx(0.5, abs=1e-9)
    assert first(traj, "proximity_m0_f5") == pytest.approx(-0.05 - S.seabed_z, abs=1e-9)
    assert first(traj, "proximity_m0_f1") == 0.5


def test_a_moving_light_is_interpolated_along_its_path():
    light = nb.Light(path=[(0, 1.05, 0, 0), (2, 3.05, 0, 0)])
    assert np.allclose(light.at([0, 1, 5]), [(1.05, 0, 0), (2.05, 0, 0), (3.05, 0, 0)])
    r = one_module()
    r.add_sensor(0, 0, "light")
    traj = nb.simulate(r, S, duration=3.0, sample_every=0.75, lights=[light])
    d = 1.0 + np.clip(traj.t, 0, 2)
    assert np.allclose(traj.sensors["light_m0_f0"], 1 / d**2, rtol=1e-4)


def test_obstacles_stop_modules():
    r = one_module()
    r.modules[0].velocity = (1.0, 0, 0)  # water drag stops it near x = 0.35 after a second
    wall = nb.Obstacle((0.35, 0, 0), (0.2, 1, 1))  # its face at x = 0.25: the module's centre stops at 0.2
    x_free = nb.simulate(r, S, duration=1.0).positions[-1, 0, 0]
    x_wall = nb.simulate(r, S, duration=1.0, obstacles=[wall]).positions[-1, 0, 0]
    assert x_free > 0.3 and x_wall < 0.21


def test_sensors_change_no_motion_and_go_to_json():
    snake = nb.structures.snake(4).with_controller(nb.SineController())
    seeing = snake.copy()
    seeing.add_sensor(0, 1, "light")
    seeing.add_sensor(3, 2, "proximity", range=0.3)
    a = nb.simulate(snake, S, duration=2.0)
    b = nb.simulate(seeing, S, duration=2.0, lights=[nb.Light((-1, 0, 0))])
    assert np.array_equal(a.positions, b.positions)
    assert nb.Robot.from_json(seeing.to_json()) == seeing
    assert "sensors" not in snake.to_dict()


def test_the_thesis_structure_format_refuses_sensors(tmp_path):
    r = one_module()
    r.add_sensor(0, 0, "light")
    with pytest.raises(ValueError, match="no sensors; save the robot as .json"):
        r.save(tmp_path / "robot.txt")
    assert nb.Robot.load(r.save(tmp_path / "robot.json")) == r


def test_trajectories_keep_sensors_lights_and_obstacles(tmp_path):
    r = one_module()
    r.add_sensor(0, 0, "light")
    lights, obstacles = [nb.Light.circle((0, 0, 0), 1.0, 10.0, 5.0)], [nb.Obstacle((0, -2, 0), (1, 1, 1))]
    traj = nb.simulate(r, S, duration=1.0, lights=lights, obstacles=obstacles)
    back = nb.Trajectory.load(traj.save(tmp_path / "t.npz"))
    assert back.lights == traj.lights and back.obstacles == traj.obstacles
    assert np.array_equal(back.sensors["light_m0_f0"], traj.sensors["light_m0_f0"])


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda r: r.add_sensor(0, 7, "light"), "module 0: face 7 does not exist"),
        (lambda r: r.add_sensor(3, 0, "light"), "module 3 does not exist"),
        (lambda r: r.add_sensor(0, 0, "sonar"), r"module 0, face 0\): kind must be"),
        (lambda r: r.add_sensor(0, 0, "proximity", range=-1), r"module 0, face 0\): range must be"),
        (lambda r: r.add_sensor(0, 2, "light"), "module 0, face 2.*holds module 1"),
    ],
)
def test_bad_sensors_name_module_and_face(call, message):
    r = nb.Robot()
    r.add_module()
    r.grow(0, 2)
    with pytest.raises(ValueError, match=message):
        call(r)


def test_bad_lights_and_obstacles_are_refused():
    with pytest.raises(ValueError, match="either a position or a path"):
        nb.Light()
    with pytest.raises(ValueError, match="increasing"):
        nb.Light(path=[(1, 0, 0, 0), (1, 1, 0, 0)])
    with pytest.raises(ValueError, match="intensity"):
        nb.Light((0, 0, 0), intensity=-1)
    with pytest.raises(ValueError, match="size"):
        nb.Obstacle((0, 0, 0), (0, 1, 1))
    with pytest.raises(TypeError, match=r"lights\[0\]"):
        nb.simulate(one_module(), S, duration=0.0, lights=[(0, 0, 0)])


def test_the_cpp_bounds_refuse_what_python_was_not_asked(tmp_path):
    from neubot import _core
    from neubot.sim.simulation import episode_spec

    r = one_module()
    r.add_sensor(0, 0, "light")
    spec = episode_spec(r, S, 0.0)
    bad = _core.LightSpec()
    bad.times, bad.points = [0.0, 1.0], [(0, 0, 0)]
    spec.lights = [bad]
    with pytest.raises(ValueError, match="light 0: the path needs one time per point"):
        _core.run_episode(spec)
    sensor = _core.SensorSpec()
    sensor.module, sensor.face = 4, 1
    spec.lights, spec.robot.sensors = [], [sensor]
    with pytest.raises(ValueError, match=r"sensor 0 \(module 4, face 1\): no such module"):
        _core.run_episode(spec)


def test_simulate_many_takes_lights_per_robot_and_matches_simulate():
    g = nb.CpgRobotGenome(nb.structures.snake(3).copy())
    robot = g.decode(g.random(np.random.default_rng(0)))
    robot.add_sensor(0, 0, "light", occlusion=True)
    robot.add_sensor(2, 2, "proximity")
    lights = [[nb.Light((1, 0, 0))], [nb.Light((-1, 0, 0)), nb.Light((0, 1, 0))]]
    wall = [nb.Obstacle((0, -0.5, 0), (1, 0.1, 1))]
    many = nb.simulate_many([robot, robot], S, duration=2.0, threads=2, lights=lights, obstacles=wall)
    for traj, light in zip(many, lights):
        alone = nb.simulate(robot, S, duration=2.0, lights=light, obstacles=wall)
        assert all(np.array_equal(alone.sensors[k], traj.sensors[k]) for k in alone.sensors)
        assert traj.lights == tuple(light)
    with pytest.raises(ValueError, match="one per robot"):
        nb.simulate_many([robot, robot], S, duration=1.0, lights=[[nb.Light((1, 0, 0))]])


def test_a_scene_records_the_sensors_of_its_robots():
    a, b = one_module(), one_module(position=(0, 2, 0))
    b.add_sensor(0, 3, "light")  # -y: towards the light below it
    scene = nb.Scene([a, b])
    traj = nb.simulate(scene, S, duration=0.0, lights=[nb.Light((0, 2 - 0.05 - 1.0, 0))])
    assert traj.sensors["light_m1_f3"][0] == pytest.approx(1.0, rel=1e-12)  # the scene's module 1


def feedback_snake():
    seeing = nb.structures.snake(3)
    seeing.add_sensor(0, 0, "light")
    seeing.add_sensor(2, 1, "light")
    g = nb.CpgRobotGenome(seeing, feedback=True)
    robot = g.decode(g.random(np.random.default_rng(0)))
    return robot.with_controller(replace(robot.controller, drive=(1.0, 1.0)))  # inside the clip: gains count


def test_a_robot_with_feedback_steers_in_a_scene_as_it_does_alone():
    robot, lone = feedback_snake(), one_module(position=(0, 5, 0))  # the lone module far away, holding
    light = [nb.Light((1.0, 0.3, 0))]
    alone = nb.simulate(robot, S, duration=3.0, lights=light)
    scene = nb.simulate(nb.Scene([lone, robot]), S, duration=3.0, lights=light)
    assert sorted(scene.sensors) == ["depth", "light_m1_f0", "light_m3_f1"]  # the snake's, renumbered
    assert np.array_equal(scene.positions[:, 1:], alone.positions)  # bit for bit: it reads its own sensors
    blind = robot.with_controller(replace(robot.controller, feedback=(0.0,) * 4))
    assert not np.array_equal(
        nb.simulate(nb.Scene([lone, blind]), S, duration=3.0, lights=light).positions, scene.positions
    )  # and the readings matter
    # As the base of a schedule too (a command that changes nothing in the run).
    scheduled = robot.with_controller(nb.ScheduleController((nb.Command.drive(9.0, 1.0),), robot.controller))
    assert np.array_equal(nb.simulate(scheduled, S, duration=3.0, lights=light).positions, alone.positions)


def test_a_scene_holds_its_own_lights_and_obstacles():
    robot, light, wall = feedback_snake(), nb.Light((1.0, 0.3, 0)), nb.Obstacle((0, -0.6, 0), (1, 0.1, 1))
    held = nb.Scene([robot], lights=[light], obstacles=[wall])
    given = nb.simulate(nb.Scene([robot]), S, duration=2.0, lights=[light], obstacles=[wall])
    traj = nb.simulate(held, S, duration=2.0)
    assert np.array_equal(traj.positions, given.positions) and traj.lights == (light,)
    assert traj.obstacles == (wall,) and "1 lights, 1 obstacles" in repr(held)
    second = nb.Light((-1.0, 0, 0))
    both = nb.simulate_many([held], S, duration=2.0, lights=[second])[0]  # added after the scene's own
    assert both.lights == (light, second)
    task = nb.Task.of(lights=[second], settings=S, duration=2.0)  # a task runs a scene as simulate() does
    assert np.array_equal(task.simulate(held).positions, both.positions)
    outcome = task.evaluate(held, nb.fitness.generic)
    assert outcome.modules == robot.n_modules and outcome.speed == both.speed_m_per_min
    with pytest.raises(TypeError, match=r"lights\[0\] must be a neubot.Light"):
        nb.Scene([robot], lights=[(1, 0, 0)])


def test_a_scene_part_whose_gains_do_not_fit_its_own_sensors_is_refused():
    robot = feedback_snake()
    two_gains = robot.with_controller(replace(robot.controller, feedback=(0.5, 0.5)))
    with pytest.raises(ValueError, match="scene part 1: controller feedback: 2 gains for 2 drive levels x 2 sensors"):
        nb.simulate(nb.Scene([one_module(position=(0, 5, 0)), two_gains]), S, duration=1.0)
