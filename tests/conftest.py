import signal
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "fuzz"))  # isolate.py, the fuzzers

import neubot as nb

# A suite started as a background job (`cmd &` without job control) inherits SIGINT ignored, and so would
# every child that the Ctrl-C tests start, which then never stops: give the suite Python's own handler,
# which a child resets to the default at exec.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


@pytest.fixture
def still_water():
    """Thesis settings without the seabed, for free-swimming checks."""
    return nb.Settings(seabed=False)


def terminal_speed(force, faces=1, rho=1000.0, side=0.1, c_d=1.0):
    """Speed at which `faces` faces of drag 1/2 rho A C_D u^2 balance `force` (thesis 6.3)."""
    return float(np.sqrt(2.0 * force / (faces * rho * side * side * c_d)))
