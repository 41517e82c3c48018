"""The thesis's structure formats (Tables A.2 and A.3)."""

import numpy as np
import pytest

import neubot as nb


def test_a2_round_trip(tmp_path):
    r = nb.structures.snake(5)
    r.joints[2].actuated = False
    r.links = [(0, 1), (1, 2)]  # three oscillators left
    path = r.save(tmp_path / "snake.txt")
    back = nb.Robot.load(path)
    assert [(j.parent, j.parent_face, j.child, j.child_face, j.actuated) for j in back.joints] == [
        (j.parent, j.parent_face, j.child, j.child_face, j.actuated) for j in r.joints
    ]
    for m, n in zip(back.modules, r.modules):
        assert np.allclose(m.position, n.position) and np.allclose(m.orientation, n.orientation)
    assert back.modules[0].mass == 1.0
    assert "#1.0 // mass" in path.read_text()  # neutral buoyancy, not 1.0000000000000002


def test_a3_links_and_offsets_round_trip(tmp_path):
    r = nb.Robot()
    r.add_module()
    r.grow(0, 2, offset=0.5)
    r.grow(1, 3, offset=-1.0)
    r.links = [(0, 1)]
    back = nb.Robot.load(r.save(tmp_path / "robot.txt"))
    assert back.links == [(0, 1)]
    assert [j.offset for j in back.joints] == pytest.approx([0.5, -1.0])
    assert "nbLinks" in (tmp_path / "robot.txt").read_text()


def test_hand_written_a2_file(tmp_path):
    f = tmp_path / "bar.txt"
    f.write_text("""two modules side by side
#2
#0.1
#1.0
#1
#0 0 0
#1 0 0 0
#0 0 0
#0 0 0
#1 0 0 0 0 0
#0.1 0 0
#0 0 0 1
#0 0 0
#0 0 0
#0 0 0 0 0 0
#1 2
""")
    r = nb.Robot.load(f)
    assert r.n_modules == 2
    j = r.joints[0]
    assert (j.parent, j.parent_face, j.child, j.child_face, j.actuated) == (0, 0, 1, 0, True)


def test_bad_structure_file_names_the_line(tmp_path):
    f = tmp_path / "bad.txt"
    f.write_text("#2\n#0.1\n#1.0\n#1\n#0 0 0\n#1 0 0 0\n#0 0\n")
    with pytest.raises(ValueError, match=r"bad\.txt:7: module 1 velocity needs 3 number\(s\), found 2"):
        nb.Robot.load(f)
    f.write_text("#1\n#0.1\n#1.0\n#1\n#0 0 0\n#1 0 0 0\n#0 0 0\n#0 0 0\n#0 0 0 0 0 0\n#1 3\n")
    with pytest.raises(ValueError, match=r"bad\.txt:10: joint 1: module 3 does not exist"):
        nb.Robot.load(f)


def test_formats_refuse_to_drop_data(tmp_path):
    r = nb.structures.snake(3).with_controller(nb.SineController())
    with pytest.raises(ValueError, match="save as .json"):
        r.save(tmp_path / "x.txt")
    assert not (tmp_path / "x.txt").exists()
