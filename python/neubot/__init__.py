"""neubot: simulate underwater modular robots (the Neubot thesis) and evolve how they swim.

The pipeline: a Robot (plain data) -> simulate() (one C++ call) -> Trajectory (NumPy arrays)
-> a fitness function (any Python callable).
"""

from . import fitness, structures
from .controllers import (
    Command,
    CpgController,
    HomingController,
    JetController,
    RotationController,
    ScheduleController,
    SineController,
)
from .robot import Joint, Module, Robot
from .scene import Scene
from .settings import Settings
from .simulation import simulate, simulate_many
from .trajectory import Event, Trajectory

__version__ = "0.1.0"

__all__ = [
    "Command",
    "CpgController",
    "Event",
    "HomingController",
    "JetController",
    "Joint",
    "Module",
    "Robot",
    "RotationController",
    "Scene",
    "ScheduleController",
    "Settings",
    "SineController",
    "Trajectory",
    "fitness",
    "simulate",
    "simulate_many",
    "structures",
]

# neural oscillators and GA
from . import genome, nonlinear, oscillators
from ._core import Cpg, CpgCoupling, LeakyNetwork, NonlinearOscillators
from .ga import GA
from .genome import Genome, RealGenome, TreeGenome

__all__ += [
    "GA",
    "Cpg",
    "CpgCoupling",
    "Genome",
    "LeakyNetwork",
    "NonlinearOscillators",
    "RealGenome",
    "TreeGenome",
    "genome",
    "nonlinear",
    "oscillators",
]
