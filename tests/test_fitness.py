"""Each Table 10.1 function gives the hand-computed value on a synthetic trajectory."""

import numpy as np
import pytest

import neubot as nb


class FakeTrajectory:
    def __init__(self, com, status="ok"):
        self.com = np.asarray(com, dtype=float)
        self.t = np.arange(len(self.com), dtype=float)
        self.status = status


# p1 = 0, p2 = (3, 4, 0), p3 = (3, 4, 12): path 5 + 12 = 17, displacement (3, 4, 12), |d| = 13
TRAJ = FakeTrajectory([[0, 0, 0], [3, 4, 0], [3, 4, 12]])


def test_table_10_1_by_hand():
    f = nb.fitness.TABLE_10_1
    assert f[1](TRAJ) == pytest.approx(13 + 0.3 * 17)
    assert f[2](TRAJ) == pytest.approx(9 - 0.3 * 17 - 16 - 144)
    assert f[3](TRAJ) == pytest.approx(16 - 0.3 * 17 - 9 - 144)
    assert f[4](TRAJ) == pytest.approx(144 - 0.3 * 17 - 9 - 16)
    assert f[5](TRAJ) == pytest.approx(5 - 12)
    assert nb.fitness.integrated_traj(TRAJ) == pytest.approx(17)
    assert nb.fitness.generic(TRAJ, alpha=2, beta=0) == pytest.approx(26)


def test_functions_pickle_for_stores_and_process_pools():
    import pickle

    for f in nb.fitness.TABLE_10_1.values():
        assert pickle.loads(pickle.dumps(f)) is f


def test_failed_episodes_score_zero():
    for status in ("nan", "unstable", "stacked"):
        for f in nb.fitness.TABLE_10_1.values():
            assert f(FakeTrajectory([[0, 0, 0], [1, 0, 0]], status)) == 0.0
    assert nb.fitness.generic(FakeTrajectory([[0, 0, 0]])) == 0.0


def test_functions_read_a_real_trajectory():
    traj = nb.simulate(nb.structures.snake(4).with_controller(nb.SineController()), duration=5.0)
    assert nb.fitness.generic(traj) > 0
