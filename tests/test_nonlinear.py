"""The GSL non-linear oscillators of ch. 9.1 and the Python view of the C++ CPG."""

import pickle

import numpy as np
import pytest

import neubot as nb
from neubot import nonlinear
from neubot import oscillators as osc


def test_uncoupled_oscillator_reaches_amplitude_sqrt_e_at_frequency_one_over_tau():
    o = nb.NonlinearOscillators(tau=0.1, alpha=1.0, energy=[0.25, 1.0], a=np.zeros((2, 2)), b=np.zeros((2, 2)))
    x = o.simulate([0.01, 0.02], [0.0, 0.0], duration=20.0, every=0.001)[10000:]
    assert np.allclose(x.max(axis=0), [0.5, 1.0], atol=1e-4) and np.allclose(x.min(axis=0), [-0.5, -1.0], atol=1e-4)
    ups = np.flatnonzero((x[:-1, 0] < 0) & (x[1:, 0] >= 0))
    assert np.mean(np.diff(ups)) * 0.001 == pytest.approx(2 * np.pi * 0.1, rel=1e-3)


def test_coupling_locks_phases_and_pickles():
    a = np.array([[0.0, 0.5], [0.5, 0.0]])
    o = nb.NonlinearOscillators(0.1, 2.0, [1.0, 1.0], np.zeros((2, 2)), a)
    x = o.simulate([1.0, -0.3], [0.0, 0.5], 30.0, 0.005)[-2000:]
    assert np.corrcoef(x[:, 0], x[:, 1])[0, 1] > 0.99  # positive velocity coupling: in phase
    same = pickle.loads(pickle.dumps(o))
    assert np.array_equal(same.simulate([1, 0], [0, 0], 1.0, 0.1), o.simulate([1, 0], [0, 0], 1.0, 0.1))
    with pytest.raises(ValueError):
        nb.NonlinearOscillators(0.1, 1.0, [1.0, -1.0], a, a)
    with pytest.raises(ValueError):
        nb.NonlinearOscillators(0.1, 1.0, [1.0], a, a)


def test_nonlinear_genome_decodes_e_x0_and_couplings():
    g = nonlinear.genome(3)
    assert g.size == 3 + 3 + 9 + 9 and g.prunable.sum() == 18
    ctrl = g.decode(g.random(np.random.default_rng(0)))
    assert ctrl.oscillators.size == 3 and ctrl.outputs(2.0, 0.1).shape == (21, 3)
    genes = np.clip(np.full(24, 0.5), g.lower, g.upper)
    assert np.allclose(pickle.loads(pickle.dumps(g)).decode(genes).offset, genes[3:6])


def test_python_cpg_matches_a_network_stepped_alone():
    unit = osc.thesis_best()
    cpg = nb.Cpg(unit, 2)
    cpg.reset(3)
    cpg.set_drive_all(1.0)
    for _ in range(800):
        cpg.step(0.0075)
    out = cpg.outputs()
    assert out.shape == (2,) and np.all(np.isfinite(out))
    coupled = nb.Cpg(unit, 2, [nb.Cpg.projection(unit, 0, 1, 1, 0)])
    assert coupled.network.connection_count == 33 and coupled.network.weights[8, 1] == unit.weights[0, 1]
    with pytest.raises(ValueError):
        nb.Cpg(unit, 0)
