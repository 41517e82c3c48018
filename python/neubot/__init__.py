"""neubot: simulate underwater modular robots (the Neubot thesis) and evolve how they swim.

The pipeline: a Robot (plain data) -> simulate() (one C++ call) -> Trajectory (NumPy arrays)
-> a fitness function (any Python callable).
"""

import importlib as _importlib
import sys as _sys
from importlib.metadata import version

from neubot.model import structures
from neubot.model.controllers import (
    Command,
    CpgController,
    HomingController,
    JetController,
    RotationController,
    ScheduleController,
    SineController,
)
from neubot.model.environment import Light, Obstacle
from neubot.model.parts import Joint, Module, Sensor
from neubot.model.robot import Robot
from neubot.model.scene import Scene
from neubot.model.settings import Settings
from neubot.sim import fitness
from neubot.sim.simulation import simulate, simulate_many
from neubot.sim.task import Outcome, Task, Trial
from neubot.sim.trajectory import Event, Trajectory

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
    "Outcome",
    "Robot",
    "RotationController",
    "Scene",
    "ScheduleController",
    "Sensor",
    "Settings",
    "SineController",
    "Task",
    "Trajectory",
    "Trial",
    "fitness",
    "simulate",
    "simulate_many",
    "structures",
]

# neural oscillators and GA
from neubot._core import Cpg, CpgCoupling, LeakyNetwork, NonlinearOscillators
from neubot.brains import nonlinear, oscillators
from neubot.evolution import genome
from neubot.evolution.ga import GA
from neubot.evolution.genome import (
    CpgRobotGenome,
    Genome,
    RealGenome,
    SineRobotGenome,
    TreeGenome,
    TreeOperators,
    TreeRotation,
)
from neubot.evolution.learning import Learning
from neubot.evolution.map_elites import MapElites

__all__ += [
    "GA",
    "Cpg",
    "CpgCoupling",
    "CpgRobotGenome",
    "Genome",
    "LeakyNetwork",
    "Learning",
    "MapElites",
    "NonlinearOscillators",
    "RealGenome",
    "SineRobotGenome",
    "TreeGenome",
    "TreeOperators",
    "TreeRotation",
    "genome",
    "nonlinear",
    "oscillators",
]

# Where modules lived before the package was grouped by job: `import neubot.store`, `from neubot.genome.tree
# import shape` and pickles that name these paths keep working.
_MOVED = {
    "assembly": "model.assembly",
    "controllers": "model.controllers",
    "environment": "model.environment",
    "geometry": "model.geometry",
    "parts": "model.parts",
    "polarity": "model.polarity",
    "robot": "model.robot",
    "scene": "model.scene",
    "settings": "model.settings",
    "structures": "model.structures",
    "episode_spec": "sim.episode_spec",
    "fitness": "sim.fitness",
    "simulation": "sim.simulation",
    "trajectory": "sim.trajectory",
    "nonlinear": "brains.nonlinear",
    "oscillators": "brains.oscillators",
    "spreading": "brains.spreading",
    "ga": "evolution.ga",
    "genome": "evolution.genome",
    "genome.base": "evolution.genome.base",
    "genome.real": "evolution.genome.real",
    "genome.robots": "evolution.genome.robots",
    "genome.tree": "evolution.genome.tree",
    "store": "evolution.store",
}
for _old, _new in _MOVED.items():
    _sys.modules[f"{__name__}.{_old}"] = _importlib.import_module(f"{__name__}.{_new}")
    if "." not in _old and _old not in globals():  # `import neubot.store; neubot.store.RunStore` too
        globals()[_old] = _sys.modules[f"{__name__}.{_old}"]


def __getattr__(name: str):
    # `nb.viz.show(...)` without `from neubot import viz` first; neubot.viz loads no plotting library until a
    # view is made, so `import neubot` stays light.
    if name == "viz":
        return _importlib.import_module(f"{__name__}.viz")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
