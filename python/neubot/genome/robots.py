"""Genomes whose phenotype is a robot: evaluating one means simulating it, then scoring the trajectory.

SimulatedRobot does that part for every robot genome; subclasses only say how genes become a Robot.
  RobotGenome      a fixed-length real genome decoding to a robot; its subclasses:
  CpgRobotGenome   thesis ch. 10.3: coupled oscillators on a predefined structure.
  SineRobotGenome  thesis ch. 8: the sine baseline (amplitude, frequency, phase lag).
  TreeGenome       thesis ch. 11 (neubot.genome.tree): body and brain together.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from .. import _core
from ..controllers import CpgController, SineController
from ..environment import Light, Obstacle, check_all
from ..settings import Settings
from ..spreading import connection_classes, link_distances, spread
from .base import Outcome, fitness_value
from .real import RealGenome

if TYPE_CHECKING:
    from ..robot import Robot

_MAX_FEEDBACK_GAIN = _core.BOUNDS["max_feedback_gain"]


class SimulatedRobot:
    """Evaluation by simulation: `evaluate` simulates `settle + duration` seconds and gives the fitness the
    part after `settle` (thesis ch. 11.3: 5 s of stabilisation, then 30 s), sampled every `sample_every` s.

    An episode that ends early (NaN, unstable, stacked) ranks below every episode that ran, whatever the
    fitness function: it scores -inf (the GA never prefers it; its history leaves it out). The thesis
    gives such robots 0, which is the same with its distance fitness (never negative) but would reward
    failing under Table 10.1's nos. 2-4, which are negative for most robots. With keep_intact (the
    default) a robot that loses a joint (its force passed jointForceLimit) counts as failed too, with
    status "broken": the thesis is silent on it, but otherwise the GA learns to shed modules.

    Episodes run among `lights` and `obstacles` (neubot.Light, neubot.Obstacle). With `light_trials`, a
    list of light lists, each evaluation is one episode per entry (the same obstacles), and the fitness is
    the mean over them (a robot that fails in one fails): e.g. a light on either side, so that steering
    towards it, not a lucky turn, is what scores. With `trials`, a list of (lights, obstacles) pairs
    (instead of lights, obstacles and light_trials), each episode also has its own obstacles: e.g. a course
    with a pillar between the start and that trial's light.
    """

    FAILED = -math.inf

    if TYPE_CHECKING:  # the genome class it is mixed into decodes

        def decode(self, genes) -> Robot: ...

    # Genomes pickled in stores before lights existed have none: they run in the dark.
    obstacles: tuple = ()
    light_trials: tuple = ((),)
    obstacle_trials: tuple | None = None  # one obstacle list per trial (trials=...), else `obstacles` for all

    def __init__(
        self,
        *,
        settings: Settings | None = None,
        duration: float = 30.0,
        settle: float = 0.0,
        sample_every: float = 1.0,
        keep_intact: bool = True,
        lights=(),
        obstacles=(),
        light_trials=None,
        trials=None,
        **rest,
    ):
        super().__init__(**rest)
        self.settings = settings if settings is not None else Settings()
        self.duration, self.settle, self.sample_every = float(duration), float(settle), float(sample_every)
        self.keep_intact = bool(keep_intact)
        self.obstacles = check_all(obstacles, Obstacle, "obstacles")
        if trials is not None:
            if lights or obstacles or light_trials is not None:
                raise ValueError("give trials=[(lights, obstacles), ...] or lights, obstacles, light_trials, not both")
            try:
                pairs = [tuple(t) for t in trials]
            except TypeError:
                pairs = []  # not a list of sequences: refused below
            if not pairs or any(len(t) != 2 for t in pairs):
                raise ValueError("trials must be a list of (lights, obstacles) pairs")
            self.light_trials = tuple(check_all(x, Light, f"trials[{k}] lights") for k, (x, _) in enumerate(pairs))
            self.obstacle_trials = tuple(
                check_all(x, Obstacle, f"trials[{k}] obstacles") for k, (_, x) in enumerate(pairs)
            )
        else:
            each = (lights,) if light_trials is None else tuple(light_trials)
            what = "lights" if light_trials is None else "light_trials[{}]"
            self.light_trials = tuple(check_all(t, Light, what.format(k)) for k, t in enumerate(each))
        if not self.light_trials:
            raise ValueError("light_trials must hold at least one list of lights")

    def simulate(self, genes, sample_every: float | None = None, trial: int = 0):
        """The full trajectory of these genes (settling time included) among the lights of `trial`, sampled
        every `sample_every` s (default: the genome's, what the fitness sees), and its obstacles."""
        from ..simulation import simulate

        return simulate(
            self.decode(genes),
            settings=self.settings,
            duration=self.settle + self.duration,
            sample_every=self.sample_every if sample_every is None else sample_every,
            lights=self.light_trials[trial],
            obstacles=self.obstacles if self.obstacle_trials is None else self.obstacle_trials[trial],
        )

    def assess(self, genes, fitness) -> Outcome:
        scores, speeds = [], []
        for trial in range(len(self.light_trials)):
            traj = self.simulate(genes, trial=trial)
            n = traj.robot.n_modules
            if not traj.ok:
                return Outcome(self.FAILED, traj.status, math.nan, n)
            scored = traj.after(self.settle)
            if self.keep_intact and any(e.kind == "joint_broken" for e in traj.events):
                return Outcome(self.FAILED, "broken", scored.speed_m_per_min, n)
            scores.append(fitness_value(fitness(scored)))
            speeds.append(scored.speed_m_per_min)
        return Outcome(float(np.mean(scores)), traj.status, float(np.mean(speeds)), n)

    def evaluate(self, genes, fitness) -> float:
        return self.assess(genes, fitness).fitness


class RobotGenome(SimulatedRobot, RealGenome):
    """A fixed-length real genome decoding to a Robot (subclasses implement robot(genes)), evaluated by
    simulation (SimulatedRobot: settle, duration, sample_every, keep_intact)."""

    def __init__(self, lower, upper, **options):
        """options: SimulatedRobot's (settings, duration, settle, ...) and RealGenome's operators."""
        options.setdefault("p_prune", 0.0)  # ch. 10.2: "the pruning operator is not useful and removed"
        super().__init__(lower=lower, upper=upper, **options)

    def decode(self, genes):
        return self.robot(self.check(genes))

    def robot(self, genes: np.ndarray):
        raise NotImplementedError


class CpgRobotGenome(RobotGenome):
    """Thesis ch. 10.3 on a given robot: genes = [BS_l, BS_r] in [0.2, 1.12], then per oscillator an offset
    in [-pi, pi] added to its setpoint and one projection range per internal connection of the oscillator
    in [0, max_range] (rounded to whole links). Length 2 + (1 + n_conn) n_osc, i.e. 2 + 9 n_osc for the
    Table 9.3 oscillator. Decodes to the robot with a CpgController whose couplings are the synaptic
    spreading (neubot.spreading) of those ranges over the robot's link graph.

    oscillator: the unit network (default: Table 9.3, neubot.oscillators.thesis_best()); mirror_half: its
    left-right symmetry (4 for the 8-neuron oscillator; None to give every synapse its own range).

    feedback=True (ch. 12's sensory feedback; the robot must have sensors, Robot.add_sensor): the genes
    end with n_drive x n_sensors gains in [-max_gain, max_gain], row-major, and the tonic drive follows the
    sensors, BS_d = clip(BS_d gene + sum_s gain[d, s] x_s, *drive_range) (CpgController), with light
    readings as shares of their sum unless feedback_normalise=False. Without it (the default) genome,
    decoding and runs are those of the thesis, bit for bit.
    """

    n_gains = 0  # no feedback genes (also for genomes pickled before they existed)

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
        **options,
    ):
        if oscillator is None:
            from ..oscillators import thesis_best

            oscillator = thesis_best()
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
        super().__init__(lower, upper, **options)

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


class SineRobotGenome(RobotGenome):
    """Thesis ch. 8: genes = [amplitude in [0, amplitude_max] rad, frequency in [0.2, 3] Hz, phase lag in
    [-pi, pi]] of a SineController on the given robot."""

    def __init__(self, robot, amplitude_max: float = 5.0, **options):
        self.base = robot.with_controller(None)
        super().__init__([0.0, 0.2, -np.pi], [amplitude_max, 3.0, np.pi], **options)

    def robot(self, genes):
        a, f, lag = (float(x) for x in genes)
        return self.base.with_controller(SineController(amplitude=a, frequency=f, phase_lag=lag))
