"""Controllers: plain data that the C++ core turns into setpoints for the actuated joints each step.

A controller here is a description (it pickles and goes to JSON); the stepping happens in C++.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass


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


_KINDS = {"sine": SineController}


def controller_from_dict(d: dict | None):
    if d is None:
        return None
    d = dict(d)
    kind = d.pop("kind", None)
    if kind not in _KINDS:
        raise ValueError(f"unknown controller kind {kind!r}; known: {sorted(_KINDS)}")
    return _KINDS[kind](**d)


def register_controller(kind: str, cls) -> None:
    """Make a controller class known to controller_from_dict (used by JSON loading)."""
    _KINDS[kind] = cls
