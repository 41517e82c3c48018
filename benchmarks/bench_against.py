"""The 6-module sine snake's steps per second under this neubot and under another build, side by side in
one run (issue 21: features that are off must cost nothing; the target is within 2 % of the commit of
2026-12-14 before co-evolution, f2e07be).

Each build runs in its own interpreter (PYTHONPATH = its site folder), the two taking turns, each figure
the best of --repeats; both run the same physics: the literal motor reading and the sine of 3 rad at 1 Hz
(lag 2.5), what f2e07be knew. An old build beside this one:

    git worktree add -f /tmp/wt-old f2e07be && cd /tmp/wt-old && \\
        /path/to/.venv/bin/python -m pip install -q --no-build-isolation --no-deps --target /tmp/old-site .
    .venv/bin/python benchmarks/bench_against.py /tmp/old-site [--repeats 7]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

import record

# Prints the version, then steps per second of the best of `repeats` 35 s episodes.
EPISODE = """
import sys, time
import neubot as nb
from importlib.metadata import version
settings = nb.Settings(**({"motor": "literal"} if "motor" in nb.Settings.__dataclass_fields__ else {}))
robot = nb.structures.snake(6).with_controller(nb.SineController(amplitude=3.0, frequency=1.0, phase_lag=2.5))
best = 0.0
for _ in range(int(sys.argv[1])):
    t0 = time.perf_counter()
    traj = nb.simulate(robot, settings=settings, duration=35.0)
    best = max(best, traj.steps / (time.perf_counter() - t0))
assert traj.ok and not traj.events, (traj.status, traj.events)
print(version("neubot"), round(best))
"""


def steps_per_second(site: str | None, repeats: int) -> tuple[str, float]:
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    if site:
        env["PYTHONPATH"] = site
    out = subprocess.run(
        [sys.executable, "-c", EPISODE, str(repeats)], env=env, capture_output=True, text=True, check=True
    ).stdout.split()
    return out[0], float(out[1])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("other", help="the site folder of the other build (pip install --target)")
    p.add_argument("--repeats", type=int, default=7, help="episodes per turn, the best one counts")
    p.add_argument("--turns", type=int, default=3, help="turns each build takes, alternating")
    args = p.parse_args()
    print(f"{record.versions()}; {record.machine()}")
    here = str(Path(__file__).resolve().parents[1] / "python") if os.environ.get("PYTHONPATH") else None
    best = {"this": 0.0, "other": 0.0}
    names = {}
    for _ in range(args.turns):
        for who, site in (("this", here), ("other", args.other)):
            name, sps = steps_per_second(site, args.repeats)
            names[who] = name
            best[who] = max(best[who], sps)
            print(f"  {who:5} (neubot {name}): {sps:,.0f} steps/s", flush=True)
    ratio = best["this"] / best["other"]
    print(
        f"6-module sine snake, best of {args.turns} x {args.repeats}: this neubot {names['this']} "
        f"{best['this']:,.0f} steps/s, the other ({names['other']}, {args.other}) {best['other']:,.0f}: "
        f"{ratio:.3f} ({(ratio - 1) * 100:+.1f} %)"
    )
    record.write(
        "bench_against",
        [
            ("this neubot", best["this"], "steps/s"),
            ("the other build", best["other"], "steps/s"),
            ("ratio", ratio, "1"),
        ],
    )


if __name__ == "__main__":
    main()
