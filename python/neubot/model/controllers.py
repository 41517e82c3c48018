"""Controllers: plain data that the C++ core turns into setpoints for the actuated joints each step.

A controller here is a description (it pickles and goes to JSON); the stepping happens in C++. Each one
builds its own C++ spec (`to_spec`), so the simulation needs no list of kinds. The bounds of a field are
its C++ spec's (`_core.<Spec>.bounds`, from cpp/neubot/fields.hpp, which check_spec.cpp applies again):
checked here so that the message names the controller's field.
"""

from __future__ import annotations

import math
import sys
from dataclasses import asdict, dataclass
from typing import Any, Protocol

import numpy as np

from neubot import _core
from neubot._types import is_int, is_real
from neubot.model.polarity import POLARITIES, polarity_code

# The C++ CpgSpec's defaults (spec.hpp), written there once.
_CPG = _core.CpgSpec()


def _described(number: str, check: str, lo: float, hi: float) -> str:
    """What a value must be, in words: "finite real number >= 0", "integer in [-1, 1]" (check_spec.cpp's bounds)."""
    huge = sys.float_info.max
    if check == "any":
        return number
    if lo == -huge and hi == huge:
        return f"finite {number}"
    if hi == huge:
        return f"finite {number} {'>' if check == 'above' else '>='} {lo:g}"
    return f"{number} in {'(' if check == 'above' else '['}{lo:g}, {hi:g}]"


def _bounded(where: str, value, spec, field: str, integer: bool = False):
    """`value` (a number, or a sequence of them) as float(s), or int(s) if `integer`; ValueError naming
    `where` unless each is a number within the bounds the C++ spec class `spec` gives its `field` (any
    real number, NaN included, for a field the C++ line leaves unbounded)."""
    check, lo, hi = spec.bounds[field]
    many = isinstance(value, (tuple, list, np.ndarray))
    kind = is_int if integer else is_real
    for v in value if many else (value,):
        if check == "any":
            ok = kind(v)
        else:
            inside = kind(v) and (lo < v <= hi if check == "above" else lo <= v <= hi)
            ok = inside and (math.isfinite(v) or math.isinf(hi))
        if not ok:
            number = "integer" if integer else "real number"
            if many:
                what = "hold " + _described(number + "s", check, lo, hi)
            else:
                text = _described(number, check, lo, hi)
                what = f"be {'an' if text[0] in 'aeiou' else 'a'} {text}"
            raise ValueError(f"{where} must {what}, got {value!r}")
    cast = int if integer else float
    return tuple(cast(v) for v in value) if many else cast(value)


class Controller(Protocol):
    """What a robot's controller is: plain data that goes to JSON and builds its own C++ spec."""

    kind: str

    def to_dict(self) -> dict: ...

    def to_spec(self, n_actuated: int, settings) -> Any: ...


@dataclass(frozen=True)
class SineController:
    """The sine baseline of thesis ch. 8: a wave travelling along the actuated joints.

    setpoint_j(t) = offset + amplitude * sin(2 pi frequency t - j * phase_lag), for the j-th actuated joint
    in the robot's joint order. Angles in radians, frequency in Hz. The defaults swim the 6-module snake
    at 3.5 m/min (horizontal) with every joint intact under the default motor reading (per_step: a joint
    follows its setpoint): the second of the sweep of examples/sine_snake.py, as the first (1 rad, 0.8 Hz,
    lag 1.2: 3.65) is close to gaits that break joints (1.5 rad at 0.6 Hz; 1 rad at 0.8 Hz with a lag of
    2.5). Under the literal reading (a joint reaches a fifth of a 1 Hz setpoint's amplitude) the defaults
    before neubot 0.3, SineController(3.0, 1.0, 2.5), were the fastest (3.3 m/min).
    """

    amplitude: float = 1.0
    frequency: float = 0.6
    phase_lag: float = 2.0
    offset: float = 0.0
    ramp: float = 0.0  # [s]: the amplitude grows linearly from 0 over the first `ramp` seconds
    kind = "sine"

    def __post_init__(self):
        for name in _core.SineSpec.fields:  # the fields of SineSpec, by name
            _bounded(f"SineController.{name}", getattr(self, name), _core.SineSpec, name)

    def to_dict(self) -> dict:
        d = {"kind": self.kind, **asdict(self)}
        if not self.ramp:  # robots without a ramp keep their JSON (and the hashes of stores)
            del d["ramp"]
        return d

    def to_spec(self, n_actuated: int, settings):
        spec = _core.ControllerSpec()
        spec.kind = "sine"
        sine = _core.SineSpec()
        for name in _core.SineSpec.fields:
            setattr(sine, name, float(getattr(self, name)))
        spec.sine = sine
        return spec


