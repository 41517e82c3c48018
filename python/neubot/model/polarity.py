"""Magnet ring polarities (thesis ch. 3.1.2): each of a face's two rings attracts, is neutral or repels.

The names are the interface; the C++ core takes the codes (cpp/neubot/spec.hpp). How pairs of rings
combine is in docs/physics.md ("Magnets").
"""

from __future__ import annotations

POLARITIES = {"attract": 1, "neutral": 0, "repel": -1}
NAMES = {code: name for name, code in POLARITIES.items()}
RINGS = ("inner", "outer")


def polarity_code(value, where: str) -> int:
    """The code of a polarity name ("attract", "neutral", "repel"); ValueError naming `where` otherwise."""
    if isinstance(value, str) and value in POLARITIES:
        return POLARITIES[value]
    raise ValueError(f"{where}: polarity must be one of {', '.join(POLARITIES)}, got {value!r}")
