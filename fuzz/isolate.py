"""Run a function in a forked child, so that an abort, a segfault or a hang is an outcome, not the end.

Used by the fuzzers and by the tests of issue 9's reproducers. The child inherits everything imported so
far (fork is fast: no new interpreter); call it while no other threads run.
"""

from __future__ import annotations

import os
import pickle
import select
import signal
import time
from dataclasses import dataclass

_DEADLY = (signal.SIGSEGV, signal.SIGABRT, signal.SIGBUS, signal.SIGFPE, signal.SIGILL)


@dataclass
class Outcome:
    kind: str  # "returned", "raised", "signal" (abort, segfault...) or "hang"
    value: object = None  # what fn returned; for "raised" (type name, message); for "signal" its number

    @property
    def crashed(self) -> bool:
        return self.kind in ("signal", "hang")


def run(fn, *args, timeout: float = 60.0) -> Outcome:
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: never returns into the caller's code
        try:
            os.close(r)
            for sig in _DEADLY:  # a fuzzer's own crash handlers are not the child's business
                signal.signal(sig, signal.SIG_DFL)
            try:
                result = ("returned", fn(*args))
            except BaseException as e:
                result = ("raised", (type(e).__name__, str(e)))
            try:
                data = pickle.dumps(result)
            except Exception as e:
                data = pickle.dumps(("raised", ("PicklingError", str(e))))
            with os.fdopen(w, "wb") as f:
                f.write(data)
        finally:
            os._exit(0)
    os.close(w)
    chunks, deadline, hung = [], time.monotonic() + timeout, False
    with os.fdopen(r, "rb") as f:
        while True:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([f], [], [], left)[0]:
                hung = True
                break
            chunk = os.read(f.fileno(), 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
    if hung:
        os.kill(pid, signal.SIGKILL)
    _, status = os.waitpid(pid, 0)
    if hung:
        return Outcome("hang")
    if os.WIFSIGNALED(status):
        return Outcome("signal", os.WTERMSIG(status))
    if not chunks:
        return Outcome("signal", 0)  # died without a word (os._exit from a library)
    kind, value = pickle.loads(b"".join(chunks))
    return Outcome(kind, value)
