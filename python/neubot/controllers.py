"""Controllers: plain data that the C++ core turns into setpoints for the actuated joints each step.

A controller here is a description (it pickles and goes to JSON); the stepping happens in C++. Each one
builds its own C++ spec (`to_spec`), so the simulation needs no list of kinds.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from . import _core
from ._types import is_int, is_real

# The C++ CpgSpec's defaults (spec.hpp), written there once.
_CPG = _core.CpgSpec()


@dataclass(frozen=True)
class SineController:
    """The sine baseline of thesis ch. 8: a wave travelling along the actuated joints.

    setpoint_j(t) = offset + amplitude * sin(2 pi frequency t - j * phase_lag), for the j-th actuated joint
    in the robot's joint order. Angles in radians, frequency in Hz. The defaults are the fastest of the
    sweep in examples/sine_snake.py on the 6-module snake (3.3 m/min): the thesis's PID is soft, so a
    joint reaches only about a fifth of a 1 Hz setpoint's amplitude.
    """

    amplitude: float = 3.0
    frequency: float = 1.0
    phase_lag: float = 2.5
    offset: float = 0.0
    kind = "sine"

    def __post_init__(self):
        for name in ("amplitude", "frequency", "phase_lag", "offset"):
            if not is_real(getattr(self, name)):
                raise ValueError(f"SineController.{name} must be a real number, got {getattr(self, name)!r}")

    def to_dict(self) -> dict:
        return {"kind": self.kind, **asdict(self)}

    def to_spec(self, n_actuated: int, settings):
        spec = _core.ControllerSpec()
        spec.kind = "sine"
        sine = _core.SineSpec()
        for name in ("amplitude", "frequency", "phase_lag", "offset"):
            setattr(sine, name, float(getattr(self, name)))
        spec.sine = sine
        return spec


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
    every oscillator. gain None: Settings.force (Table A.4, "usually 5"). Build one with from_network().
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
    dt: float = _CPG.dt
    seed: int = 0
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
            if not (len(c) == 5 and all(is_int(i) and 0 <= i < 2**31 for i in c[:4]) and is_real(c[4])):
                raise ValueError(
                    "CpgController.couplings must be (from_osc, source, to_osc, target, weight) tuples of "
                    f"indices >= 0 and a real weight, got {c!r}"
                )
        if not (self.gain is None or is_real(self.gain)):
            raise ValueError(f"CpgController.gain must be None or a real number, got {self.gain!r}")
        if not (is_real(self.dt) and self.dt > 0):
            raise ValueError(f"CpgController.dt must be a real number > 0 [s], got {self.dt!r}")
        if not (is_int(self.seed) and 0 <= self.seed < 2**64):
            raise ValueError(f"CpgController.seed must be an integer in [0, 2**64), got {self.seed!r}")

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
        return {"kind": self.kind, **{k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}}

    @classmethod
    def from_dict(cls, d: dict) -> CpgController:
        d = dict(d)
        d["couplings"] = tuple(tuple(c) for c in d.get("couplings", ()))
        for k in ("tau", "bias", "weights", "drive_weights", "motoneurons", "drive", "offsets"):
            if k in d:
                d[k] = tuple(d[k])
        return cls(**d)

    def cpg_spec(self, settings):
        """The C++ CpgSpec (gain None: Settings.force)."""
        cpg = _core.CpgSpec()
        cpg.tau, cpg.bias = list(self.tau), list(self.bias)
        cpg.weights, cpg.drive_weights = list(self.weights), list(self.drive_weights)
        cpg.n_drive = len(self.drive_weights) // len(self.tau)
        cpg.motor_left, cpg.motor_right = self.motoneurons
        cpg.couplings = [_core.CpgCoupling(*c) for c in self.couplings]
        cpg.drive, cpg.offsets = list(self.drive), list(self.offsets)
        cpg.gain = settings.force if self.gain is None else self.gain
        cpg.dt, cpg.seed = self.dt, self.seed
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
    """Continuous rotation (thesis ch. 11.6, Table A.4's type_osc 3): actuated joint k turns at constant
    speed in the sense directions[k] (+1 or -1: the sign of its hinge angle), its setpoint advancing at
    `speed` rad/s and its PID following. A joint whose direction is 0 oscillates instead, driven by `cpg`,
    a CpgController with one oscillator per such joint in joint order: a robot mixing both kinds (ch. 12).

    Speed, not torque: Table A.4 defines rot_vel as "the magnitude of the torque" (0.4 N m, applied in
    opposite senses on the two modules) and then says it makes "0.8 ~ PI/4 / second"; the text of 11.6
    speaks of "a controller which makes the motors turn at a given angular velocity", and the thesis found
    that changing it changed the robot's speed. We drive a speed, through the same PID as oscillating
    joints, so that one motor model serves both kinds of joint and the speed is what the genome's robot
    gets whatever its size. Neither Table A.4 figure fixes it: measured here, 0.4 N m turns a lone pair
    of modules at 25 rad/s relative to each other, while 0.8 rad/s moves evolved propellers at about
    0.5 m/min. The default is one turn per second (2 pi rad/s).
    """

    directions: tuple
    speed: float = 2.0 * np.pi
    cpg: CpgController | None = None
    kind = "rotation"

    def __post_init__(self):
        dirs = tuple(int(d) for d in self.directions)
        if any(d not in (-1, 0, 1) for d in dirs) or any(d != float(e) for d, e in zip(dirs, self.directions)):
            raise ValueError(f"directions must each be -1, 0 or 1, got {self.directions!r}")
        object.__setattr__(self, "directions", dirs)
        oscillating = dirs.count(0)
        if oscillating and (self.cpg is None or self.cpg.n_oscillators != oscillating):
            have = "no CPG" if self.cpg is None else f"a CPG of {self.cpg.n_oscillators} oscillators"
            raise ValueError(f"{oscillating} joints have direction 0 (oscillating) but the controller has {have}")
        if not oscillating and self.cpg is not None:
            raise ValueError("a CPG is given but no joint has direction 0 (oscillating)")
        if not (isinstance(self.speed, (int, float)) and np.isfinite(self.speed)):
            raise ValueError(f"speed must be a finite number [rad/s], got {self.speed!r}")
        object.__setattr__(self, "speed", float(self.speed))

    def to_dict(self) -> dict:
        return {
            "kind": self.kind,
            "directions": list(self.directions),
            "speed": self.speed,
            "cpg": None if self.cpg is None else self.cpg.to_dict(),
        }

    @classmethod
    def from_dict(cls, d: dict) -> RotationController:
        cpg = d.get("cpg")
        if cpg is not None:
            cpg = dict(cpg)
            cpg.pop("kind", None)
            cpg = CpgController.from_dict(cpg)
        return cls(directions=tuple(d["directions"]), speed=d.get("speed", 2.0 * np.pi), cpg=cpg)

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
        spec.rotation = rotation
        if self.cpg is not None:
            spec.cpg = self.cpg.cpg_spec(settings)
        return spec


_KINDS = {"sine": SineController, "cpg": CpgController, "rotation": RotationController}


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
