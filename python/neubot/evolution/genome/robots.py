"""Genomes whose phenotype is a robot: evaluating one means simulating it, then scoring the trajectory.

SimulatedRobot does that part for every robot genome; subclasses only say how genes become a Robot.
  RobotGenome      a fixed-length real genome decoding to a robot; its subclasses:
  CpgRobotGenome   thesis ch. 10.3: coupled oscillators on a predefined structure.
  SineRobotGenome  thesis ch. 8: the sine baseline (amplitude, frequency, phase lag).
  TreeGenome       thesis ch. 11 (neubot.evolution.genome.tree): body and brain together.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from neubot import _core
from neubot.brains.oscillators import network_from_dict, network_to_dict, thesis_best
from neubot.brains.spreading import connection_classes, link_distances, spread
from neubot.evolution.genome.base import register
from neubot.evolution.genome.real import RealGenome
from neubot.model.controllers import CpgController, SineController
from neubot.model.robot import Robot
from neubot.sim.task import Task

_MAX_FEEDBACK_GAIN = _core.BOUNDS["max_feedback_gain"]


class RobotGenome(RealGenome):
    """A fixed-length real genome decoding to a Robot (subclasses implement robot(genes)); `operators`:
    RealGenome's (p_crossover, p_mutation, p_prune, sigma)."""

    base: Robot  # the robot the genes give a controller (subclasses set it, and `options`)
    options: dict

    def __init__(self, lower, upper, **operators):
        operators.setdefault("p_prune", 0.0)  # ch. 10.2: "the pruning operator is not useful and removed"
        super().__init__(lower=lower, upper=upper, **operators)

    def default_task(self) -> Task:
        """Ch. 8 and 10: 30 s episodes scored whole, sampled every second."""
        return Task()

    def to_config(self) -> dict:
        return {"kind": self.kind, "robot": self.base.to_dict(), **self.options, **self.operators()}

    @classmethod
    def from_config(cls, config: dict):
        config = dict(config)
        robot = config.pop("robot", None)
        if not isinstance(robot, dict):
            raise ValueError(f"a {cls.kind} genome needs its robot (a robot's JSON dict), got {robot!r}")
        return cls(Robot.from_dict(robot), **config)

    def decode(self, genes):
        return self.robot(self.check(genes))

    def robot(self, genes: np.ndarray):
        raise NotImplementedError


