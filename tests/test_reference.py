"""The simulator against fixed reference episodes stored in the repo (not only run against run): a change
to the water, the motors, the oscillators or the controllers that alters trajectories fails here, and
only scripts/regenerate_references.py, run on purpose, changes the references."""

from pathlib import Path

import numpy as np
import pytest

import neubot as nb

OUT = Path(__file__).resolve().parent / "reference" / "trajectories.npz"
DURATION, SAMPLE = 10.0, 0.5
# Agreement asked for: far below what any change of the physics gives (a 1% change of the drag
# coefficient moves these robots by millimetres in 10 s), above floating-point noise across builds.
ATOL = 1e-7  # [m], [rad]


def _sinking_module():
    robot = nb.Robot()
    robot.add_module(mass=1.2)
    return robot


def _cpg_snake():
    genome = nb.CpgRobotGenome(nb.structures.snake(5), max_range=2)
    genes = np.concatenate([[1.1, 1.1], np.tile([0.3] + [1] * 8, 4)])  # oscillating (BS in 0.79-1.30)
    return genome.decode(genes)


def _rotating_tree():
    tree = {
        "pos": [1, 2, 3, 4, 5],
        "offset": 0.0,
        "turn": 0,
        "children": [
            {"pos": [1, 2, 3, 4, 5], "offset": 0.5, "turn": 1, "children": [None] * 5},
            {"pos": [1, 2, 3, 4, 5], "offset": -0.4, "turn": -1, "children": [None] * 5},
            None,
            None,
            None,
        ],
    }
    return nb.TreeGenome(controller="rotation").decode({"drive": [1.0, 1.0], "tree": tree})


# Every profile of issue 17 keeps references, so that none moves unnoticed: the PID read per step with
# joints that do not break (the default since 0.4), per step with joints that break at jointForceLimit
# (the default of 0.3), and read literally (the default before), its joints breaking too.
PROFILES = {
    "per_step_unbreakable": nb.Task(settings=nb.Settings(motor="per_step"), broken="unbreakable"),
    "per_step": nb.Task(settings=nb.Settings(motor="per_step"), broken="fail"),
    "literal": nb.Task(settings=nb.Settings(motor="literal"), broken="fail"),
}
CASES = {
    "sinking_module": _sinking_module,
    # 0.2's default sine, which breaks joints under per_step (NaN angles from the break on), and 0.3's
    "sine_snake": lambda: nb.structures.snake(6).with_controller(nb.SineController(3.0, 1.0, 2.5)),
    "sine_snake_0_3": lambda: nb.structures.snake(6).with_controller(nb.SineController()),
    "cpg_snake": _cpg_snake,
    "rotating_tree": _rotating_tree,
}


def record(name: str, profile: str, **changes) -> dict:
    settings = PROFILES[profile].physics.replace(**changes)  # the settings the profile's episodes run with
    traj = nb.simulate(CASES[name](), settings=settings, duration=DURATION, sample_every=SAMPLE)
    assert traj.ok, f"{name}: {traj.status}"
    return {"com": traj.com, "positions": traj.positions, "joint_angles": traj.joint_angles, "neural": traj.neural}


@pytest.fixture(scope="module")
def reference():
    with np.load(OUT) as data:
        return {k: data[k] for k in data.files}


def key(profile: str, name: str, array: str) -> str:
    """The reference's array name; the literal reading's keep the names they had before 0.3."""
    return f"{name}/{array}" if profile == "literal" else f"{profile}/{name}/{array}"


@pytest.mark.parametrize("profile", PROFILES)
@pytest.mark.parametrize("name", sorted(CASES))
def test_episode_matches_its_reference(name, profile, reference):
    now = record(name, profile)
    for array, value in now.items():
        ref = reference[key(profile, name, array)]
        assert value.shape == ref.shape, f"{profile} {name}/{array}: shape {value.shape}, reference {ref.shape}"
        assert np.array_equal(np.isnan(value), np.isnan(ref)), f"{profile} {name}/{array}: NaN elsewhere than in it"
        worst = float(np.nanmax(np.abs(value - ref))) if value.size and not np.isnan(ref).all() else 0.0
        assert worst <= ATOL, f"{profile} {name}/{array} differs from its reference by {worst:.3g}"


def test_the_two_readings_differ_where_joints_move(reference):
    """The per_step references are not the literal ones again: the readings move the joints apart."""
    a, b = (
        reference[key("literal", "sine_snake_0_3", "joint_angles")],
        reference[key("per_step", "sine_snake_0_3", "joint_angles")],
    )
    assert float(np.max(np.abs(a - b))) > 0.1  # [rad]


def test_the_policies_differ_only_where_a_joint_breaks(reference):
    """0.2's sine breaks the snake's joints under per_step (NaN angles from the break on); unbreakable, the
    same snake swims on. Where no joint breaks (0.3's sine) the two policies give the same episode."""
    broken, whole = (reference[key(p, "sine_snake", "joint_angles")] for p in ("per_step", "per_step_unbreakable"))
    assert np.isnan(broken).any() and not np.isnan(whole).any()
    for array in ("com", "joint_angles"):
        a, b = (reference[key(p, "sine_snake_0_3", array)] for p in ("per_step", "per_step_unbreakable"))
        assert np.array_equal(a, b)


@pytest.mark.parametrize("profile", PROFILES)
@pytest.mark.parametrize("name", ["sinking_module", "sine_snake_0_3", "cpg_snake"])
def test_a_one_percent_change_of_the_drag_would_fail(name, profile, reference):
    """c_d enters water.cpp's drag linearly, so this is what a 1% edit of the drag there does."""
    changed = record(name, profile, c_d=1.01)
    worst = max(
        float(np.nanmax(np.abs(changed[k] - reference[key(profile, name, k)])))
        for k in ("com", "joint_angles")
        if changed[k].size
    )
    print(
        f"{profile} {name}: c_d + 1% moves the centre of mass or a joint angle by {worst:.3g} (m, rad) "
        f"in {DURATION:g} s"
    )
    assert worst > 100 * ATOL
