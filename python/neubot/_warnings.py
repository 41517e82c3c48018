"""Warnings that point at the user's line, however deep inside neubot they are raised."""

from __future__ import annotations

import os
import sys
import warnings
from pathlib import Path
from types import FrameType

_PACKAGE = str(Path(__file__).resolve().parent) + os.sep  # the separator: not a sibling named neubot...


def warn(message: str, category: type[Warning] = UserWarning) -> None:
    """warnings.warn with the stack level of the first caller outside the neubot package."""
    level = 2  # the caller of warn()
    frame: FrameType | None = sys._getframe(1)
    while frame is not None and str(Path(frame.f_code.co_filename).resolve()).startswith(_PACKAGE):
        level, frame = level + 1, frame.f_back
    warnings.warn(message, category, stacklevel=level)