def _plain_coupling(c) -> bool:
    # The common case, spelt out: a co-evolved robot's CPG holds some 200-1,000 couplings, and the general
    # test below cost a third of its decode.
    if type(c) is not tuple or len(c) != 5:
        return False
    a, b, d, e, w = c
    return (
        type(a) is int
        and type(b) is int
        and type(d) is int
        and type(e) is int
        and 0 <= a < 2**31
        and 0 <= b < 2**31
        and 0 <= d < 2**31
        and 0 <= e < 2**31
        and type(w) is float
    )


def _coupling(c) -> bool:
    return len(c) == 5 and all(is_int(i) and 0 <= i < 2**31 for i in c[:4]) and is_real(c[4])


def _floats(x) -> tuple:
    return tuple(float(v) for v in np.asarray(x, dtype=float).reshape(-1))


@dataclass(frozen=True)
class CpgController:
    """Coupled neural oscillators (thesis ch. 10, appendix A.3): one copy of a unit network per actuated
    joint, in joint order, coupled by `couplings`; joint k's setpoint is gain * output_k + offsets[k],
    output_k = x(M_l) - x(M_r) of oscillator k.

    The unit is stored as plain arrays (tau [s], bias, weights n x n with w[target, source], drive_weights
    n x n_drive) so that the controller pickles and goes to JSON. couplings: (from_osc, source, to_osc,
    target, weight) tuples, neurons numbered inside the unit. drive: the tonic levels (BS_l, BS_r) given to
    every oscillator. gain None: Settings.force (Table A.4, "usually 5"). dt: the network's RK4 step [s],
    None: Settings.cpg_dt (three steps a physics step by default). Build one with from_network().

    Sensory feedback (ch. 12's future work; cpp/neubot/controllers/sensory_drive.hpp): with `feedback`,
    n_drive x n_sensors gains row-major (the robot's sensors in Robot.sensors order), every step drive
    level d becomes clip(drive[d] + sum_s feedback[d, s] * x_s, *drive_range), x_s the reading of sensor
    s, or with feedback_normalise a light sensor's share of the sum of the light readings (direction, not
    distance). drive_range defaults to where the Table 9.3 oscillator oscillates (docs/oscillators.md).
    """

    tau: tuple
    bias: tuple
    weights: tuple
    drive_weights: tuple
    motoneurons: tuple = (_CPG.motor_left, _CPG.motor_right)
    couplings: tuple = ()
    drive: tuple = (1.0, 1.0)
    offsets: tuple = ()
    gain: float | None = None
    dt: float | None = None
    seed: int = 0
    feedback: tuple = ()
    feedback_normalise: bool = False
    drive_range: tuple = (_CPG.drive_min, _CPG.drive_max)
    kind = "cpg"

    def __post_init__(self):
        # What the C++ spec cannot hold would surface as pybind11's TypeError listing signatures: name the
        # field instead. (Sizes and ranges that depend on the network are checked by the C++ core.)
        for name in ("tau", "bias", "weights", "drive_weights", "drive", "offsets"):
            if not all(is_real(v) for v in getattr(self, name)):
                raise ValueError(f"CpgController.{name} must hold real numbers, got {getattr(self, name)!r}")
        n = len(self.tau)
        left_right = self.motoneurons
        if not (len(left_right) == 2 and all(is_int(m) and 0 <= m < n for m in left_right)):
            raise ValueError(f"CpgController.motoneurons must be two neuron indices in [0, {n}), got {left_right!r}")
        for c in self.couplings:
            if not (_plain_coupling(c) or _coupling(c)):
                raise ValueError(
                    "CpgController.couplings must be (from_osc, source, to_osc, target, weight) tuples of "
                    f"indices >= 0 and a real weight, got {c!r}"
                )
        if not (self.gain is None or is_real(self.gain)):
            raise ValueError(f"CpgController.gain must be None or a real number, got {self.gain!r}")
        if self.dt is not None:
            _bounded("CpgController.dt", self.dt, _core.CpgSpec, "dt")
        if not (is_int(self.seed) and 0 <= self.seed < 2**64):
            raise ValueError(f"CpgController.seed must be an integer in [0, 2**64), got {self.seed!r}")
        feedback = _bounded("CpgController.feedback", tuple(self.feedback), _core.CpgSpec, "feedback")
        if len(self.drive) and len(self.feedback) % len(self.drive):
            raise ValueError(
                f"CpgController.feedback: {len(self.feedback)} gains do not fill rows of {len(self.drive)} drive levels"
            )
        if len(self.drive_range) != 2:
            raise ValueError(f"CpgController.drive_range must be (low, high), got {self.drive_range!r}")
        lo, hi = _bounded("CpgController.drive_range", tuple(self.drive_range), _core.CpgSpec, "drive_min")
        if not lo <= hi:
            raise ValueError(
                f"CpgController.drive_range must be (low, high) with low <= high, got {self.drive_range!r}"
            )
        object.__setattr__(self, "feedback", feedback)
        object.__setattr__(self, "drive_range", (lo, hi))

    @classmethod
    def from_network(
        cls, network, n_oscillators: int, couplings=(), drive=(1.0, 1.0), offsets=None, gain=None, seed: int = 0
    ) -> CpgController:
        offsets = np.zeros(n_oscillators) if offsets is None else np.asarray(offsets, dtype=float)
        if offsets.shape != (n_oscillators,):
            raise ValueError(f"need one offset per oscillator ({n_oscillators}), got {offsets.shape}")
        motor = getattr(network, "motoneurons", None) or cls.motoneurons
        return cls(
            tau=_floats(network.tau),
            bias=_floats(network.bias),
            weights=_floats(network.weights),
            drive_weights=_floats(network.drive_weights),
            motoneurons=tuple(int(m) for m in motor),
            couplings=tuple((int(a), int(b), int(c), int(d), float(w)) for a, b, c, d, w in couplings),
            drive=_floats(drive),
            offsets=_floats(offsets),
            gain=None if gain is None else float(gain),
            seed=int(seed),
        )

    @property
    def n_oscillators(self) -> int:
        return len(self.offsets)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["couplings"] = [list(c) for c in self.couplings]
        if not self.feedback:  # a controller without feedback keeps its JSON (and the hashes of stores)
            for k in ("feedback", "feedback_normalise", "drive_range"):
                d.pop(k)
        return {"kind": self.kind, **{k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}}

    @classmethod
    def from_dict(cls, d: dict) -> CpgController:
        d = dict(d)
        d["couplings"] = tuple(tuple(c) for c in d.get("couplings", ()))
        for k in (
            "tau",
            "bias",
            "weights",
            "drive_weights",
            "motoneurons",
            "drive",
            "offsets",
            "feedback",
            "drive_range",
        ):
            if k in d:
                d[k] = tuple(d[k])
        return cls(**d)

    def cpg_spec(self, settings):
        """The C++ CpgSpec (gain None: Settings.force; dt None: Settings.cpg_dt)."""
        cpg = _core.CpgSpec()
        cpg.tau, cpg.bias = list(self.tau), list(self.bias)
        cpg.weights, cpg.drive_weights = list(self.weights), list(self.drive_weights)
        cpg.n_drive = len(self.drive_weights) // len(self.tau)
        cpg.motor_left, cpg.motor_right = self.motoneurons
        cpg.couplings = [_core.CpgCoupling(*c) for c in self.couplings]
        cpg.drive, cpg.offsets = list(self.drive), list(self.offsets)
        cpg.gain = settings.force if self.gain is None else self.gain
        cpg.dt, cpg.seed = settings.cpg_dt if self.dt is None else self.dt, self.seed
        cpg.feedback, cpg.feedback_normalise = list(self.feedback), self.feedback_normalise
        cpg.drive_min, cpg.drive_max = self.drive_range
        return cpg

    def to_spec(self, n_actuated: int, settings):
        if self.n_oscillators != n_actuated:
            raise ValueError(f"the CPG has {self.n_oscillators} oscillators for {n_actuated} actuated joints")
        spec = _core.ControllerSpec()
        spec.kind = "cpg"
        spec.cpg = self.cpg_spec(settings)
        return spec


