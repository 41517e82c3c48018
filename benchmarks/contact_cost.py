"""Where an evolved population's evaluation time goes under joints that do not break, and what the two
solver-side levers would change (issue 21: evolved populations at 45 evaluations/s).

Robots whose joints hold fold and press on themselves, and every contact adds three rows (the normal and
two friction directions, dContactApprox1) to ODE's dense solve of the whole robot. For the last population
of each run store given, each robot's episode (its run's task, settling included) is timed on one thread as
evolved and under each variant below, and its speed is compared with the one it evolved for:

- `frictionless`: module contacts without friction (Settings.module_mu = 0): one row a contact, not three;
- `quickstep`: ODE's iterative QuickStep for every robot (Settings.dense_joints = 0, 40 iterations), whose
  cost grows with the rows instead of their cube;
- `past 100 contacts`: QuickStep for the steps with more than 100 contact points (Settings.dense_contacts,
  made for heaps of lone modules): whether evolved robots ever reach that bound;
- `8 points a pair`, `4 points a pair`: at most that many contact points between two modules
  (Settings.module_contacts, contact_patch.hpp; up to 36 otherwise), the deepest and the most spread, each
  stiffer so that the patch holds as before;
- `cfm + 1e-6`: the module contacts' CFM a millionth larger, a change no one could measure in water: how
  far these robots' speeds move under any change at all (evolved gaits are chaotic), the yardstick for
  the changes above.

First, staircase snakes of the same sizes under the same task (neubot.structures.snake, which swim
without touching themselves): what the same number of joints costs without contacts.

All but `past 100 contacts` change results, so none is a default; the figures say whether one is worth a
profile.
Asserts nothing; prints the versions it ran.

Run: .venv/bin/python benchmarks/contact_cost.py runs/fidelity/perstep-unbreakable/set1/seed* [--robots 20]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import record

import neubot as nb

VARIANTS = {  # name: the settings' change
    "as evolved": lambda s: s,
    "frictionless": lambda s: s.replace(module_mu=0.0),
    "quickstep": lambda s: s.replace(dense_joints=0),
    "past 100 contacts": lambda s: s.replace(dense_contacts=100),
    "8 points a pair": lambda s: s.replace(module_contacts=8),
    "4 points a pair": lambda s: s.replace(module_contacts=4),
    "cfm + 1e-6": lambda s: s.replace(module_cfm=s.module_cfm * (1 + 1e-6)),
}


def timed(task: nb.Task, robot) -> tuple[float, float, str, float]:
    """One episode's wall time [s] on this thread, its scored horizontal speed [m/min], its status and its
    contact points a step (Trajectory.contacts: the mean over the samples after the first)."""
    t0 = time.perf_counter()
    trajectory = task.simulate(robot)
    wall = time.perf_counter() - t0
    contacts = float(np.mean(trajectory.contacts[1:])) if len(trajectory.t) > 1 else 0.0
    return wall, task.scored(trajectory).horizontal_speed_m_per_min, trajectory.status, contacts


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", type=Path, nargs="+", help="run folders (each with its ga.sqlite)")
    p.add_argument("--robots", type=int, default=20, help="the fittest robots of each last population timed")
    args = p.parse_args()
    print(f"{record.versions()}; {record.machine()}")
    print("per variant: evaluations/s on 1 thread over the robots timed; the speed [m/min horizontal] of the")
    print("population's fittest robot; the mean and largest change of speed over the robots, against as")
    print("evolved (an episode that ends early swims 0); how many episodes end early (not ok: the guards);")
    print("the contact points a step over the robots' episodes")
    for folder in args.runs:
        ga = nb.GA.resume(folder / "ga.sqlite", read_only=True, progress=False)
        ranked = sorted(ga.population, key=lambda ind: -ind.fitness if np.isfinite(ind.fitness) else np.inf)
        robots = [ind.robot for ind in ranked[: args.robots]]
        sizes = [r.n_modules for r in robots]
        print(f"{folder}: generation {ga.generation}, {len(robots)} robots of {min(sizes)}-{max(sizes)} modules")
        # the yardstick: staircase snakes of the same sizes under the same task, which swim without contacts
        snakes = [nb.structures.snake(n) for n in sizes]
        times, _, _, contacts = zip(*(timed(ga.task, s) for s in snakes))
        print(
            f"  {'snakes':17s} {len(snakes) / sum(times):6.1f} evaluations/s (staircase snakes of the same sizes); "
            f"{np.mean(contacts):4.1f} contact points a step",
            flush=True,
        )
        reference = None
        for name, change in VARIANTS.items():
            task = ga.task.replace(settings=change(ga.task.settings))
            times, speeds, statuses, contacts = zip(*(timed(task, r) for r in robots))
            speeds = np.array(speeds)
            reference = speeds if reference is None else reference
            delta = np.abs(speeds - reference)
            print(
                f"  {name:17s} {len(robots) / sum(times):6.1f} evaluations/s; fittest {speeds[0]:5.2f}; "
                f"speed change mean {delta.mean():.2f}, largest {delta.max():.2f}; "
                f"{sum(s != 'ok' for s in statuses)} not ok; {np.mean(contacts):4.1f} contact points a step",
                flush=True,
            )


if __name__ == "__main__":
    main()
