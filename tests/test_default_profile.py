"""Issue 17 moved two defaults: the motor reading from "literal" to "per_step" in neubot 0.3, the
broken-joint policy from "fail" to "unbreakable" in 0.4. What ran before keeps running as it ran, and a
run that would change reading or policy on the way is refused by name."""

from dataclasses import asdict, replace
from pathlib import Path

import pytest

import neubot as nb
from neubot.evolution import runfile, runs
from neubot.evolution.store import RunStore

ROOT = Path(__file__).resolve().parents[1]


def test_the_default_reading_is_per_step_and_tasks_stored_without_one_read_literal():
    assert nb.Settings().motor == "per_step" and nb.Task().settings.motor == "per_step"
    stored = nb.Task(duration=2.0).to_dict()
    del stored["settings"]["motor"]  # as a task was stored before Settings.motor existed
    assert nb.Task.from_dict(stored).settings.motor == "literal"
    assert nb.Task.from_dict(nb.Task().to_dict()).settings.motor == "per_step"


def small_run(**settings) -> runfile.Run:
    (run,) = runfile.load_runs(ROOT / "examples" / "runs" / "main.toml")
    task = {**run.task, "duration": 1.0, "settle": 0.0}
    return replace(run, population=4, children=2, workers=1, task=task, settings=settings)


def test_a_run_stored_under_the_old_default_continues_only_under_its_reading(tmp_path):
    folder = tmp_path / "run"
    runs.evolve(small_run(motor="literal"), folder, generations=1, progress=False, views=False)
    store = RunStore(folder / "ga.sqlite")
    store.save_setup({"run_config": asdict(small_run())})  # as a run file before 0.3 described it: no motor
    store.close()
    with pytest.raises(ValueError, match=r"holds another run \(\[settings\] motor is 'literal' there, 'per_step' here"):
        runs.evolve(small_run(), folder, generations=2, progress=False, views=False)
    result = runs.evolve(small_run(motor="literal"), folder, generations=2, progress=False, views=False)
    assert result.ga.generation == 2 and result.ga.task.settings.motor == "literal"
    # a run stored under the new default continues from the same run file
    again = tmp_path / "new"
    runs.evolve(small_run(), again, generations=1, progress=False, views=False)
    result = runs.evolve(small_run(), again, generations=2, progress=False, views=False)
    assert result.ga.generation == 2 and result.ga.task.settings.motor == "per_step"


def test_the_default_policy_is_unbreakable_and_tasks_stored_without_one_read_fail():
    assert nb.Task().broken == "unbreakable" and nb.TreeGenome().default_task().broken == "unbreakable"
    (main_job,) = runfile.load_runs(ROOT / "examples" / "runs" / "main.toml")
    assert main_job.make_task(main_job.make_genome()).broken == "unbreakable"
    assert nb.Task().physics.joint_force_limit == float("inf") and nb.Settings().joint_force_limit == 11.0
    stored = nb.Task(duration=2.0).to_dict()
    del stored["broken"]  # as a task without a policy would have been stored
    assert nb.Task.from_dict(stored).broken == "fail"
    assert nb.Task.from_dict(nb.Task().to_dict()).broken == "unbreakable"


def test_a_run_stored_under_the_old_policy_continues_only_under_it(tmp_path):
    folder = tmp_path / "run"
    old = small_run()
    runs.evolve(replace(old, task={**old.task, "broken": "fail"}), folder, generations=1, progress=False, views=False)
    store = RunStore(folder / "ga.sqlite")
    store.save_setup({"run_config": asdict(old)})  # as a run file before 0.4 described it: no policy
    store.close()
    with pytest.raises(
        ValueError, match=r"\(\[task\] broken is 'fail' there, 'unbreakable' here \(the default since neubot 0.4"
    ):
        runs.evolve(old, folder, generations=2, progress=False, views=False)
    result = runs.evolve(
        replace(old, task={**old.task, "broken": "fail"}), folder, generations=2, progress=False, views=False
    )
    assert result.ga.generation == 2 and result.ga.task.broken == "fail"
