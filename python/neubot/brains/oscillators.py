"""The neural oscillator of thesis ch. 9.2: the symmetric 8-neuron network, its 43-gene genome, the
analysis of its oscillations, the drive sweep of ch. 9.2.3 and the fitness of Table 9.2.

Neurons are ordered M_l A_l B_l C_l M_r A_r B_r C_r (M: motoneuron); the two drive inputs are BS_l, BS_r.
The output of an oscillator is x(M_l) - x(M_r) (ch. 10.1). See docs/oscillators.md.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from neubot import _core

LeakyNetwork = _core.LeakyNetwork
_o8 = _core.oscillator8
GENES = _o8.GENES
MOTOR_LEFT, MOTOR_RIGHT = _o8.MOTOR_LEFT, _o8.MOTOR_RIGHT
EVAL_DURATION = 12.0  # s, one evaluation run (ch. 9.2.3)
TRANSIENT = 6.0  # s ignored before measuring: the first half of an evaluation run
MIN_SWING = 1e-3  # smallest output swing counted as an optimum
MIN_AMPLITUDE = 5e-3  # below this half peak-to-peak the network is called quiet
SWEEP_STEP = 0.1  # drive step of the ch. 9.2.3 search
SWEEP_MAX = 3.0  # the upward search stops here even if the network still oscillates
SWEEP_CHUNK = 8  # levels per direction run side by side in one batch
MIN_FREQUENCY = 0.8  # Hz, the min_freq >= 0.8 of Table 9.2


def decode(genes) -> LeakyNetwork:
    """The LeakyNetwork of 43 genes (layout in cpp/neubot/neural/oscillator8.hpp; tau genes in ms)."""
    return _o8.decode(np.asarray(genes, dtype=float))


def genome(**operators):
    """The 43-gene genome of ch. 9.2.3 with the operators of Table 9.1 (override with keyword arguments
    of RealGenome: p_crossover, p_mutation, p_prune, sigma). Only the 24 internal weights are prunable."""
    from neubot.evolution.genome.real import RealGenome  # evolution sits above the brains: not at import

    return RealGenome(
        _o8.lower_bounds(), _o8.upper_bounds(), decoder=decode, prunable=np.array(_o8.weight_genes()), **operators
    )


def thesis_genes() -> np.ndarray:
    """The genes of Table 9.3. Reading of the table: columns are the SOURCE neurons (M_l A_l B_l C_l BS_l),
    rows the TARGETS; rows M_l..C_l are same-side, rows M_r..C_r cross to the other side; the BS column
    holds the drive weights; a type's sign multiplies its outgoing weights. This gives 8 internal
    connections (A -> M, A, C, A'; C -> M, M', A', C'), the count the text gives."""
    return _o8.thesis_best_genes()


def thesis_best() -> LeakyNetwork:
    """The best evolved oscillator of the thesis (Table 9.3, 'third generation', B neurons unused)."""
    return decode(thesis_genes())


def network_to_dict(network: LeakyNetwork) -> dict:
    """A network as plain data (JSON: floats written exactly), for run stores and run files."""
    tau, bias, weights, drive_weights, motoneurons = network.__getstate__()
    return {
        "tau": np.asarray(tau).tolist(),
        "bias": np.asarray(bias).tolist(),
        "weights": np.asarray(weights).tolist(),
        "drive_weights": np.asarray(drive_weights).tolist(),
        "motoneurons": None if motoneurons is None else list(motoneurons),
    }


def network_from_dict(d: dict) -> LeakyNetwork:
    """The network network_to_dict wrote; ValueError naming what is missing or refused."""
    keys = ("tau", "bias", "weights", "drive_weights")
    if not (isinstance(d, dict) and all(k in d for k in keys)):
        raise ValueError(f"an oscillator must be a dict with {', '.join(keys)} (and motoneurons), got {d!r}")
    tau, bias, weights, drive_weights = (np.asarray(d[k], dtype=float) for k in keys)
    m = d.get("motoneurons")
    return LeakyNetwork(tau, bias, weights, drive_weights, None if m is None else tuple(m))


def connection_count(network: LeakyNetwork) -> int:
    """Internal connections counted by fit_nb_connect: synapses from one side's A, B, C to any neuron
    (each gene gives a mirrored pair of synapses, counted once)."""
    _check(network)
    return int(np.count_nonzero(network.weights[:, 1:4]))


@dataclass(frozen=True)
class Oscillation:
    """What one run of an oscillator shows (after the transient, except `optima`)."""

    oscillating: bool
    frequency: float  # Hz, 0 when quiet
    amplitude: float  # mean half peak-to-peak of x(M_l) - x(M_r) per cycle
    period_sd: float  # SD of the periods relative to their mean (dimensionless)
    phase: float  # left-to-right lag as a fraction of the cycle (0.5: anti-phase); nan when quiet
    optima: int  # local extrema of the output over the whole run (swings > MIN_SWING)


def _optima(y: np.ndarray) -> int:
    """Alternating extrema separated by more than MIN_SWING (a zigzag count, blind to numerical ripple)."""
    d = np.diff(y)
    turns = np.flatnonzero(np.sign(d[1:]) * np.sign(d[:-1]) < 0) + 1
    count, last = 0, y[0]
    for v in y[turns]:
        if abs(v - last) > MIN_SWING:
            count += 1
            last = v
    return count


def up_crossings(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Times at which y rises through its mean, linearly interpolated."""
    y = y - y.mean()
    i = np.flatnonzero((y[:-1] < 0) & (y[1:] >= 0))
    return t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])


