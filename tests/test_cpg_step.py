"""Settings.cpg_dt: the oscillators' RK4 step of every CpgController whose own dt is None (its default)."""

import dataclasses

import numpy as np
import pytest

import neubot as nb


def _snake_with_cpg(dt=None):
    genome = nb.CpgRobotGenome(nb.structures.snake(4))
    robot = genome.decode(genome.random(np.random.default_rng(3)))
    assert robot.controller.dt is None  # a genome's brain takes the task's step
    return robot if dt is None else robot.with_controller(dataclasses.replace(robot.controller, dt=dt))


def test_a_controller_without_its_own_step_runs_at_the_settings_step_bit_for_bit():
    robot = _snake_with_cpg()
    for step in (0.0025, 0.0075):
        by_settings = nb.simulate(robot, nb.Settings(cpg_dt=step), duration=2.0, sample_every=0.0075)
        own = nb.simulate(_snake_with_cpg(step), nb.Settings(), duration=2.0, sample_every=0.0075)
        assert np.array_equal(by_settings.positions, own.positions)
        assert np.array_equal(by_settings.neural, own.neural)
    # the default is the step every CPG ran at before the setting existed
    assert nb.Settings().cpg_dt == 0.0025
    default = nb.simulate(robot, nb.Settings(), duration=2.0)
    assert np.array_equal(default.positions, nb.simulate(_snake_with_cpg(0.0025), duration=2.0).positions)


def test_one_step_a_physics_step_moves_the_gait_by_little_but_not_by_nothing():
    robot = _snake_with_cpg()
    fine = nb.simulate(robot, nb.Settings(cpg_dt=0.0025), duration=5.0, sample_every=0.0075)
    coarse = nb.simulate(robot, nb.Settings(cpg_dt=0.0075), duration=5.0, sample_every=0.0075)
    gap = np.abs(fine.neural - coarse.neural).max()
    assert 0 < gap < 1e-2 * np.abs(fine.neural).max()  # 0.2 % over 5 s: RK4 at 7.5 ms against 2.5 ms
    # and a step longer than the physics step is the physics step
    longer = nb.simulate(robot, nb.Settings(cpg_dt=0.02), duration=5.0, sample_every=0.0075)
    assert np.array_equal(longer.neural, coarse.neural)


@pytest.mark.parametrize("bad", [0.0, -0.0025, 1e-9, float("nan"), float("inf")])
def test_a_step_that_is_not_finite_and_at_least_a_microsecond_is_refused_by_name(bad):
    with pytest.raises(ValueError, match="Settings.cpg_dt"):
        nb.Settings(cpg_dt=bad)
    with pytest.raises(ValueError, match="CpgController.dt"):
        dataclasses.replace(_snake_with_cpg().controller, dt="fast")
    with pytest.raises(ValueError, match="CpgController.dt"):
        dataclasses.replace(_snake_with_cpg().controller, dt=bad)


def test_a_stored_task_from_before_the_setting_reads_the_step_it_ran_at():
    stored = nb.Task(settle=5.0).to_dict()
    del stored["settings"]["cpg_dt"]
    assert nb.Task.from_dict(stored).settings.cpg_dt == 0.0025
    faster = nb.Task(settings=nb.Settings(cpg_dt=0.0075)).to_dict()
    assert nb.Task.from_dict(faster).settings.cpg_dt == 0.0075
