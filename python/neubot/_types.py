"""Type tests shared by the validators: bools are not numbers here, although Python counts them as ints."""

from __future__ import annotations

import math
import numbers


def is_real(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, bool)


def is_finite_real(v) -> bool:
    return is_real(v) and math.isfinite(v)


def is_int(v) -> bool:
    return isinstance(v, numbers.Integral) and not isinstance(v, bool)