def _measure(y_all: np.ndarray, dt: float, transient: float):
    """(Oscillation without phase, the samples kept, their times, the up-crossing times) of an output."""
    optima = _optima(y_all)
    t = np.arange(len(y_all)) * dt
    keep = t >= transient
    t, y = t[keep], y_all[keep]
    quiet = Oscillation(False, 0.0, 0.0, np.nan, np.nan, optima)
    if len(y) < 3 or y.max() - y.min() < 2 * MIN_AMPLITUDE:
        return quiet, keep, t
    ups = up_crossings(t, y)
    if len(ups) < 4:  # three full cycles at least
        return quiet, keep, t
    periods = np.diff(ups)
    cycle = np.searchsorted(t, ups)
    amps = np.array([np.ptp(y[a:b]) / 2 for a, b in itertools.pairwise(cycle)])
    # A damped oscillation still crosses its mean: require a sustained amplitude.
    if amps[-1] < MIN_AMPLITUDE or amps[-1] < 0.8 * amps[0]:
        return quiet, keep, t
    mean_period = periods.mean()
    return (
        Oscillation(
            True, float(1.0 / mean_period), float(amps.mean()), float(periods.std() / mean_period), np.nan, optima
        ),
        keep,
        t,
    )


def analyse_output(output: np.ndarray, dt: float, transient: float = TRANSIENT) -> Oscillation:
    """Measure x(M_l) - x(M_r) alone (sampled every dt from t = 0): everything but the phase."""
    output = np.asarray(output, dtype=float)
    if output.ndim != 1:
        raise ValueError("output must be 1-d")
    return _measure(output, dt, transient)[0]


def analyse(activity: np.ndarray, dt: float, transient: float = TRANSIENT) -> Oscillation:
    """Measure an 8-neuron oscillator run: activity (samples x 8) sampled every dt seconds from t = 0."""
    activity = np.asarray(activity, dtype=float)
    if activity.ndim != 2 or activity.shape[1] != 8:
        raise ValueError("activity must have shape (samples, 8)")
    o, keep, t = _measure(activity[:, MOTOR_LEFT] - activity[:, MOTOR_RIGHT], dt, transient)
    if not o.oscillating:
        return o
    mean_period = 1.0 / o.frequency
    left = up_crossings(t, activity[keep, MOTOR_LEFT])
    right = up_crossings(t, activity[keep, MOTOR_RIGHT])
    phase = np.nan
    if len(left) and len(right):
        j = np.searchsorted(right, left)
        ok = j < len(right)
        if ok.any():
            lag = ((right[j[ok]] - left[ok]) / mean_period) % 1.0
            angle = np.angle(np.mean(np.exp(2j * np.pi * lag)))  # circular mean of the lags
            phase = float((angle / (2 * np.pi)) % 1.0)
    return Oscillation(True, o.frequency, o.amplitude, o.period_sd, phase, o.optima)


def run(
    network: LeakyNetwork, drive, duration: float = EVAL_DURATION, dt: float = LeakyNetwork.default_dt, seed: int = 1
) -> Oscillation:
    """Simulate from a small seeded asymmetry and analyse (phase included)."""
    _check(network)
    return analyse(network.simulate(drive, duration, dt=dt, seed=seed), dt)


@dataclass(frozen=True)
class Sweep:
    """Frequency and amplitude against the tonic drive (0 where the network is quiet), drive ascending."""

    drive: np.ndarray
    frequency: np.ndarray
    amplitude: np.ndarray

    @property
    def oscillating(self) -> np.ndarray:
        return self.frequency > 0

    @property
    def range(self) -> tuple[float, float]:
        """Lowest and highest drive that oscillates ((nan, nan) if none)."""
        d = self.drive[self.oscillating]
        return (float(d.min()), float(d.max())) if d.size else (np.nan, np.nan)

    def monotonic_frequencies(self) -> tuple[float, float]:
        """(min, max) frequency over the stretch of adjacent levels, ending at the fastest one, over which
        frequency rises with the drive (the range ch. 9.2.4 reports); (0, 0) if quiet everywhere."""
        f = self.frequency
        if not np.any(f > 0):
            return 0.0, 0.0
        top = int(np.argmax(f))
        low = top
        while low > 0 and 0 < f[low - 1] < f[low]:
            low -= 1
        return float(f[low]), float(f[top])


