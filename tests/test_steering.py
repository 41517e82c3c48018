"""Sensory feedback into the CPG, its genes, and the steering fitness functions."""

import numpy as np
import pytest

import neubot as nb
from neubot import fitness

S = nb.Settings()


def still_module():
    r = nb.Robot()
    r.add_module()
    return r


def test_reach_and_follow_light_read_the_distance_to_the_light():
    light = nb.Light((3.0, 4.0, 0.0))
    traj = nb.simulate(still_module(), S, duration=2.0, lights=[light])
    assert np.allclose(fitness.light_distance(traj), 5.0)
    assert fitness.reach_light(traj) == pytest.approx(1 / 6)
    moving = nb.Light(path=[(0, 1, 0, 0), (2, 3, 0, 0)])  # 1 + t m away
    traj = nb.simulate(still_module(), S, duration=2.0, lights=[moving])
    d = 1 + np.clip(traj.t, 0, 2)  # samples at the steps nearest 0, 1, 2 s
    assert fitness.follow_light(traj) == pytest.approx(1 / (1 + np.mean(d)), rel=1e-12)
    assert fitness.reach_light(traj) == pytest.approx(1 / 4, rel=1e-12)
    assert fitness.closest_to_light(traj) == pytest.approx(1 / 2, rel=1e-12)  # at t = 0


def test_obstacle_course_counts_the_samples_near_a_box():
    r = still_module()
    r.modules[0].velocity = (1.0, 0, 0)  # drifts 0.35 m along x, under a box from x = 0.2
    light = nb.Light((1.0, 0, 0))
    far = nb.simulate(
        r, S, duration=1.0, sample_every=0.1, lights=[light], obstacles=[nb.Obstacle((0, 2, 0), (1, 1, 1))]
    )
    assert fitness.obstacle_course(far) == pytest.approx(fitness.reach_light(far))
    near = nb.simulate(
        r, S, duration=1.0, sample_every=0.1, lights=[light], obstacles=[nb.Obstacle((0.3, 0.06 + 0.5, 0), (0.2, 1, 1))]
    )
    clear = fitness.clearance(near)
    assert clear[0] > 0.02 > clear[-1]
    assert 0 < fitness.obstacle_course(near) < fitness.reach_light(near)
    clear = float(np.mean(clear > 0.02))
    assert fitness.obstacle_course(near, power=3) == pytest.approx(fitness.reach_light(near) * clear**3)
    for bad in (0, -1, float("nan"), "x"):
        with pytest.raises(ValueError, match="power must be a finite number > 0"):
            fitness.obstacle_course(near, power=bad)


def test_steering_functions_need_a_light_and_score_failures_0():
    traj = nb.simulate(still_module(), S, duration=1.0)
    with pytest.raises(ValueError, match="no light"):
        fitness.reach_light(traj)
    from dataclasses import replace

    assert fitness.follow_light(replace(traj, status="nan", lights=(nb.Light((1, 0, 0)),))) == 0.0


def seeing_snake():
    r = nb.structures.snake(4)
    r.add_sensor(0, 0, "light")
    r.add_sensor(0, 1, "light")
    return r


def test_the_genome_without_feedback_is_the_thesis_one():
    plain = nb.CpgRobotGenome(nb.structures.snake(4))
    seeing = nb.CpgRobotGenome(seeing_snake())
    genes = plain.random(np.random.default_rng(3))
    assert len(plain) == len(seeing) == 2 + 9 * 3
    assert plain.decode(genes).controller == seeing.decode(genes).controller
    assert "feedback" not in plain.decode(genes).controller.to_dict()


def test_feedback_genes_decode_to_gains_and_steer_the_drive():
    g = nb.CpgRobotGenome(seeing_snake(), feedback=True, max_gain=0.5)
    assert len(g) == 2 + 9 * 3 + 2 * 2
    genes = g.random(np.random.default_rng(1))
    genes[-4:] = [0.5, -0.5, -0.5, 0.5]  # BS_l follows the +x light, BS_r the -x one
    c = g.decode(genes).controller
    assert c.feedback == (0.5, -0.5, -0.5, 0.5) and c.feedback_normalise
    assert nb.Robot.from_json(g.decode(genes).to_json()).controller == c
    left = nb.simulate(g.decode(genes), S, duration=3.0, lights=[nb.Light((2, 0, 0))])
    right = nb.simulate(g.decode(genes), S, duration=3.0, lights=[nb.Light((-2, 0, 0))])
    # The light on one side or the other gives the oscillators different drives: different rhythms.
    assert not np.allclose(left.neural, right.neural)
    off = g.decode(np.concatenate([genes[:-4], np.zeros(4)]))
    a = nb.simulate(off, S, duration=3.0, lights=[nb.Light((2, 0, 0))])
    b = nb.simulate(off, S, duration=3.0, lights=[nb.Light((-2, 0, 0))])
    assert np.array_equal(a.neural, b.neural)  # zero gains: blind


def test_a_task_of_several_trials_averages_the_fitness_over_them():
    g = nb.CpgRobotGenome(seeing_snake(), feedback=True)
    lights = (nb.Trial((nb.Light((2, 0, 0)),)), nb.Trial((nb.Light((-2, 0, 0)),)))
    task = nb.Task(duration=2.0, trials=lights, broken="unbreakable")  # a random gait would break joints
    robot = g.decode(g.random(np.random.default_rng(2)))
    each = [fitness.reach_light(task.simulate(robot, trial=k)) for k in range(2)]
    outcome = task.evaluate(robot, fitness.reach_light)
    assert isinstance(outcome, nb.Outcome) and outcome.status == "ok" and outcome.modules == 4
    assert outcome.fitness == pytest.approx(np.mean(each))


