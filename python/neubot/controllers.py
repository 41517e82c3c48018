"""Controllers: plain data that the C++ core turns into setpoints for the actuated joints each step.

A controller here is a description (it pickles and goes to JSON); the stepping happens in C++.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np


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

    def to_dict(self) -> dict:
        return {"kind": self.kind, **asdict(self)}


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
    motoneurons: tuple = (0, 4)
    couplings: tuple = ()
    drive: tuple = (1.0, 1.0)
    offsets: tuple = ()
    gain: float | None = None
    dt: float = 0.0025
    seed: int = 0
    kind = "cpg"

    @classmethod
    def from_network(cls, network, n_oscillators: int, couplings=(), drive=(1.0, 1.0), offsets=None,
                     gain=None, seed: int = 0) -> "CpgController":
        offsets = np.zeros(n_oscillators) if offsets is None else np.asarray(offsets, dtype=float)
        if offsets.shape != (n_oscillators,):
            raise ValueError(f"need one offset per oscillator ({n_oscillators}), got {offsets.shape}")
        motor = getattr(network, "motoneurons", None) or (0, 4)
        return cls(tau=_floats(network.tau), bias=_floats(network.bias), weights=_floats(network.weights),
                   drive_weights=_floats(network.drive_weights), motoneurons=tuple(int(m) for m in motor),
                   couplings=tuple((int(a), int(b), int(c), int(d), float(w)) for a, b, c, d, w in couplings),
                   drive=_floats(drive), offsets=_floats(offsets), gain=None if gain is None else float(gain),
                   seed=int(seed))

    @property
    def n_oscillators(self) -> int:
        return len(self.offsets)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["couplings"] = [list(c) for c in self.couplings]
        return {"kind": self.kind, **{k: list(v) if isinstance(v, tuple) else v for k, v in d.items()}}

    @classmethod
    def from_dict(cls, d: dict) -> "CpgController":
        d = dict(d)
        d["couplings"] = tuple(tuple(c) for c in d.get("couplings", ()))
        for k in ("tau", "bias", "weights", "drive_weights", "motoneurons", "drive", "offsets"):
            if k in d:
                d[k] = tuple(d[k])
        return cls(**d)


_KINDS = {"sine": SineController, "cpg": CpgController}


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