def _outputs(network, levels, duration, dt, seed) -> list[Oscillation]:
    """Runs at several drive levels at once (lockstep lanes in C++), measured."""
    y = network.simulate_outputs(np.asarray(levels, dtype=float), duration, dt=dt, seed=seed)
    return [analyse_output(y[:, k], dt) for k in range(y.shape[1])]


def drive_sweep(
    network: LeakyNetwork,
    levels=None,
    duration: float = EVAL_DURATION,
    dt: float = LeakyNetwork.default_dt,
    seed: int = 1,
) -> Sweep:
    """Frequency and amplitude of the output at several drive levels (the same level on BS_l and BS_r).

    levels=None runs the search of ch. 9.2.3: start at 1; if it oscillates, lower by 0.1 until the
    oscillation disappears (or 0), then raise by 0.1 from 1 until it disappears (or SWEEP_MAX).
    The next SWEEP_CHUNK levels of each direction still searching run together, which gives the same
    levels as one at a time. Otherwise every given level is run.
    """
    _check(network)
    results: dict[float, Oscillation] = {}
    if levels is None:
        results[1.0] = _outputs(network, [1.0], duration, dt, seed)[0]
        if results[1.0].oscillating:
            down = [round(1.0 - k * SWEEP_STEP, 10) for k in range(1, round(1.0 / SWEEP_STEP) + 1)]
            up = [round(1.0 + k * SWEEP_STEP, 10) for k in range(1, round((SWEEP_MAX - 1.0) / SWEEP_STEP) + 1)]
            searching = [down, up]
            while searching:
                chunks = [d[:SWEEP_CHUNK] for d in searching]
                found = _outputs(network, [v for c in chunks for v in c], duration, dt, seed)
                still = []
                for direction, chunk in zip(searching, chunks):
                    measured, found = found[: len(chunk)], found[len(chunk) :]
                    for level, o in zip(chunk, measured):
                        results[level] = o
                        if not o.oscillating:
                            break
                    else:
                        if len(direction) > len(chunk):
                            still.append(direction[len(chunk) :])
                searching = still
    else:
        levels = np.unique(np.round(np.asarray(levels, dtype=float).ravel(), 10))
        results = dict(zip(levels.tolist(), _outputs(network, levels, duration, dt, seed)))
    drive = np.array(sorted(results))
    return Sweep(
        drive, np.array([results[d].frequency for d in drive]), np.array([results[d].amplitude for d in drive])
    )


def _linear(value: float, bad: float, good: float) -> float:
    """Table 9.2 factor: bad -> 0.05, good -> 1, linear between, clipped."""
    if not np.isfinite(value):
        return 0.05
    return float(np.clip(0.05 + 0.95 * (value - bad) / (good - bad), 0.05, 1.0))


@dataclass(frozen=True)
class FitnessFactors:
    nb_connect: float
    oscil: float
    regularity: float
    oscil_phase: float
    freq_range: float
    ampl: float

    @property
    def total(self) -> float:
        return self.nb_connect * self.oscil * self.regularity * self.oscil_phase * self.freq_range * self.ampl


def fitness_factors(network: LeakyNetwork) -> FitnessFactors:
    """The six factors of Table 9.2. Optima, regularity and phase come from the run at drive 1; the
    frequency ratio max_freq / max(min_freq, 0.8) and the mean amplitude from the drive sweep."""
    base = run(network, 1.0)
    sweep = drive_sweep(network)
    f_min, f_max = sweep.monotonic_frequencies()
    ratio = f_max / max(f_min, MIN_FREQUENCY) if f_max > 0 else 1.0
    amplitude = float(sweep.amplitude[sweep.oscillating].mean()) if sweep.oscillating.any() else 0.0
    return FitnessFactors(
        nb_connect=_linear(connection_count(network), 24, 8),
        oscil=_linear(base.optima, 0, 20),
        regularity=_linear(base.period_sd, 0.25, 0.0),
        oscil_phase=_linear(abs(base.phase - 0.5), 0.5, 0.0),
        freq_range=_linear(ratio, 1.0, 15.0),
        ampl=_linear(amplitude, 0.0, 0.1),
    )


def fitness(network: LeakyNetwork) -> float:
    """The oscillator fitness of Table 9.2: the product of the six factors, in [0.05**6, 1]."""
    return fitness_factors(network).total


def _check(network) -> None:
    if not isinstance(network, LeakyNetwork):
        raise TypeError("expected a neubot.LeakyNetwork")
    if network.size != 8 or network.drive_size != 2:
        raise ValueError("expected the 8-neuron, 2-drive oscillator layout of ch. 9.2.3")
