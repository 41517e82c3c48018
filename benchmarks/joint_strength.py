"""How strong the joints of evolved robots must be (issue 17: the fast robots of the "unbreakable" profile
would break under Table A.4's jointForceLimit of 11 N).

For each run store given, the best robot is simulated again over its run's episode (settling included)
with breakable joints: first at Table A.4's 11 N (when its first joint breaks, and what the robot swims if
it goes on in pieces), then with the limit found by bisection that its joints just withstand, which is the
peak constraint force of its episode (until a joint breaks, an episode is the same whatever the limit: the
limit is only compared with the force; so the bisection is exact, not a search in a chaotic landscape);
and the same once the settling is over (Settings.joint_break_after = the task's settle: the force of the
swimming, without the gait's start-up).
`--joint-break` says which force is compared (Settings.joint_break: "total", its magnitude, the default;
or "separating", the part pulling the modules apart). Asserts nothing; prints the versions it ran.

Run: .venv/bin/python benchmarks/joint_strength.py runs/fidelity/perstep-unbreakable/set1/seed*
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import record

import neubot as nb

TABLE_A4 = 11.0  # [N] jointForceLimit


def first_break(task: nb.Task, robot, limit: float, after: float = 0.0) -> tuple[float | None, nb.Trajectory]:
    """The time of the first joint to break under `limit` [N] from time `after` [s] on (None: none broke),
    and the episode, in pieces."""
    settings = task.settings.replace(joint_force_limit=limit, joint_break_after=after)
    trial = task.replace(broken="pieces", settings=settings)
    traj = trial.simulate(robot)
    times = [e.t for e in traj.events if e.kind == "joint_broken"]
    return (min(times) if times else None), traj


def peak_force(task: nb.Task, robot, after: float = 0.0, hi: float = 1e5, rel: float = 0.01) -> float:
    """The smallest limit [N] (within `rel`) under which no joint of `robot` breaks from time `after` on;
    inf past `hi`; a figure below 11 N reads "under Table A.4's limit", not the peak itself."""
    lo = 1.0
    if first_break(task, robot, lo, after)[0] is None:
        return lo
    if first_break(task, robot, hi, after)[0] is not None:
        return math.inf
    while hi / lo > 1 + rel:
        mid = math.sqrt(lo * hi)
        lo, hi = (lo, mid) if first_break(task, robot, mid, after)[0] is None else (mid, hi)
    return hi


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", type=Path, nargs="+", help="run folders (each with its ga.sqlite)")
    p.add_argument("--joint-break", choices=["total", "separating"], default="total", help="Settings.joint_break")
    args = p.parse_args()
    print(f"{record.versions()}; {record.machine()}")
    print("run: generation, modules; its speeds as evolved (unbreakable) [m/min horizontal, net 3-D]; at 11 N: the")
    print(
        f"first break [s] and the speeds in pieces; the limit its joints withstand [N] ({args.joint_break} force), "
        "over the whole episode and after the settling"
    )
    for folder in args.runs:
        ga = nb.GA.resume(folder / "ga.sqlite", read_only=True)
        best, task = ga.best, ga.task.replace(settings=ga.task.settings.replace(joint_break=args.joint_break))
        whole = task.scored(task.replace(broken="unbreakable").simulate(best.robot))
        when, pieces = first_break(task, best.robot, TABLE_A4)
        scored = task.scored(pieces)
        broke = "no joint breaks" if when is None else f"first break at {when:.2f} s"
        print(
            f"{folder}: generation {ga.generation}, {best.robot.n_modules} modules; "
            f"{whole.horizontal_speed_m_per_min:.2f}, {whole.speed_m_per_min:.2f}; at 11 N {broke}, "
            f"{scored.horizontal_speed_m_per_min:.2f}, {scored.speed_m_per_min:.2f}; "
            f"withstands {peak_force(task, best.robot):.1f} N, "
            f"{peak_force(task, best.robot, task.settle):.1f} N after {task.settle:g} s",
            flush=True,
        )


if __name__ == "__main__":
    main()