@dataclass(frozen=True)
class RotationController:
    """Continuous rotation (thesis ch. 11.6, Table A.4's type_osc 3): actuated joint k turns in the sense
    directions[k] (+1 or -1: the sign of its hinge angle). A joint whose direction is 0 oscillates
    instead, driven by `cpg`, a CpgController with one oscillator per such joint in joint order: a robot
    mixing both kinds (ch. 12).

    drive: how a rotating joint is driven, since the thesis gives two readings (ROTATION_DRIVES):
      "speed"   (default) its setpoint advances at `speed` rad/s and its PID follows, as the text of 11.6
                says ("a controller which makes the motors turn at a given angular velocity"): one motor
                model for both kinds of joint, and the same speed whatever the robot's size;
      "torque"  its PID is off and `torque` N m acts on its two modules in opposite senses, as Table A.4
                defines rot_vel ("the magnitude of the torque applied on the module in direction of the
                hinge axis", 0.4); the water's drag sets the speed, which then depends on the body.
    Neither Table A.4 figure fixes the other: measured here, 0.4 N m turns a lone pair of modules at about
    25 rad/s relative to each other, where the table says "0.8 ~ PI/4 / second". The default speed is
    one turn per second (2 pi rad/s); docs/physics.md compares the readings.
    """

    directions: tuple
    speed: float = 2.0 * np.pi
    cpg: CpgController | None = None
    drive: str = "speed"
    torque: float = 0.4
    kind = "rotation"

    def __post_init__(self):
        whole = tuple(int(d) if is_real(d) and float(d).is_integer() else d for d in self.directions)  # 1.0: 1
        dirs = _bounded("RotationController.directions", whole, _core.RotationSpec, "directions", integer=True)
        object.__setattr__(self, "directions", dirs)
        oscillating = dirs.count(0)
        if oscillating and (self.cpg is None or self.cpg.n_oscillators != oscillating):
            have = "no CPG" if self.cpg is None else f"a CPG of {self.cpg.n_oscillators} oscillators"
            raise ValueError(f"{oscillating} joints have direction 0 (oscillating) but the controller has {have}")
        if not oscillating and self.cpg is not None:
            raise ValueError("a CPG is given but no joint has direction 0 (oscillating)")
        object.__setattr__(self, "speed", _bounded("RotationController.speed", self.speed, _core.RotationSpec, "speed"))
        if self.drive not in _core.ROTATION_DRIVES:
            raise ValueError(
                f"RotationController.drive must be one of {tuple(_core.ROTATION_DRIVES)}, got {self.drive!r}"
            )
        torque = _bounded("RotationController.torque", self.torque, _core.RotationSpec, "torque")
        object.__setattr__(self, "torque", torque)

    def to_dict(self) -> dict:
        d = {
            "kind": self.kind,
            "directions": list(self.directions),
            "speed": self.speed,
            "cpg": None if self.cpg is None else self.cpg.to_dict(),
        }
        if self.drive != "speed":  # left out at the default: robots saved before keep their JSON and hashes
            d.update(drive=self.drive, torque=self.torque)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> RotationController:
        cpg = d.get("cpg")
        if cpg is not None:
            cpg = dict(cpg)
            cpg.pop("kind", None)
            cpg = CpgController.from_dict(cpg)
        return cls(
            directions=tuple(d["directions"]),
            speed=d.get("speed", 2.0 * np.pi),
            cpg=cpg,
            drive=d.get("drive", "speed"),
            torque=d.get("torque", 0.4),
        )

    def to_spec(self, n_actuated: int, settings):
        if len(self.directions) != n_actuated:
            raise ValueError(
                f"the rotation controller has {len(self.directions)} directions for {n_actuated} actuated joints"
            )
        spec = _core.ControllerSpec()
        spec.kind = "rotation"
        rotation = _core.RotationSpec()
        rotation.speed = self.speed
        rotation.directions = list(self.directions)
        rotation.drive = self.drive
        rotation.torque = self.torque
        spec.rotation = rotation
        if self.cpg is not None:
            spec.cpg = self.cpg.cpg_spec(settings)
        return spec


