"""Write tests/reference/trajectories.npz: the fixed reference episodes that tests/test_reference.py
compares the simulator against. Run it only on purpose, after a change that is meant to alter the
physics (say which and why in the commit), as Box2D keeps a fixed hash in test_determinism.c:
    .venv/bin/python scripts/regenerate_references.py
"""

from __future__ import annotations

import io
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from test_reference import CASES, OUT, PROFILES, key, record


def main() -> None:
    arrays = {}
    for profile in PROFILES:
        for name in CASES:
            for array, value in record(name, profile).items():
                arrays[key(profile, name, array)] = value
    buf = io.BytesIO()
    np.savez_compressed(buf, **arrays)
    OUT.write_bytes(buf.getvalue())
    print(f"wrote {OUT} ({OUT.stat().st_size} bytes): {', '.join(CASES)}")


if __name__ == "__main__":
    main()
