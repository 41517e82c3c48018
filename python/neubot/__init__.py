"""neubot: simulate underwater modular robots (the Neubot thesis) and evolve how they swim.

The pipeline: a Robot (plain data) -> simulate() (one C++ call) -> Trajectory (NumPy arrays)
-> a fitness function (any Python callable).
"""
from . import fitness, structures
from .controllers import CpgController, RotationController, SineController
from .robot import Joint, Module, Robot
from .settings import Settings
from .simulation import simulate, simulate_many
from .trajectory import Event, Trajectory

__version__ = "0.1.0"

__all__ = [
    "Settings", "Robot", "Module", "Joint", "SineController", "CpgController", "RotationController", "simulate",
    "simulate_many",
    "Trajectory", "Event", "structures", "fitness",
]

# neural oscillators and GA
from ._core import Cpg, CpgCoupling, LeakyNetwork, NonlinearOscillators
from . import genome, nonlinear, oscillators
from .ga import GA
from .genome import Genome, RealGenome, TreeGenome

__all__ += ["LeakyNetwork", "NonlinearOscillators", "Cpg", "CpgCoupling", "GA", "Genome", "RealGenome",
            "TreeGenome", "oscillators", "nonlinear", "genome"]
