"""The coupled non-linear oscillators of thesis ch. 9.1 and a genome for them.

The thesis evolved their amplitude (E), central angle (x0) and couplings (a_ij, b_ij) with a simple GA
before choosing neural oscillators; `genome(n)` encodes exactly those. The C++ class integrates with GSL.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from neubot import _core

NonlinearOscillators = _core.NonlinearOscillators

TAU = 1.0 / (2 * np.pi)  # s: uncoupled angular frequency 1/tau, i.e. 1 Hz
ALPHA = 5.0  # speed of convergence to the limit cycle
ENERGY = (0.01, 1.0)  # bounds of E: amplitudes sqrt(E) from 0.1 to 1 rad
OFFSET = (-np.pi / 4, np.pi / 4)
COUPLING = (-1.0, 1.0)


@dataclass(frozen=True)
class NonlinearController:
    """Oscillators plus the central angle x0 of each output (setpoint_i = x0_i + x_i)."""

    oscillators: NonlinearOscillators
    offset: np.ndarray

    def outputs(self, duration: float, every: float, seed: int = 1) -> np.ndarray:
        """Setpoints (samples x n) from a small seeded random start (an all-zero start never moves)."""
        n = self.oscillators.size
        start = np.random.default_rng(seed).uniform(-0.1, 0.1, size=(2, n))
        return self.offset + self.oscillators.simulate(start[0], start[1], duration, every)


def decode(genes: np.ndarray, n: int) -> NonlinearController:
    """The NonlinearController of n oscillators that these genes describe (layout: see genome)."""
    energy, offset = genes[:n], genes[n : 2 * n]
    a = genes[2 * n : 2 * n + n * n].reshape(n, n)
    b = genes[2 * n + n * n :].reshape(n, n)
    return NonlinearController(NonlinearOscillators(TAU, ALPHA, energy, a, b), offset.copy())


def genome(n: int, **operators):
    """Genes: E_i (n), x0_i (n), a_ij (n*n), b_ij (n*n); couplings are prunable (the self terms included).
    The decoder is decode with n bound (a partial of an importable function: it pickles, and a run store
    keeps it by name)."""
    from neubot.evolution.genome.real import RealGenome  # evolution sits above the brains: not at import

    if n < 1:
        raise ValueError("need at least one oscillator")
    lower = np.concatenate([np.full(n, ENERGY[0]), np.full(n, OFFSET[0]), np.full(2 * n * n, COUPLING[0])])
    upper = np.concatenate([np.full(n, ENERGY[1]), np.full(n, OFFSET[1]), np.full(2 * n * n, COUPLING[1])])
    prunable = np.arange(lower.size) >= 2 * n
    return RealGenome(lower, upper, decoder=functools.partial(decode, n=n), prunable=prunable, **operators)