@register("cpg")
class CpgRobotGenome(RobotGenome):
    """Thesis ch. 10.3 on a given robot: genes = [BS_l, BS_r] in [0.2, 1.12], then per oscillator an offset
    in [-pi, pi] added to its setpoint and one projection range per internal connection of the oscillator
    in [0, max_range] (rounded to whole links). Length 2 + (1 + n_conn) n_osc, i.e. 2 + 9 n_osc for the
    Table 9.3 oscillator. Decodes to the robot with a CpgController whose couplings are the synaptic
    spreading (neubot.brains.spreading) of those ranges over the robot's link graph.

    oscillator: the unit network (default: Table 9.3, neubot.brains.oscillators.thesis_best()); mirror_half: its
    left-right symmetry (4 for the 8-neuron oscillator; None to give every synapse its own range).

    feedback=True (ch. 12's sensory feedback; the robot must have sensors, Robot.add_sensor): the genes
    end with n_drive x n_sensors gains in [-max_gain, max_gain], row-major, and the tonic drive follows the
    sensors, BS_d = clip(BS_d gene + sum_s gain[d, s] x_s, *drive_range) (CpgController), with light
    readings as shares of their sum unless feedback_normalise=False. Without it (the default) genome,
    decoding and runs are those of the thesis, bit for bit.
    """

    n_gains = 0  # no feedback genes

    def __init__(
        self,
        robot,
        max_range: int = 4,
        oscillator=None,
        mirror_half: int | None = 4,
        seed: int = 0,
        feedback: bool = False,
        max_gain: float = 1.0,
        feedback_normalise: bool = True,
        drive_range=None,
        **operators,
    ):
        if oscillator is None:
            oscillator = thesis_best()
        elif isinstance(oscillator, dict):  # as a run file's [genome] or a stored config gives it
            oscillator = network_from_dict(oscillator)
        elif not isinstance(oscillator, _core.LeakyNetwork):
            raise ValueError(f"oscillator must be a LeakyNetwork or its dict (network_to_dict), got {oscillator!r}")
        self.options = {
            "max_range": max_range,
            "oscillator": network_to_dict(oscillator),
            "mirror_half": mirror_half,
            "seed": seed,
            "feedback": feedback,
            "max_gain": max_gain,
            "feedback_normalise": feedback_normalise,
            "drive_range": None if drive_range is None else list(drive_range),
        }
        self.base = robot.with_controller(None)
        self.n_osc = len(robot.actuated_joints)
        if self.n_osc == 0:
            raise ValueError("the robot has no actuated joint to put an oscillator on")
        if not (isinstance(max_range, (int, np.integer)) and max_range >= 0):
            raise ValueError(f"max_range must be an integer >= 0, got {max_range!r}")
        self.max_range = int(max_range)
        self.template = CpgController.from_network(oscillator, self.n_osc, seed=seed)
        self.classes = connection_classes(np.reshape(self.template.weights, (len(self.template.tau),) * 2), mirror_half)
        self.distances = link_distances(self.n_osc, robot.links)
        per_osc = 1 + len(self.classes)
        lower = np.concatenate([[0.2, 0.2], np.tile([-np.pi] + [0.0] * len(self.classes), self.n_osc)])
        upper = np.concatenate([[1.12, 1.12], np.tile([np.pi] + [float(max_range)] * len(self.classes), self.n_osc)])
        self.per_osc = per_osc
        if feedback:
            if not robot.sensors:
                raise ValueError("feedback=True needs a robot with sensors (Robot.add_sensor)")
            if not (isinstance(max_gain, (int, float)) and 0 < max_gain <= _MAX_FEEDBACK_GAIN):
                raise ValueError(f"max_gain must be in (0, {_MAX_FEEDBACK_GAIN:g}], got {max_gain!r}")
            self.n_gains = len(self.template.drive) * len(robot.sensors)
            lower = np.concatenate([lower, np.full(self.n_gains, -float(max_gain))])
            upper = np.concatenate([upper, np.full(self.n_gains, float(max_gain))])
            self.template = replace(self.template, feedback_normalise=bool(feedback_normalise))
            if drive_range is not None:
                self.template = replace(self.template, drive_range=tuple(drive_range))
        super().__init__(lower, upper, **operators)

    def __len__(self) -> int:
        return self.size

    def split(self, genes):
        """(drive (2,), offsets (n_osc,), ranges (n_osc, n_conn) as integers)."""
        g = self.check(genes)
        block = g[2 : len(g) - self.n_gains].reshape(self.n_osc, self.per_osc)
        return g[:2], block[:, 0], np.rint(block[:, 1:]).astype(int)

    def gains(self, genes) -> np.ndarray:
        """The feedback gains, (n_drive, n_sensors); empty without feedback."""
        g = self.check(genes)
        return g[len(g) - self.n_gains :].reshape(len(self.template.drive), -1) if self.n_gains else np.zeros((0, 0))

    def robot(self, genes):
        drive, offsets, ranges = self.split(genes)
        controller = replace(
            self.template,
            drive=tuple(map(float, drive)),
            offsets=tuple(map(float, offsets)),
            couplings=tuple(spread(self.classes, self.distances, ranges)),
            feedback=tuple(float(x) for x in self.gains(genes).reshape(-1)),
        )
        return self.base.with_controller(controller)


@register("sine")
class SineRobotGenome(RobotGenome):
    """Thesis ch. 8: genes = [amplitude in [0, amplitude_max] rad, frequency in [0.2, 3] Hz, phase lag in
    [-pi, pi]] of a SineController on the given robot."""

    def __init__(self, robot, amplitude_max: float = 5.0, **operators):
        self.base = robot.with_controller(None)
        self.options = {"amplitude_max": amplitude_max}
        super().__init__([0.0, 0.2, -np.pi], [amplitude_max, 3.0, np.pi], **operators)

    def robot(self, genes):
        a, f, lag = (float(x) for x in genes)
        return self.base.with_controller(SineController(amplitude=a, frequency=f, phase_lag=lag))
