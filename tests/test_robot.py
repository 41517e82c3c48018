import pickle

import numpy as np
import pytest

import neubot as nb
from neubot.model import geometry as geo


def faces_meet(robot, j):
    joint = robot.joints[j]
    p, c = robot.modules[joint.parent], robot.modules[joint.child]
    cp = np.add(p.position, geo.face_normal_world(p.orientation, joint.parent_face) * p.side / 2)
    cc = np.add(c.position, geo.face_normal_world(c.orientation, joint.child_face) * c.side / 2)
    return np.allclose(cp, cc), geo.face_normal_world(p.orientation, joint.parent_face) @ geo.face_normal_world(
        c.orientation, joint.child_face
    )


@pytest.mark.parametrize("face", range(6))
@pytest.mark.parametrize("offset", [0.0, 0.7, np.pi / 2])
def test_attach_places_child_face_zero_on_parent_face(face, offset):
    r = nb.Robot()
    a = r.add_module(position=(0, 0, 1), orientation=geo.quat_from_axis_angle((1, 2, 3), 0.4))
    b = r.grow(a, face, offset=offset)
    meet, dot = faces_meet(r, 0)
    assert meet and dot == pytest.approx(-1.0)
    assert np.linalg.norm(np.subtract(r.modules[b].position, r.modules[a].position)) == pytest.approx(0.1)
    r.validate()


def test_offset_turns_child_about_the_normal():
    r = nb.Robot()
    r.add_module()
    r.grow(0, 0, offset=np.pi / 2)
    # child face 0 looks back along -x; after a quarter turn about x its face 2 (+y) points along +-z
    assert abs(geo.face_normal_world(r.modules[1].orientation, 2)[2]) == pytest.approx(1.0)


def test_structural_errors_name_module_and_face():
    r = nb.Robot()
    r.add_module()
    r.grow(0, 0)
    with pytest.raises(ValueError, match="module 0, face 0: already holds module 1"):
        r.grow(0, 0)
    with pytest.raises(ValueError, match="face 6 does not exist"):
        r.grow(0, 6)
    with pytest.raises(ValueError, match="module 7 does not exist"):
        r.attach(7, 1, 0)
    with pytest.raises(ValueError, match=r"parent module 99 does not exist \(the robot has 2 modules\)"):
        r.grow(99, 0)
    with pytest.raises(ValueError, match="cycle"):
        r.attach(1, 3, 0, 1)
    assert r.n_modules == 2  # failed grows leave no stray module


def test_overlap_is_rejected_by_validate_but_simulated_as_stacked():
    r = nb.Robot()
    r.add_module()
    r.add_module(position=(0.03, 0, 0))
    with pytest.raises(ValueError, match="modules 0 and 1 overlap"):
        r.validate()
    traj = nb.simulate(r, duration=1.0)
    assert traj.status == "stacked" and traj.speed_m_per_min == 0.0


def test_chain_folded_onto_itself_is_stacked():
    # a U-turn of four modules closes on the first one's place: stacked, not a crash
    r = nb.Robot()
    r.add_module()
    prev = 0
    for d in [(1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0)]:
        prev = r.grow(prev, r.face_towards(prev, d))
    assert (0, 4) in r.overlaps()
    assert nb.simulate(r, duration=1.0).status == "stacked"


def test_json_and_pickle_round_trip(tmp_path):
    r = nb.structures.snake(4).with_controller(nb.SineController(amplitude=2.0, frequency=0.5))
    r.modules[1].external_force = (0.1, 0, 0)
    r.links = [(0, 1), (1, 2)]
    assert nb.Robot.from_json(r.to_json()) == r
    assert pickle.loads(pickle.dumps(r)) == r
    assert hash(nb.Robot.from_json(r.to_json())) == hash(r)
    path = r.save(tmp_path / "snake.json")
    assert nb.Robot.load(path) == r


def test_the_module_paths_from_before_the_regrouping_still_work():
    """Issue 18 grouped the package by job; `import neubot.store`, `neubot.spreading...` and pickles that
    name the old paths still work, as the new modules themselves."""
    import importlib

    import neubot.genome.tree
    import neubot.store

    assert neubot.store.RunStore is importlib.import_module("neubot.evolution.store").RunStore
    assert neubot.genome.tree.TreeGenome is nb.TreeGenome
    for old, new in (("geometry", "model.geometry"), ("spreading", "brains.spreading"), ("ga", "evolution.ga")):
        assert getattr(nb, old) is importlib.import_module(f"neubot.{old}") is importlib.import_module(f"neubot.{new}")
    r = nb.structures.snake(2).with_controller(nb.SineController())
    old_pickle = pickle.dumps(r, protocol=0).replace(b"neubot.model.robot\n", b"neubot.robot\n")
    assert b"neubot.robot\nRobot" in old_pickle and pickle.loads(old_pickle) == r


def test_bad_json_names_file_and_line(tmp_path):
    f = tmp_path / "bad.json"
    f.write_text('{"format": "neubot-robot",\n "modules": [}\n')
    with pytest.raises(ValueError, match=r"bad\.json:2: invalid JSON"):
        nb.Robot.load(f)


def test_links_must_join_oscillators():
    r = nb.structures.snake(3)
    r.links = [(0, 2)]  # two actuated joints: oscillators 0 and 1 only
    with pytest.raises(ValueError, match=r"link \(0, 2\) does not join two of the 2 oscillators"):
        r.validate()


def test_with_controller_leaves_original_alone():
    r = nb.structures.snake(3)
    r2 = r.with_controller(nb.SineController())
    assert r.controller is None and r2.controller == nb.SineController()


def test_repr_is_a_one_line_summary():
    robot = nb.structures.snake(6).with_controller(nb.SineController())
    assert repr(robot) == "<Robot: 6 modules, 5 joints (0 rigid), 4 links, controller SineController>"


def test_a_registered_controller_round_trips_through_json_and_runs():
    """register_controller: a user's controller (here a sine of fixed amplitude) loads back from JSON."""
    from dataclasses import dataclass

    from neubot.model.controllers import register_controller

    @dataclass(frozen=True)
    class HalfSine:
        frequency: float = 1.0
        kind = "half_sine"

        def to_dict(self):
            return {"kind": self.kind, "frequency": self.frequency}

        def to_spec(self, n_actuated, settings):
            return nb.SineController(amplitude=1.5, frequency=self.frequency).to_spec(n_actuated, settings)

    register_controller("half_sine", HalfSine)
    robot = nb.structures.snake(4).with_controller(HalfSine(2.0))
    back = nb.Robot.from_json(robot.to_json())
    assert back.controller == HalfSine(2.0)
    sine = nb.structures.snake(4).with_controller(nb.SineController(amplitude=1.5, frequency=2.0))
    assert (nb.simulate(back, duration=1.0).positions == nb.simulate(sine, duration=1.0).positions).all()
