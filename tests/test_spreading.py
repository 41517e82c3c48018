"""Synaptic spreading connects exactly what the rule of ch. 10 says."""

import numpy as np
import pytest

import neubot as nb
from neubot.brains.spreading import connection_classes, link_distances, spread


def test_link_distances_on_a_chain_and_a_ring():
    d = link_distances(4, [(0, 1), (1, 2), (2, 3)])
    assert d[0].tolist() == [0, 1, 2, 3] and d[3, 1] == 2
    ring = link_distances(4, [(0, 1), (1, 2), (2, 3), (3, 0)])
    assert ring[0].tolist() == [0, 1, 2, 1]
    apart = link_distances(3, [(0, 1)])
    assert apart[0, 2] > 100
    with pytest.raises(ValueError, match="link"):
        link_distances(2, [(0, 2)])


def test_spread_projects_each_connection_over_its_range():
    # A toy unit of 2 neurons: 0 -> 1 (weight 2) and 1 -> 0 (weight -3), each its own connection.
    w = np.array([[0.0, -3.0], [2.0, 0.0]])
    classes = connection_classes(w)
    assert classes == [[(0, 1, 2.0)], [(1, 0, -3.0)]]
    d = link_distances(3, [(0, 1), (1, 2)])
    ranges = np.array(
        [
            [1, 0],  # osc 0 projects 0->1 onto osc 1 only
            [0, 2],  # osc 1 projects 1->0 onto osc 0 and 2 (both 1 link away)
            [2, 0],
        ]
    )  # osc 2 projects 0->1 onto osc 1 (1 link) and osc 0 (2 links)
    got = sorted(spread(classes, d, ranges))
    assert got == sorted(
        [(0, 0, 1, 1, 2.0), (1, 1, 0, 0, -3.0), (1, 1, 2, 0, -3.0), (2, 0, 1, 1, 2.0), (2, 0, 0, 1, 2.0)]
    )
    assert spread(classes, d, np.zeros((3, 2), int)) == []


def test_thesis_oscillator_has_eight_mirrored_connections():
    net = nb.oscillators.thesis_best()
    classes = connection_classes(net.weights, mirror_half=4)
    assert len(classes) == 8
    for synapses in classes:
        assert len(synapses) == 2
        (s1, t1, w1), (s2, t2, w2) = synapses
        assert (s2, t2) == ((s1 + 4) % 8, (t1 + 4) % 8) and w1 == w2


def test_spreading_reaches_exactly_the_oscillators_in_range():
    robot = nb.structures.snake(4)  # three oscillators in a chain 0 - 1 - 2
    genome = nb.CpgRobotGenome(robot, max_range=2)
    genes = np.concatenate([[1.0, 1.0], np.zeros(27)])  # a drive at which the oscillator runs; no spreading
    alone = nb.simulate(genome.decode(genes), duration=5.0, sample_every=0.05)
    assert np.ptp(alone.neural[60:, 0]) > 0.05  # it oscillates (growing from the small start asymmetry)
    genes[2 + 9 * 2 + 1] = 1.0  # oscillator 2 projects its first connection one link away: onto 1 only
    coupled = nb.simulate(genome.decode(genes), duration=5.0, sample_every=0.05)
    assert len(genome.decode(genes).controller.couplings) == 2  # the mirrored pair of synapses
    assert np.array_equal(coupled.neural[:, 0], alone.neural[:, 0])  # out of range: untouched
    assert not np.allclose(coupled.neural[:, 1], alone.neural[:, 1])
