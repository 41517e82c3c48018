"""Fitness functions for GA runs with a store, which names its fitness by where it can be imported from
("stored_fitness:square"; issue 18): a lambda, a local function or one in a script's __main__ cannot be
stored. Tests run with tests/ on sys.path; subprocesses get it through PYTHONPATH (see env())."""

import math
import os
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent


def square(x):
    return -float(np.sum(x**2))


def always_failed(x):
    return -math.inf


def minus_zero(x):
    return -0.0


def env() -> dict:
    """os.environ with tests/ and the neubot this process imported on PYTHONPATH, so that a child process
    imports this module and the same neubot."""
    import neubot

    package = str(Path(neubot.__file__).resolve().parent.parent)
    paths = [str(HERE), package, *filter(None, os.environ.get("PYTHONPATH", "").split(os.pathsep))]
    return {**os.environ, "PYTHONPATH": os.pathsep.join(paths)}
