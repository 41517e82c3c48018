"""A small GA over the non-linear oscillators of thesis ch. 9.1: E (amplitude), x0 (central angle) and the
couplings a_ij, b_ij of a chain of 4 oscillators, rewarded for a travelling wave (a quarter cycle between
neighbours), amplitude 0.5 rad and zero central angle. The thesis found this route poor for locomotion;
here it only shows the oscillators and the GA working together.

    python examples/nonlinear_oscillator_ga.py [--generations 40] [--seed 1]
"""

import argparse
import time

import numpy as np

import neubot as nb
from neubot.brains import nonlinear

N = 4
EVERY = 0.01


def wave_fitness(controller) -> float:
    """1 for the target wave, less for every deviation; 0 if the integration fails."""
    try:
        x = controller.outputs(duration=20.0, every=EVERY)[1000:]  # the last 10 s
    except RuntimeError:
        return 0.0
    amplitude = (x.max(axis=0) - x.min(axis=0)) / 2
    centre = (x.max(axis=0) + x.min(axis=0)) / 2
    z = np.fft.rfft(x - x.mean(axis=0), axis=0)
    k = np.argmax(np.abs(z[1:, 0])) + 1  # dominant frequency of the first oscillator
    lags = -np.angle(z[k, 1:] / z[k, :-1]) / (2 * np.pi)  # phase lag to the next oscillator, in cycles
    lag_error = np.abs(((lags - 0.25) + 0.5) % 1.0 - 0.5).mean()
    return float(np.exp(-4 * np.abs(amplitude - 0.5).mean() - 4 * np.abs(centre).mean() - 8 * lag_error))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--generations", type=int, default=40)
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args()
    ga = nb.GA(
        genome=nonlinear.genome(N, p_prune=0.02), fitness=wave_fitness, population=40, children=20, seed=args.seed
    )
    start = time.perf_counter()
    best = ga.run(args.generations)
    x = best.phenotype.outputs(duration=20.0, every=EVERY)[1000:]
    print(
        f"{args.generations} generations in {time.perf_counter() - start:.0f} s; fitness "
        f"{ga.history.best[0]:.3f} -> {best.fitness:.3f}"
    )
    print("amplitudes", np.round((x.max(0) - x.min(0)) / 2, 3), "centres", np.round((x.max(0) + x.min(0)) / 2, 3))


if __name__ == "__main__":
    main()
