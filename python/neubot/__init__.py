"""neubot: simulate underwater modular robots (the Neubot thesis) and evolve how they swim.

The pipeline: a Robot (plain data) -> simulate() (one C++ call) -> Trajectory (NumPy arrays)
-> a fitness function (any Python callable).
"""

from importlib.metadata import version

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
from .environment import Light, Obstacle
from .parts import Joint, Module, Sensor
from .robot import Robot
from .scene import Scene
from .settings import Settings
from .simulation import simulate, simulate_many
from .trajectory import Event, Trajectory

__version__ = version("neubot")  # one source: pyproject.toml

__all__ = [
    "Command",
    "CpgController",
    "Event",
    "HomingController",
    "JetController",
    "Joint",
    "Light",
    "Module",
    "Obstacle",
    "Robot",
    "RotationController",
    "Scene",
    "ScheduleController",
    "Sensor",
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
from .genome import CpgRobotGenome, Genome, RealGenome, TreeGenome

__all__ += [
    "GA",
    "Cpg",
    "CpgCoupling",
    "CpgRobotGenome",
    "Genome",
    "LeakyNetwork",
    "NonlinearOscillators",
    "RealGenome",
    "TreeGenome",
    "genome",
    "nonlinear",
    "oscillators",
]
