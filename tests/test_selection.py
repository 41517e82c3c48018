"""Parent selection (neubot.evolution.selection), GAlib's linear scaling among them (issue 17, item 3)."""

import numpy as np
import pytest

import neubot as nb
from neubot.evolution.genome import RealGenome
from neubot.evolution.selection import SCALING_MULTIPLIER, linear_scaling, weights


def test_linear_scaling_keeps_the_mean_and_puts_the_best_at_the_multiplier_times_the_mean():
    f = np.array([4.0, 3.0, 2.0, 1.0])
    s = linear_scaling(f)
    assert s.mean() == pytest.approx(f.mean())
    assert s.max() == pytest.approx(SCALING_MULTIPLIER * f.mean())
    assert np.all(np.diff(s) < 0)  # the order is kept


def test_linear_scaling_takes_the_worst_to_zero_when_the_multiplier_would_send_it_below():
    f = np.array([1.0] * 9 + [0.1])  # max' = 1.2 mean would need a negative worst
    s = linear_scaling(f)
    assert s.mean() == pytest.approx(f.mean())
    assert s.min() == pytest.approx(0.0)
    assert s.max() < SCALING_MULTIPLIER * f.mean()


def test_failed_members_count_as_the_thesis_scores_them_zero():
    with_failed = linear_scaling(np.array([2.0, 1.0, -np.inf]))
    with_zero = linear_scaling(np.array([2.0, 1.0, 0.0]))
    assert with_failed.tolist() == with_zero.tolist()


def test_equal_fitnesses_draw_uniformly_and_raw_roulette_is_unchanged():
    assert weights("scaled_roulette", [1.0, 1.0, 1.0]).tolist() == pytest.approx([1 / 3] * 3)
    assert weights("roulette", [3.0, 1.0, -np.inf, np.nan]).tolist() == [0.75, 0.25, 0.0, 0.0]
    assert weights("tournament", [1.0, 2.0]) is None


def sphere(x) -> float:
    return 10.0 - float(np.sum(np.asarray(x) ** 2))


def test_a_ga_with_scaled_roulette_improves_and_is_deterministic():
    def run():
        ga = nb.GA(
            RealGenome(-np.ones(4), np.ones(4)),
            None,
            sphere,
            population=20,
            children=10,
            seed=5,
            selection="scaled_roulette",
            progress=False,
        )
        ga.run(15)
        return ga.history.best.tolist()

    best = run()
    assert best == run()
    assert best[-1] > best[0]
