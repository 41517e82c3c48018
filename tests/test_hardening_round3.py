"""Issue 19 (hardening, round 3): inputs that hung or gave raw tracebacks end with one clear error."""

import sqlite3
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from stored_fitness import square

import neubot as nb
from neubot.evolution.genome import RealGenome
from neubot.evolution.runfile import load_runs
from neubot.evolution.store import StoreError


def test_a_shape_that_is_not_a_regular_file_is_refused_at_once():
    # /dev/zero used to be read for ever, memory growing by gigabytes: run in a child with a deadline
    code = textwrap.dedent("""
        import neubot as nb
        try:
            nb.simulate(nb.structures.snake(2), nb.Settings(shape="/dev/zero"), duration=1.0)
        except ValueError as e:
            print("refused:", e)
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert "refused: /dev/zero: the .obj shape must be a regular file" in out.stdout


def test_a_run_files_shape_is_checked_before_any_store_is_made(tmp_path):
    run_file = tmp_path / "r.toml"
    run_file.write_text('[genome]\nkind = "tree"\n[settings]\nshape = "/dev/zero"\n')
    with pytest.raises(ValueError, match=r"r.toml: seed 1: .*/dev/zero: the .obj shape must be a regular file"):
        load_runs(run_file)
    assert not (tmp_path / "runs").exists()


def test_a_full_disk_is_a_store_error_naming_the_file_and_the_store_keeps_its_generation(tmp_path):
    path = tmp_path / "run.sqlite"
    ga = nb.GA(
        RealGenome(-np.ones(3), np.ones(3)), None, square, population=6, children=3, seed=1, progress=False, store=path
    )
    ga.run(1)
    db = ga.store._open()
    pages = db.execute("PRAGMA page_count").fetchone()[0]
    db.execute(f"PRAGMA max_page_count = {pages}")  # SQLite's own way to say "database or disk is full"
    with pytest.raises(StoreError, match=r"run.sqlite: cannot write the run store \(database or disk is full\)"):
        ga.run(50)
    ga.store.close()
    assert sqlite3.connect(path).execute("SELECT MAX(generation) FROM generations").fetchone()[0] >= 1
    resumed = nb.GA.resume(path, progress=False)  # whole: it verifies and continues
    resumed.run(1)


def test_a_module_inside_an_obstacle_at_placement_is_stacked_not_flung():
    robot = nb.structures.snake(3)  # no controller: it cannot swim
    speck = nb.Obstacle(robot.modules[1].position, (1e-9, 1e-9, 1e-9))  # 1 nm, at a module's centre
    traj = nb.simulate(robot, duration=5.0, obstacles=[speck])
    assert traj.status == "stacked" and traj.steps == 0  # it used to "swim" 3.7 m/min, status ok
    beside = nb.Obstacle((0.1, 0.2, 0.0), (0.1, 0.1, 0.1))  # touching nothing
    assert nb.simulate(robot, duration=1.0, obstacles=[beside]).status == "ok"
    assert nb.Task.of(obstacles=[speck]).evaluate(robot, nb.fitness.generic).status == "stacked"


def test_modules_that_fall_through_the_seabed_end_the_episode_with_a_status():
    robot = nb.structures.snake(3)
    for m in robot.modules:
        m.mass = 1e3  # allowed (up to 1e9 kg), far more than the seabed's contacts hold
    traj = nb.simulate(robot, duration=30.0)
    assert traj.status == "sunk"  # it used to end "ok" with the module centres 2 m under the seabed
    assert [e.detail for e in traj.events if e.kind == "sunk"] == ["module 0 fell through the seabed"]
    assert traj.com[-1][2] > -6.0 and traj.t[-1] < 30.0  # stopped at the guard, not at the end
    assert nb.fitness.generic(traj) == 0.0  # a failed episode scores 0, as the thesis's do


RUN = '[genome]\nkind = "tree"\n[ga]\npopulation = 4\nchildren = 2\n'


@pytest.mark.parametrize(
    ("table", "line", "message"),
    [
        ("task", "sample_every = 0", r"\[task\] Task.sample_every must be a finite number > 0, got 0"),
        ("task", "duration = nan", r"\[task\] Task.duration must be a finite number >= 0, got nan"),
        ("task", "settle = -1", r"\[task\] Task.settle must be a finite number >= 0, got -1"),
        ("task", "sample_every = inf", r"\[task\] Task.sample_every must be a finite number > 0, got inf"),
        ("task", "broken = 'sometimes'", r"\[task\] .*broken.*sometimes"),
        ("settings", "dt = 0", r"\[settings\] .*dt"),
        ("settings", "kp = nan", r"\[settings\] .*kp"),
    ],
)
def test_every_run_file_value_is_checked_before_a_store_is_made(tmp_path, table, line, message):
    # item 2: these were refused only at the first evaluation, leaving a store that could not go on
    from neubot import cli

    run_file = tmp_path / "r.toml"
    run_file.write_text(f"{RUN}[{table}]\n{line}\n")
    with pytest.raises(ValueError, match=rf"r.toml: seed 1: {message}"):
        load_runs(run_file)
    assert cli.main(["evolve", str(run_file), "--out", str(tmp_path / "out"), "--no-views"]) == 2
    assert not (tmp_path / "out").exists()  # no store was made


def test_a_cpg_oscillator_that_is_not_a_network_is_refused_naming_it(tmp_path):
    # item 13: `oscillator = "..."` in a run file's [genome] raised an uncaught error from deep inside
    run_file = tmp_path / "r.toml"
    run_file.write_text('[genome]\nkind = "cpg"\nstructure = "snake"\noscillator = "..."\n')
    with pytest.raises(ValueError, match=r"r.toml: seed 1: \[genome\] oscillator must be a LeakyNetwork or its dict"):
        load_runs(run_file)


@pytest.mark.parametrize("value", ["5e-324", "0", "8", "1.5", "true"])
def test_a_cpg_mirror_half_off_the_oscillator_is_refused_naming_it(tmp_path, value):
    # found by fuzz/long_run.sh (run files): mirror_half = 5e-324 raised an IndexError from the spreading
    run_file = tmp_path / "r.toml"
    run_file.write_text(f'[genome]\nkind = "cpg"\nstructure = "tetrapod"\nmirror_half = {value}\n')
    with pytest.raises(
        ValueError, match=r"r.toml: seed 1: \[genome\] mirror_half must be None or an integer in \[1, 7\]"
    ):
        load_runs(run_file)


def test_a_latch_at_a_small_dt_does_not_break_its_joint_step_after_step():
    # Found by the long API fuzzing run (call 8448, its robot in tests/data: 13 modules, a violent sine,
    # magnets, dt 1e-5): the latch of a dock was spared the break check for one step, so at dt 1e-5 its
    # impulse broke the new joint, which docked again: 19,698 docks in 0.1 s, 0.9 ms a step and growing.
    # The latch now lasts 0.0075 s (one step at Table A.4's dt, as before).
    from pathlib import Path

    robot = nb.Robot.load(Path(__file__).parent / "data" / "fuzz_api_8448_robot.json")
    traj = nb.simulate(robot, nb.Settings(dt=1e-5, magnets=True), duration=0.1, sample_every=0.1)
    docks = sum(e.kind == "dock" for e in traj.events)
    assert traj.status == "ok" and 0 < docks < 200, docks  # it docks and breaks still, at a physical pace


def test_a_module_side_past_its_bound_set_behind_the_checks_is_refused_not_overflowed():
    # Found by the long API fuzzing run (call 4250): side 1e150 set on a module's fields directly made the
    # neutral mass rho * side**3 raise OverflowError before the bounds could name the module.
    robot = nb.Robot()
    robot.add_module()
    robot.modules[0].__dict__["side"] = 1e150
    for settings in (nb.Settings(), nb.Settings(seabed=False)):  # refused by the seabed, or by the bounds
        with pytest.raises(ValueError, match="module 0"):
            nb.simulate(robot, settings, duration=0.1)
