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


CASES = {
    "sinking_module": _sinking_module,
    "sine_snake": lambda: nb.structures.snake(6).with_controller(nb.SineController()),
    "cpg_snake": _cpg_snake,
    "rotating_tree": _rotating_tree,
}


def record(name: str, settings=None) -> dict:
    traj = nb.simulate(CASES[name](), settings=settings, duration=DURATION, sample_every=SAMPLE)
    assert traj.ok, f"{name}: {traj.status}"
    return {"com": traj.com, "positions": traj.positions, "joint_angles": traj.joint_angles, "neural": traj.neural}


@pytest.fixture(scope="module")
def reference():
    with np.load(OUT) as data:
        return {k: data[k] for k in data.files}


@pytest.mark.parametrize("name", sorted(CASES))
def test_episode_matches_its_reference(name, reference):
    now = record(name)
    for key, value in now.items():
        ref = reference[f"{name}/{key}"]
        assert value.shape == ref.shape, f"{name}/{key}: shape {value.shape}, reference {ref.shape}"
        worst = float(np.max(np.abs(value - ref))) if value.size else 0.0
        assert worst <= ATOL, f"{name}/{key} differs from its reference by {worst:.3g}"


@pytest.mark.parametrize("name", ["sinking_module", "sine_snake", "cpg_snake"])
def test_a_one_percent_change_of_the_drag_would_fail(name, reference):
    """c_d enters water.cpp's drag linearly, so this is what a 1% edit of the drag there does."""
    changed = record(name, nb.Settings(c_d=1.01))
    worst = max(
        float(np.max(np.abs(changed[k] - reference[f"{name}/{k}"]))) for k in ("com", "joint_angles") if changed[k].size
    )
    print(f"{name}: c_d + 1% changes the centre of mass or a joint angle by {worst:.3g} (m, rad) in {DURATION:g} s")
    assert worst > 100 * ATOL