N_JETS = len(_core.JETS)  # eight per module (ch. 3.1.2); the layout is docs/physics.md's table


def _thrusts(thrust) -> tuple:
    """Eight thrusts [N] from a sequence of eight or a {jet: thrust} mapping (the others 0)."""
    if isinstance(thrust, dict):
        by_jet = [0.0] * N_JETS
        for jet, v in thrust.items():
            if not (isinstance(jet, (int, np.integer)) and 0 <= jet < N_JETS):
                raise ValueError(f"jet {jet!r} does not exist (jets are 0 to {N_JETS - 1})")
            by_jet[jet] = v
        thrust = by_jet
    values = tuple(thrust) if isinstance(thrust, (list, tuple, np.ndarray)) else None
    if values is None or len(values) != N_JETS:
        raise ValueError(f"thrust must be {N_JETS} values (one per jet) or a {{jet: thrust}} mapping, got {thrust!r}")
    return tuple(
        _bounded(f"jet {jet}: thrust [N]", v, _core.ControllerSpec, "jet_thrust") for jet, v in enumerate(values)
    )


@dataclass(frozen=True)
class JetController:
    """Constant thrust on the eight water jets of every module (ch. 3.1.2), e.g. ``JetController({0: 0.02,
    1: 0.02})`` swims forward along the module's +x; joints hold. Thrusts [N] are clamped to
    Settings.jet_max_thrust; the jets are numbered as in docs/physics.md."""

    thrust: tuple = (0.0,) * 8
    kind = "jet"

    def __post_init__(self):
        object.__setattr__(self, "thrust", _thrusts(self.thrust))

    def to_dict(self) -> dict:
        return {"kind": self.kind, "thrust": list(self.thrust)}

    def to_spec(self, n_actuated: int, settings):
        spec = _core.ControllerSpec()
        spec.kind = "jet"
        spec.jet_thrust = list(self.thrust)
        return spec


