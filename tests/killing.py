"""kill -9 in the middle of a run (the resume tests): wait until a child has stored some generations
(or MAP-Elites batches), then SIGKILL it. Tests run with tests/ on sys.path."""

import signal
import sqlite3
import time


def kill_once_stored(proc, store, rows: int, timeout: float = 120.0) -> None:
    """SIGKILL `proc` once `store` holds `rows` rows of generations, and wait for it to die."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        if store.exists():  # (connecting would make the file)
            try:
                with sqlite3.connect(store) as db:
                    if db.execute("SELECT COUNT(*) FROM generations").fetchone()[0] >= rows:
                        break
            except sqlite3.Error:  # not made yet, or locked by the writer
                pass
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
