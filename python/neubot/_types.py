"""Type tests shared by the validators: bools are not numbers here, although Python counts them as ints."""

from __future__ import annotations

import math
import numbers


def is_real(v) -> bool:
    # The exact built-in types first: a co-evolved robot's controller checks some 2,000 numbers a decode,
    # and the abstract classes' isinstance cost it 1.5 ms of its 3.4 (2026-12-24).
    t = type(v)
    if t is float or t is int:
        return True
    return isinstance(v, numbers.Real) and not isinstance(v, bool)


def is_finite_real(v) -> bool:
    return is_real(v) and math.isfinite(v)


def is_int(v) -> bool:
    t = type(v)
    if t is int:
        return True
    return isinstance(v, numbers.Integral) and not isinstance(v, bool)