@dataclass(frozen=True)
class Command:
    """One time-stamped command of a ScheduleController, applied at the step nearest `t` [s] and held:

    ``Command.thrust(t, module, value, jet=None)`` (jet None: all eight), ``Command.polarity(t, module,
    face, inner, outer)``, ``Command.release(t, module, face)`` (both rings repel: the face undocks and,
    with magnets on, pushes its neighbour away; ch. 6.4), ``Command.drive(t, gain)`` (the joints follow
    gain x the base controller's setpoints: 0 holds them still, 1 as given)."""

    t: float
    kind: str
    module: int
    face: int = 0
    jet: int | None = None
    value: float = 0.0
    inner: str = "attract"
    outer: str = "attract"

    def __post_init__(self):
        where = f"command at t = {self.t!r}"
        _bounded(f"{where}: t [s]", self.t, _core.Command, "t")
        if self.kind not in _core.COMMAND_KINDS:
            raise ValueError(f"{where}: kind must be one of {', '.join(_core.COMMAND_KINDS)}, got {self.kind!r}")
        for name in ("module", "face"):
            if not is_int(getattr(self, name)):
                raise ValueError(f"{where}: {name} must be an integer, got {getattr(self, name)!r}")
        if self.jet is not None:  # None: all, -1 in C++
            _bounded(f"{where}: jet (None: all)", self.jet, _core.Command, "jet", integer=True)
        lo = -math.inf if self.kind == "drive" else 0.0
        if not (isinstance(self.value, (int, float)) and math.isfinite(self.value) and self.value >= lo):
            what = (
                "drive must be a finite number" if self.kind == "drive" else "thrust must be a finite number >= 0 [N]"
            )
            raise ValueError(f"{where}: {what}, got {self.value!r}")
        polarity_code(self.inner, f"{where}: inner ring")
        polarity_code(self.outer, f"{where}: outer ring")

    @classmethod
    def thrust(cls, t, module, value, jet=None) -> Command:
        return cls(float(t), "thrust", module, jet=jet, value=float(value))

    @classmethod
    def polarity(cls, t, module, face, inner="attract", outer="attract") -> Command:
        return cls(float(t), "polarity", module, face, inner=inner, outer=outer)

    @classmethod
    def release(cls, t, module, face) -> Command:
        return cls(float(t), "release", module, face)

    @classmethod
    def drive(cls, t, gain) -> Command:
        return cls(float(t), "drive", 0, value=float(gain))

    def to_core(self):
        c = _core.Command()
        c.t, c.kind, c.module, c.face = float(self.t), self.kind, int(self.module), int(self.face)
        c.jet = -1 if self.jet is None else int(self.jet)
        c.value = float(self.value)
        c.inner, c.outer = POLARITIES[self.inner], POLARITIES[self.outer]
        return c


