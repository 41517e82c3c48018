"""The leaky-integrator network and the thesis oscillator (ch. 9.2)."""

import pickle

import numpy as np
import pytest

import neubot as nb
from neubot import oscillators as osc


def test_table_9_3_reads_as_eight_internal_connections():
    net = osc.thesis_best()
    assert osc.connection_count(net) == 8
    w = net.weights
    assert w[0, 1] == -4.4 and w[5, 1] == -5.4 and w[4, 3] == -1.3  # A_l->M_l, A_l->A_r, C_l->M_r
    assert np.array_equal(w[:4, :4], w[4:, 4:]) and np.array_equal(w[:4, 4:], w[4:, :4])  # symmetric
    assert not w[:, [2, 6]].any()  # B neurons send nothing
    assert np.allclose(net.tau, np.array([234, 37, 280, 346] * 2) / 1000)
    assert net.drive_weights[3, 0] == 1.4 and net.drive_weights[7, 0] == 10  # BS_l -> C_l, C_r
    assert net.motoneurons == (0, 4)


def test_thesis_best_quiet_without_drive_and_anti_phase_with_it():
    net = osc.thesis_best()
    assert not osc.run(net, 0.0).oscillating
    o = osc.run(net, 1.0)
    assert o.oscillating and abs(o.phase - 0.5) < 0.02 and o.period_sd < 1e-3
    assert 2.9 < o.frequency < 3.2 and o.amplitude > 0.05


def test_symmetric_start_stays_near_the_symmetric_fixed_point():
    # Only rounding (~1e-16) breaks the symmetry, and it grows too slowly to matter within a run;
    # the default seeded asymmetry (1e-2) reaches the limit cycle within a few seconds.
    out = osc.thesis_best().simulate_output(1.0, 12.0, initial=np.zeros(8))
    assert np.abs(out).max() < 1e-4
    assert np.abs(osc.thesis_best().simulate_output(1.0, 12.0)).max() > 0.05


def test_drive_sweep_finds_the_thesis_network_range():
    sweep = osc.drive_sweep(osc.thesis_best())
    lo, hi = sweep.range
    assert 0.8 <= lo and hi <= 1.3
    assert np.all((sweep.frequency[sweep.oscillating] > 2.5) & (sweep.frequency[sweep.oscillating] < 3.2))
    assert sweep.frequency[0] == 0 and sweep.frequency[-1] == 0  # searched until quiet on both sides


def _reference_frequency(net, drive, m0, duration=20.0):
    from scipy.integrate import solve_ivp

    tau, bias, w = net.tau, net.bias, net.weights
    tonic = net.drive_weights @ np.full(net.drive_size, drive)

    def rhs(_, m):
        return (-m + w @ (1 / (1 + np.exp(-(m + bias)))) + tonic) / tau

    dt = 0.0025
    t = np.arange(round(duration / dt) + 1) * dt
    sol = solve_ivp(rhs, (0, t[-1]), m0, t_eval=t, method="DOP853", rtol=1e-11, atol=1e-12)
    x = 1 / (1 + np.exp(-(sol.y.T + bias)))
    return osc.analyse(x, dt, transient=10.0).frequency


@pytest.mark.parametrize("drive", [1.0, 1.13])
def test_rk4_agrees_with_a_tight_solve_ivp(drive):
    net = osc.thesis_best()
    m0 = np.random.default_rng(5).uniform(-0.5, 0.5, 8)
    ours = osc.analyse(net.simulate(drive, 20.0, initial=m0), nb.LeakyNetwork.default_dt, transient=10.0)
    ref = _reference_frequency(net, drive, m0)
    assert ours.oscillating and abs(ours.frequency / ref - 1) < 0.01
    assert abs(ours.frequency / ref - 1) < 1e-4  # in fact much closer than the 1% asked


def test_network_validates_its_input():
    ok = dict(tau=[0.1, 0.1], bias=[0, 0], weights=np.zeros((2, 2)), drive_weights=np.zeros((2, 1)))
    nb.LeakyNetwork(**ok)
    for bad in (
        dict(tau=[0.1, -0.1]),
        dict(weights=np.zeros((2, 3))),
        dict(drive_weights=np.zeros(2)),
        dict(bias=[0, np.nan]),
        dict(tau=[0.1, 0.1, 0.1]),
    ):
        with pytest.raises(ValueError):
            nb.LeakyNetwork(**{**ok, **bad})
    net = nb.LeakyNetwork(**ok)
    with pytest.raises(ValueError):
        net.simulate([1.0, 2.0], 1.0)
    with pytest.raises(ValueError):
        net.simulate(1.0, 1.0, dt=-0.001)
    with pytest.raises(RuntimeError):  # no motoneurons: no output
        net.simulate_output(1.0, 1.0)
    with pytest.raises(ValueError):
        osc.decode(np.zeros(42))
    with pytest.raises(ValueError):
        osc.decode(np.full(43, 20.0))  # signs outside [-1, 1]


def test_network_pickles_and_runs_reproducibly():
    net = osc.thesis_best()
    copy = pickle.loads(pickle.dumps(net))
    assert np.array_equal(copy.weights, net.weights) and copy.motoneurons == net.motoneurons
    assert np.array_equal(copy.simulate(1.0, 2.0), net.simulate(1.0, 2.0))
    assert not np.array_equal(net.simulate(1.0, 2.0, seed=2), net.simulate(1.0, 2.0, seed=3))
    a = net.simulate(1.0, 1.0, every=4)
    assert a.shape == (101, 8)


def test_genome_bounds_and_fitness():
    g = osc.genome()
    assert g.size == 43 and g.prunable.sum() == 24
    assert np.all(g.lower[g.prunable] == 0) and np.all(g.upper[g.prunable] == 10)
    genes = g.random(np.random.default_rng(0))
    assert isinstance(g.decode(genes), nb.LeakyNetwork)
    f = osc.fitness_factors(osc.thesis_best())
    assert f.nb_connect == 1.0 and f.oscil == 1.0 and f.ampl > 0.9
    assert 0.05**6 <= osc.fitness(osc.thesis_best()) == f.total <= 1
    assert osc._linear(24, 24, 8) == 0.05 and osc._linear(4, 24, 8) == 1.0
    assert osc._linear(16, 24, 8) == pytest.approx(0.525)


def test_lockstep_runs_match_single_runs():
    net = osc.thesis_best()
    y = net.simulate_outputs([0.0, 1.0, 1.13], 6.0, seed=3)
    assert y.shape == (2401, 3)
    for k, d in enumerate([0.0, 1.0, 1.13]):
        assert np.allclose(y[:, k], net.simulate_output(d, 6.0, seed=3), atol=1e-12, rtol=0)
    both = net.simulate_outputs(np.array([[1.0, 1.0], [0.5, 1.5]]), 1.0)
    assert both.shape == (401, 2)
    with pytest.raises(ValueError):
        net.simulate_outputs(np.ones((2, 3)), 1.0)  # 3 levels for 2 drive inputs
    with pytest.raises(ValueError):
        net.simulate_outputs([], 1.0)