def test_lights_and_obstacles_of_the_wrong_type_are_refused_when_the_task_is_built():
    light = nb.Light((1, 0, 0))
    for make, message in (
        (
            lambda: nb.Task(trials=(nb.Trial((light,)), nb.Trial(("x",)))),
            r"Trial lights\[0\] must be a neubot.Light, got str",
        ),
        (lambda: nb.Task(trials=(nb.Trial((light,)), 5)), r"Task.trials\[1\] must be a neubot.Trial, got int"),
        (lambda: nb.Task.of(lights=light), "Trial lights must be a list of neubot.Light, got Light"),
        (lambda: nb.Trial(light), "Trial lights must be a list of neubot.Light, got Light"),
        (lambda: nb.Task.of(obstacles=[light]), r"Trial obstacles\[0\] must be a neubot.Obstacle, got Light"),
        (lambda: nb.Trial(((1, 0, 0),)), r"Trial lights\[0\] must be a neubot.Light"),
    ):
        with pytest.raises(TypeError, match=message):
            make()
    for old in ("lights", "obstacles", "light_trials", "trials", "duration"):  # episode conditions: the task's
        with pytest.raises(TypeError, match=old):
            nb.CpgRobotGenome(nb.structures.snake(3), **{old: [light]})
        with pytest.raises(TypeError, match=old):
            nb.TreeGenome(**{old: [light]})


def test_trials_give_each_episode_its_own_lights_and_obstacles():
    ahead, behind = nb.Light((2, 0, 0)), nb.Light((-2, 0, 0))
    wall = nb.Obstacle((0.6, 0, 0), (0.1, 1.0, 1.0))
    pairs = [([ahead], [wall]), ([behind], [])]
    task = nb.Task(duration=2.0, trials=tuple(nb.Trial(l, o) for l, o in pairs), broken="unbreakable")
    g = nb.CpgRobotGenome(seeing_snake(), feedback=True)
    robot = g.decode(g.random(np.random.default_rng(2)))
    first, second = task.simulate(robot, trial=0), task.simulate(robot, trial=1)
    assert first.obstacles == (wall,) and first.lights == (ahead,)
    assert second.obstacles == () and second.lights == (behind,)
    alone = nb.simulate(robot, task.physics, duration=2.0, lights=[ahead], obstacles=[wall])
    assert np.array_equal(first.com, alone.com)  # the same episode as simulated by hand
    each = [fitness.obstacle_course(t) for t in (first, second)]
    assert task.evaluate(robot, fitness.obstacle_course).fitness == pytest.approx(np.mean(each))
    shared = nb.Task(duration=2.0, trials=(nb.Trial((ahead,)), nb.Trial((behind,))))  # lights only
    assert shared.trials[1].obstacles == () and shared.simulate(robot, trial=1).obstacles == ()
    one = nb.Task.of(lights=[ahead], obstacles=[wall], duration=2.0, broken="unbreakable")
    assert one.trials == (nb.Trial((ahead,), (wall,)),) and np.array_equal(one.simulate(robot).com, alone.com)
    with pytest.raises(TypeError, match="multiple values for keyword argument 'trials'"):
        nb.Task.of(lights=[ahead], trials=task.trials)  # one trial or a list of them, not both
    for bad, error, message in (
        ([([ahead], [wall])], TypeError, r"Task.trials\[0\] must be a neubot.Trial, got tuple"),
        (5, TypeError, "Task.trials must be a list of neubot.Trial, got int"),
        ([], ValueError, "at least one"),
    ):
        with pytest.raises(error, match=message):
            nb.Task(trials=bad)


def test_feedback_that_does_not_fit_the_sensors_is_refused():
    c = nb.CpgRobotGenome(seeing_snake(), feedback=True).decode(np.zeros(2 + 27 + 4)).controller
    blind = nb.structures.snake(4).with_controller(c)
    with pytest.raises(ValueError, match="feedback: 4 gains for 2 drive levels x 0 sensors"):
        nb.simulate(blind, S, duration=1.0)
    with pytest.raises(ValueError, match="needs a robot with sensors"):
        nb.CpgRobotGenome(nb.structures.snake(4), feedback=True)


def test_a_genome_and_its_task_round_trip_and_evaluate_the_same():
    """Stores keep genome and task as JSON (no pickles, so no shims for old pickles); executors still
    pickle them."""
    import json
    import pickle

    g = nb.CpgRobotGenome(nb.structures.snake(3))
    task = nb.Task(duration=1.0, trials=(nb.Trial((nb.Light((1, 0, 0)),), (nb.Obstacle((0, 2, 0), (1, 1, 1)),)),))
    genes = g.random(np.random.default_rng(0))
    before = task.evaluate(g.decode(genes), fitness.generic)
    assert before.status == "ok" and np.isfinite(before.fitness)
    config = json.loads(json.dumps(g.to_config()))
    again = nb.genome.genome_from_config(config)
    assert type(again) is nb.CpgRobotGenome and again.to_config() == g.to_config()
    assert nb.Task.from_dict(json.loads(json.dumps(task.to_dict()))) == task
    assert nb.Task.from_dict(task.to_dict()).evaluate(again.decode(genes), fitness.generic) == before
    old = pickle.loads(pickle.dumps((g, task)))
    assert "n_gains" not in old[0].__dict__  # without feedback: the class's 0
    assert old[1].evaluate(old[0].decode(genes), fitness.generic) == before