@dataclass(frozen=True)
class ScheduleController:
    """Time-stamped commands run in C++ (Command: jet thrusts, polarities, releases, drive), while `base`
    (a Sine-, Cpg- or RotationController, or None: hold) drives the joints; a sine base also drives the
    joints its robot docks during the run (the wave goes on along them). Commands are kept in time order
    (those at the same time in the order given). Module and face indices are checked against the robot
    when it is simulated."""

    commands: tuple | list
    base: Any = None  # a joint controller (its to_spec and to_dict), or None
    kind = "schedule"

    def __post_init__(self):
        commands = tuple(self.commands)
        for c in commands:
            if not isinstance(c, Command):
                raise TypeError(f"commands must be neubot.Command objects, got {type(c).__name__}")
        if self.base is not None and getattr(self.base, "kind", None) not in ("sine", "cpg", "rotation"):
            raise ValueError(f"base must be a Sine-, Cpg- or RotationController or None, got {self.base!r}")
        object.__setattr__(self, "commands", tuple(sorted(commands, key=lambda c: c.t)))

    def to_dict(self) -> dict:
        return {
            "kind": self.kind,
            "commands": [asdict(c) for c in self.commands],
            "base": None if self.base is None else self.base.to_dict(),
        }

    @classmethod
    def from_dict(cls, d: dict) -> ScheduleController:
        return cls(tuple(Command(**c) for c in d["commands"]), controller_from_dict(d.get("base")))

    def to_spec(self, n_actuated: int, settings):
        spec = self.base.to_spec(n_actuated, settings) if self.base is not None else _core.ControllerSpec()
        spec.base, spec.kind = spec.kind, "schedule"
        spec.commands = [c.to_core() for c in self.commands]
        return spec


