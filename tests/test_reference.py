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


# Both motor readings keep references (issue 17): per_step, the default since 0.3, and literal, the
# default before, so that neither moves unnoticed.
MOTORS = ("per_step", "literal")
CASES = {
    "sinking_module": _sinking_module,
    # 0.2's default sine, which breaks joints under per_step (NaN angles from the break on), and 0.3's
    "sine_snake": lambda: nb.structures.snake(6).with_controller(nb.SineController(3.0, 1.0, 2.5)),
    "sine_snake_0_3": lambda: nb.structures.snake(6).with_controller(nb.SineController()),
    "cpg_snake": _cpg_snake,
    "rotating_tree": _rotating_tree,
}


def record(name: str, motor: str, **changes) -> dict:
    settings = nb.Settings(motor=motor, **changes)
    traj = nb.simulate(CASES[name](), settings=settings, duration=DURATION, sample_every=SAMPLE)
    assert traj.ok, f"{name}: {traj.status}"
    return {"com": traj.com, "positions": traj.positions, "joint_angles": traj.joint_angles, "neural": traj.neural}


@pytest.fixture(scope="module")
def reference():
    with np.load(OUT) as data:
        return {k: data[k] for k in data.files}


def key(motor: str, name: str, array: str) -> str:
    """The reference's array name; the literal reading's keep the names they had before 0.3."""
    return f"{name}/{array}" if motor == "literal" else f"{motor}/{name}/{array}"


@pytest.mark.parametrize("motor", MOTORS)
@pytest.mark.parametrize("name", sorted(CASES))
def test_episode_matches_its_reference(name, motor, reference):
    now = record(name, motor)
    for array, value in now.items():
        ref = reference[key(motor, name, array)]
        assert value.shape == ref.shape, f"{motor} {name}/{array}: shape {value.shape}, reference {ref.shape}"
        assert np.array_equal(np.isnan(value), np.isnan(ref)), f"{motor} {name}/{array}: NaN elsewhere than in it"
        worst = float(np.nanmax(np.abs(value - ref))) if value.size and not np.isnan(ref).all() else 0.0
        assert worst <= ATOL, f"{motor} {name}/{array} differs from its reference by {worst:.3g}"


def test_the_two_readings_differ_where_joints_move(reference):
    """The per_step references are not the literal ones again: the readings move the joints apart."""
    a, b = (
        reference[key("literal", "sine_snake_0_3", "joint_angles")],
        reference[key("per_step", "sine_snake_0_3", "joint_angles")],
    )
    assert float(np.max(np.abs(a - b))) > 0.1  # [rad]


@pytest.mark.parametrize("motor", MOTORS)
@pytest.mark.parametrize("name", ["sinking_module", "sine_snake_0_3", "cpg_snake"])
def test_a_one_percent_change_of_the_drag_would_fail(name, motor, reference):
    """c_d enters water.cpp's drag linearly, so this is what a 1% edit of the drag there does."""
    changed = record(name, motor, c_d=1.01)
    worst = max(
        float(np.nanmax(np.abs(changed[k] - reference[key(motor, name, k)])))
        for k in ("com", "joint_angles")
        if changed[k].size
    )
    print(
        f"{motor} {name}: c_d + 1% moves the centre of mass or a joint angle by {worst:.3g} (m, rad) in {DURATION:g} s"
    )
    assert worst > 100 * ATOL
