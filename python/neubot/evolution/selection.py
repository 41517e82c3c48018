"""How the GA draws parents: the probability of each member of the population (best first).

"tournament"       no probabilities: the fittest of `tournament` members drawn at random (binary by
                   default: insensitive to the scale of the fitness; ch. 9 and 10 do not name their
                   GAlib selector)
"roulette"         ch. 11.2 read literally: p = fitness / sum of fitnesses (the text calls it
                   "rank-proportional" but gives this fitness-proportional formula); negative and failed
                   (-inf) fitnesses weigh 0, and when all weigh 0 the draw is uniform
"scaled_roulette"  GAlib's roulette as the thesis ran it: GASteadyStateGA's default scaling,
                   GALinearScaling (multiplier 1.2), before the wheel; see linear_scaling
"rank"             p proportional to the rank (N for the best, 1 for the worst): GAlib's rank selector
"""

from __future__ import annotations

import numpy as np

SELECTIONS = ("tournament", "roulette", "scaled_roulette", "rank")
SCALING_MULTIPLIER = 1.2  # GAlib's gaDefLinearScalingMultiplier


def linear_scaling(f: np.ndarray, multiplier: float = SCALING_MULTIPLIER) -> np.ndarray:
    """Goldberg's linear scaling, as GAlib's GALinearScaling does it: f' = a f + b with the mean kept
    (mean' = mean) and the best at `multiplier` times the mean (max' = c mean); when that would send the
    worst below 0, the worst goes to 0 instead (and the mean stays). All equal: f' = f. Failed members
    (-inf; the thesis scores them 0, ch. 11.3) count as 0; what is still negative weighs 0."""
    f = np.where(np.isfinite(f), f, 0.0)
    fmax, fmin, favg = f.max(), f.min(), f.mean()
    if fmax == fmin:
        return np.clip(f, 0.0, None)
    c = multiplier
    if fmin > (c * favg - fmax) / (c - 1.0):
        delta = fmax - favg
        a, b = (c - 1.0) * favg / delta, favg * (fmax - c * favg) / delta
    else:
        delta = favg - fmin
        a, b = favg / delta, -fmin * favg / delta
    return np.clip(a * f + b, 0.0, None)


def weights(selection: str, fitnesses) -> np.ndarray | None:
    """The draw's probabilities over a population given best first; None for a tournament."""
    f = np.asarray(fitnesses, dtype=float)
    f = np.where(np.isnan(f) | (f == np.inf), -np.inf, f)  # NaN or +inf fitness: never preferred
    if selection == "tournament":
        return None
    if selection == "rank":
        w = np.arange(len(f), 0, -1, dtype=float)
    elif selection == "scaled_roulette":
        w = linear_scaling(f)
    else:
        w = np.where(np.isfinite(f) & (f > 0), f, 0.0)
    if not w.sum() > 0:
        w = np.ones(len(f))
    return w / w.sum()