@dataclass(frozen=True)
class HomingController:
    """A lone module steering itself on its jets, in C++ (cpp/neubot/controllers/homing_controller.hpp).

    target "pose": to `position` [m] with its +x axis at `yaw` [rad]; its polarities are left as they
    are. target "face": docks its face 0 onto the nearest free face of another module within `range` [m]
    whose magnets attract (and which is horizontal and, if `faces` is given, one of those faces), going
    round that face's module if it is not in front of it. Until `start` [s] it idles with its magnets
    neutral; then its face 0's inner ring attracts and outer ring repels (two homing modules do not dock
    to each other) and the other faces are neutral; once docked it stops its jets and its face `offer`
    (None: none) attracts by its inner ring: the target of the next module (selective self-assembly).
    Gains: kp [N/m], kd [N s/m] on the position, kp_yaw [N m/rad], kd_yaw [N m s/rad] on the heading.
    Every module of the robot it drives is steered alike (give each lone module its own).
    """

    target: str = "face"
    position: tuple = (0.0, 0.0, 0.0)
    yaw: float = 0.0
    faces: tuple = ()
    range: float = 2.0
    start: float = 0.0
    offer: int | None = 1
    kp: float = _core.HomingSpec.defaults["kp"]
    kd: float = _core.HomingSpec.defaults["kd"]
    kp_yaw: float = _core.HomingSpec.defaults["kp_yaw"]
    kd_yaw: float = _core.HomingSpec.defaults["kd_yaw"]
    kind = "homing"

    def __post_init__(self):
        if self.target not in _core.HOMING_TARGETS:
            raise ValueError(f"target must be one of {', '.join(_core.HOMING_TARGETS)}, got {self.target!r}")
        pos = tuple(self.position)
        if len(pos) != 3:
            raise ValueError(f"position must be 3 numbers [m], got {self.position!r}")
        spec = _core.HomingSpec
        object.__setattr__(self, "position", _bounded("HomingController.position", pos, spec, "position"))
        faces = _bounded("HomingController.faces (Fig. 11.2)", tuple(self.faces), spec, "target_faces", integer=True)
        object.__setattr__(self, "faces", faces)
        if self.offer is not None and self.offer not in (1, 2, 3, 4, 5):
            raise ValueError(f"offer must be a face 1 to 5 (face 0 docks) or None, got {self.offer!r}")
        for name in ("yaw", "range", "start", "kp", "kd", "kp_yaw", "kd_yaw"):
            object.__setattr__(self, name, _bounded(f"HomingController.{name}", getattr(self, name), spec, name))

    def to_dict(self) -> dict:
        d = asdict(self)
        return {"kind": self.kind, **{k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}}

    def to_spec(self, n_actuated: int, settings):
        spec = _core.ControllerSpec()
        spec.kind = "homing"
        h = _core.HomingSpec()
        h.target, h.position, h.yaw, h.target_faces = self.target, list(self.position), self.yaw, list(self.faces)
        h.range, h.start = self.range, self.start
        h.offer = -1 if self.offer is None else int(self.offer)
        h.kp, h.kd, h.kp_yaw, h.kd_yaw = self.kp, self.kd, self.kp_yaw, self.kd_yaw
        spec.homing = h
        return spec


@dataclass(frozen=True)
class SceneControllers:
    """The controllers of a Scene's parts (None: hold), each on its own consecutive modules and actuated
    joints, as nb.Scene builds it; run in C++ as one controller."""

    parts: tuple[Any, ...]  # controllers (each with to_spec and to_dict), or None
    modules: tuple  # modules per part
    actuated: tuple  # actuated joints per part
    kind = "scene"

    def to_dict(self) -> dict:
        return {
            "kind": self.kind,
            "parts": [None if c is None else c.to_dict() for c in self.parts],
            "modules": list(self.modules),
            "actuated": list(self.actuated),
        }

    @classmethod
    def from_dict(cls, d: dict) -> SceneControllers:
        return cls(tuple(controller_from_dict(c) for c in d["parts"]), tuple(d["modules"]), tuple(d["actuated"]))

    def to_spec(self, n_actuated: int, settings):
        spec = _core.ControllerSpec()
        spec.kind = "scene"
        spec.parts = [
            _core.ControllerSpec() if c is None else c.to_spec(n, settings) for c, n in zip(self.parts, self.actuated)
        ]
        spec.part_modules, spec.part_actuated = list(self.modules), list(self.actuated)
        return spec


_KINDS = {
    "sine": SineController,
    "cpg": CpgController,
    "rotation": RotationController,
    "jet": JetController,
    "schedule": ScheduleController,
    "homing": HomingController,
    "scene": SceneControllers,
}


def controller_from_dict(d: dict | None):
    if d is None:
        return None
    d = dict(d)
    kind = d.pop("kind", None)
    if kind not in _KINDS:
        raise ValueError(f"unknown controller kind {kind!r}; known: {sorted(_KINDS)}")
    cls = _KINDS[kind]
    return cls.from_dict(d) if hasattr(cls, "from_dict") else cls(**d)


def register_controller(kind: str, cls) -> None:
    """Make a controller class known to controller_from_dict (used by JSON loading)."""
    _KINDS[kind] = cls
