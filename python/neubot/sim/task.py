"""How a robot is evaluated: the episode conditions of an experiment, kept apart from the genome.

A Task is plain data: the settings, how long an episode lasts and which part of it is scored, how often
it is sampled, the trials (each one episode among its own lights and obstacles), and what happens to a
robot that breaks a joint. `Task.evaluate(robot, fitness)` runs the trials in turn, stopping at the first
whose outcome is fixed, and gives an Outcome; the GA calls it for every individual (as Revolve2 keeps
its evaluator apart from its reproducer), so a genome says only how robots are represented, varied and
decoded.

Scoring (thesis ch. 11.3): each episode runs `settle + duration` seconds and the fitness reads the part
after `settle` (5 s of stabilisation, then 30 s, in ch. 11). An episode that ends early (NaN, unstable,
stacked) ranks below every episode that ran, whatever the fitness function: it scores -inf (the GA never
prefers it; its history leaves it out). The thesis gives such robots 0, which is the same with its
distance fitness (never negative) but would reward failing under Table 10.1's nos. 2-4, which are
negative for most robots. With several trials the fitness is the mean over them, and a robot that fails
in one fails.

Broken joints (a joint whose constraint force passed jointForceLimit), `broken` (the thesis never says
what it did; each reading is measured in docs/coevolution.md, which says why the default is what it is):
  "unbreakable"  joints do not break (the episodes run with joint_force_limit = inf): the default since
                 neubot 0.4, the only policy under which co-evolution reaches ch. 11's 9-11 m/min
  "fail"         the robot fails, status "broken" (the default before 0.4; tasks stored without a policy
                 read it): otherwise the GA learns to shed modules; its episode ends when the joint
                 breaks (simulate's end_when_broken), as the rest could not change its score
  "pieces"       the robot goes on in pieces and the fitness scores what it does
Whatever the policy, Outcome.broken (and the run store) says whether a joint broke (never, unbreakable).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from neubot._types import is_finite_real, is_real
from neubot.model.environment import Light, Obstacle, check_all
from neubot.model.settings import Settings
from neubot.sim.simulation import simulate
from neubot.sim.trajectory import Trajectory

BROKEN = ("unbreakable", "fail", "pieces")
FAILED = -math.inf  # the fitness of an episode that failed (see the module's docs)


def fitness_value(value) -> float:
    """A fitness function's result as a float; TypeError for anything but a real number (a str, None, an
    array, a bool). NaN and infinities pass: the GA ranks them last (see neubot.evolution.ga)."""
    if not is_real(value):
        raise TypeError(f"the fitness function returned {value!r} ({type(value).__name__}), not a real number")
    return float(value)


@dataclass(frozen=True)
class Outcome:
    """What one evaluation gave: the fitness, and for robots what the episode did (for the run store)."""

    fitness: float
    status: str = "ok"  # the episode's status ("ok", "stacked", "nan", "unstable", "broken")
    speed: float = math.nan  # net 3-D speed of the centre of mass over the scored part [m/min]
    modules: int = 0  # modules of the robot (0: not a robot)
    speed_xy: float = math.nan  # net horizontal speed of the centre of mass [m/min]
    path_speed: float = math.nan  # path length of the centre of mass per minute [m/min]
    head_speed: float = math.nan  # path length of module 0 per minute [m/min]
    broken: bool = False  # a joint broke (whatever the task's policy)


@dataclass(frozen=True)
class Trial:
    """One episode of an evaluation: the lights (neubot.Light) and obstacles (neubot.Obstacle) it runs among."""

    lights: tuple = ()
    obstacles: tuple = ()

    def __post_init__(self):
        object.__setattr__(self, "lights", check_all(self.lights, Light, "Trial lights"))
        object.__setattr__(self, "obstacles", check_all(self.obstacles, Obstacle, "Trial obstacles"))

    def to_dict(self) -> dict:
        return {"lights": [x.to_dict() for x in self.lights], "obstacles": [x.to_dict() for x in self.obstacles]}

    @classmethod
    def from_dict(cls, d: dict) -> Trial:
        return cls(tuple(Light(**x) for x in d.get("lights", ())), tuple(Obstacle(**x) for x in d.get("obstacles", ())))


@dataclass(frozen=True)
class Task:
    """Task(settings=Settings(), duration=30.0, settle=0.0, sample_every=1.0, trials=(Trial(),), broken="unbreakable")

    settings: the physics (neubot.Settings); duration: the scored seconds of each episode, after `settle`
    seconds that are simulated but not scored; sample_every: seconds between the samples the fitness
    reads; trials: one episode each (nb.Trial(lights, obstacles)); broken: "unbreakable", "fail" or
    "pieces" (see the module's docs); max_seconds: a wall-clock budget per episode (None: none), for searches that may
    meet robots too costly to simulate: an episode past it fails with status "over_budget", which depends
    on the machine's speed (so a run that hits it is no longer reproducible bit for bit elsewhere).
    Task.of(lights=..., obstacles=...) builds the one-trial task.
    """

    settings: Settings = field(default_factory=Settings)
    duration: float = 30.0
    settle: float = 0.0
    sample_every: float = 1.0
    trials: tuple = (Trial(),)
    broken: str = "unbreakable"
    max_seconds: float | None = None

    def __post_init__(self):
        if not isinstance(self.settings, Settings):
            raise TypeError(f"Task.settings must be a neubot.Settings, got {type(self.settings).__name__}")
        for name, lo, strict in (("duration", 0.0, False), ("settle", 0.0, False), ("sample_every", 0.0, True)):
            v = getattr(self, name)
            if not (is_finite_real(v) and (v > lo if strict else v >= lo)):
                raise ValueError(f"Task.{name} must be a finite number {'>' if strict else '>='} {lo:g}, got {v!r}")
            object.__setattr__(self, name, float(v))
        trials = check_all(self.trials, Trial, "Task.trials")
        if not trials:
            raise ValueError("Task.trials must hold at least one nb.Trial(lights, obstacles)")
        object.__setattr__(self, "trials", trials)
        if self.broken not in BROKEN:
            raise ValueError(f"Task.broken must be one of {BROKEN}, got {self.broken!r}")
        if self.max_seconds is not None:
            if not (is_finite_real(self.max_seconds) and self.max_seconds > 0):
                raise ValueError(f"Task.max_seconds must be None or a finite number > 0, got {self.max_seconds!r}")
            object.__setattr__(self, "max_seconds", float(self.max_seconds))

    @classmethod
    def of(cls, lights=(), obstacles=(), **options) -> Task:
        """The task of one trial among `lights` and `obstacles`."""
        return cls(trials=(Trial(lights, obstacles),), **options)  # Trial checks and names what is wrong

    def replace(self, **changes) -> Task:
        return dataclasses.replace(self, **changes)

    @property
    def physics(self) -> Settings:
        """The settings the episodes run with: the task's, with unbreakable joints if `broken` says so."""
        if self.broken == "unbreakable":
            return self.settings.replace(joint_force_limit=math.inf)
        return self.settings

    def simulate(self, robot, trial: int = 0, sample_every: float | None = None) -> Trajectory:
        """The whole episode of `trial` (settling included), sampled every `sample_every` s (default: the
        task's, what the fitness sees)."""
        t = self.trials[trial]
        return simulate(
            robot,
            self.physics,
            self.settle + self.duration,
            self.sample_every if sample_every is None else sample_every,
            t.lights,
            t.obstacles,
        )

    def scored(self, trajectory: Trajectory) -> Trajectory:
        """The part of an episode the fitness reads: after `settle`."""
        return trajectory.after(self.settle)

    def evaluate(self, robot, fitness) -> Outcome:
        """Run the trials in turn (on this thread) and score them with `fitness`(trajectory). An outcome
        that is fixed ends the evaluation at once: a failed trial leaves the others unrun, and under the
        "fail" policy the episode ends when a joint breaks (status "broken")."""
        scores, speeds = [], []
        broke = False
        for trial in self.trials:
            traj = simulate(
                robot,
                self.physics,
                self.settle + self.duration,
                self.sample_every,
                trial.lights,
                trial.obstacles,
                end_when_broken=self.broken == "fail",
                max_seconds=self.max_seconds,
            )
            ran = traj.robot  # the robot that ran: a Scene runs as its to_robot()
            n = ran.n_modules if ran is not None else robot.n_modules
            broke = broke or any(e.kind == "joint_broken" for e in traj.events)
            if not traj.ok:
                return Outcome(FAILED, traj.status, math.nan, n, broken=broke)
            scored = self.scored(traj)  # under "fail", a break has ended the episode as "broken" above
            scores.append(fitness_value(fitness(scored)))
            speeds.append(scored.speeds())
        mean = {k: float(np.mean([s[k] for s in speeds])) for k in speeds[0]}
        return Outcome(float(np.mean(scores)), traj.status, modules=n, broken=broke, **mean)

    # --- plain data (run stores keep it as JSON) --------------------------------------------------
    def to_dict(self) -> dict:
        return {
            "settings": dataclasses.asdict(self.settings),
            "duration": self.duration,
            "settle": self.settle,
            "sample_every": self.sample_every,
            "trials": [t.to_dict() for t in self.trials],
            "broken": self.broken,
            **({} if self.max_seconds is None else {"max_seconds": self.max_seconds}),  # earlier tasks: as they were
        }

    @classmethod
    def from_dict(cls, d: dict) -> Task:
        d = dict(d)
        # Tasks stored before Settings.motor existed ran the literal reading, the default until 0.3; a task
        # stored without a broken-joint policy ran "fail", the default until 0.4.
        d["settings"] = Settings(**{"motor": "literal", **d.get("settings", {})})
        d.setdefault("broken", "fail")
        d["trials"] = tuple(Trial.from_dict(t) for t in d.get("trials", [{}]))
        return cls(**d)
