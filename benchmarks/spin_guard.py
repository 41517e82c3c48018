"""What the ch. 11.3 spin guard takes from a run: its robots that ended "unstable" (a module spinning faster
than Settings.max_angular_speed, 30 rad/s by default; the thesis gives no number), evaluated again with
the guard at --without (1,000 rad/s by default: the per-step runaway guard of 1,000 rad/s still holds),
and what they would have scored.

The thesis (ch. 11.3) gives robots "with excessive angular velocity" a null score and adds that "that
removes robots which would be very efficient in reality": this measures whether, under this simulator,
it removes fast ones. For each run store: how many evaluations the guard ended, the statuses and the
horizontal speeds (Outcome.speed_xy, m/min) of up to --limit of them (evenly spread over the run)
without it, and how many would have reached --fast m/min. Asserts nothing; prints the versions it ran.

Run: .venv/bin/python benchmarks/spin_guard.py runs/learning_study/ga/seed1 [--limit 200] [--fast 7.6]
"""

from __future__ import annotations

import argparse
import collections
from pathlib import Path

import numpy as np
import record

import neubot as nb
from neubot.evolution.store import RunStore


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("runs", nargs="+", type=Path, help="run folders (each with its ga.sqlite) of tree-genome GA runs")
    p.add_argument("--without", type=float, default=1000.0, help="max_angular_speed of the re-run [rad/s]")
    p.add_argument("--limit", type=int, default=200, help="unstable evaluations re-run per store, spread over the run")
    p.add_argument("--fast", type=float, default=7.6, help="a speed to count them against [m/min]")
    args = p.parse_args()
    print(record.versions(), "|", record.machine())
    for folder in args.runs:
        store = folder / "ga.sqlite"
        stored = RunStore(store, writer=False)
        try:
            rows = stored.individuals()
        finally:
            stored.close()
        ga = nb.GA.resume(store, read_only=True)
        guard = ga.task.settings.max_angular_speed
        task = ga.task.replace(settings=ga.task.settings.replace(max_angular_speed=args.without))
        ended = [r for r in rows if r["status"] == "unstable"]
        statuses, speeds = collections.Counter(), []
        for r in ended[:: max(1, len(ended) // args.limit)][: args.limit]:  # spread over the run
            outcome = task.evaluate(ga.genome.decode(r["genes"]), ga.fitness)
            statuses[str(outcome.status)] += 1
            if str(outcome.status) == "ok":
                speeds.append(outcome.speed_xy)
        best = max((r["speed_xy"] for r in rows if r["speed_xy"] is not None), default=float("nan"))
        print(
            f"{folder}: {len(ended)} of {len(rows)} evaluations ended by the {guard:g} rad/s guard "
            f"({len(ended) / max(len(rows), 1):.1%}); the run's best {best:.2f} m/min"
        )
        s = np.array(speeds)
        line = f"  {sum(statuses.values())} re-run at {args.without:g} rad/s: {dict(statuses)}"
        if len(s):
            line += (
                f"; horizontal speed median {np.median(s):.2f}, 90th percentile {np.percentile(s, 90):.2f}, "
                f"max {s.max():.2f} m/min; {int((s >= args.fast).sum())} at {args.fast:g} or more"
            )
        print(line)


if __name__ == "__main__":
    main()
