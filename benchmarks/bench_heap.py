"""What Settings.dense_contacts buys where contacts dominate: heaps of lone modules on the seabed.

N heavy lone modules (1.3 kg: they sink) start 0.18 m apart on a 3-wide grid in random orientations from a
fixed seed, fall and pile up on the seabed for 5 s: every touching pair of modules brings up to 36 contact
points (three crossed boxes each, ch. 6.2), three rows each in ODE's dense solve, and lone modules have no
joints, so the joints' bound (Settings.dense_joints) leaves every heap to that solve; with
Settings.dense_contacts = 100 a step with more than 100 contact points takes QuickStep instead. The
benchmark prints the CPU time per step of this process (not wall time, so that other work on the machine
does not blur the figures; one thread) and how the settled heap differs from the dense solve's: its mean
height and its centre's horizontal place. A pile is chaotic: its cost follows how the modules happen to
land, so the figures are means over heaps of several seeds, and the same figures are printed for a change
that should not matter (the contacts' CFM a millionth larger, dense solve): a difference of that size is
no error of the other solver.
Asserts nothing; prints the versions it ran.
Run: .venv/bin/python benchmarks/bench_heap.py [--sizes 9 27 64] [--seeds 5]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import record

import neubot as nb

DURATION = 5.0
SETTINGS = nb.Settings()
VARIANTS = {  # name: the settings of the run
    "dense solve": SETTINGS,  # the default: contacts do not choose the solver
    "dense, cfm + 1e-6": SETTINGS.replace(module_cfm=SETTINGS.module_cfm * (1 + 1e-6)),
    "past 100 contacts": SETTINGS.replace(dense_contacts=100),
    "past 1 contact": SETTINGS.replace(dense_contacts=1),
}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", type=int, nargs="+", default=[9, 27, 64])
    p.add_argument("--seeds", type=int, default=5, help="heaps of each size, their figures averaged")
    args = p.parse_args()
    print(f"{record.versions(('numpy',))}; {record.machine()}")
    print(f"heaps settling for {DURATION:g} s, means over {args.seeds} seeds: CPU ms per step; against the")
    print("dense solve, the settled heap's mean height and its centre's horizontal place [mm], as absolute values")
    for n in args.sizes:
        runs = {name: [] for name in VARIANTS}
        for seed in range(1, args.seeds + 1):
            reference = None
            for name, settings in VARIANTS.items():
                ms, final, status = settle(nb.Scene.heap(n, seed=seed), settings)
                reference = final if reference is None else reference
                height = 1e3 * abs(final[:, 2].mean() - reference[:, 2].mean())
                shift = 1e3 * np.linalg.norm(final[:, :2].mean(axis=0) - reference[:, :2].mean(axis=0))
                runs[name].append((ms, height, shift, status == "ok"))
        for name, rows in runs.items():
            ms, height, shift, ok = np.array(rows).T
            print(
                f"{n:4d} modules  {name:17s} {ms.mean():8.3f} ms/step (range {ms.min():.3f}-{ms.max():.3f})  "
                f"height {height.mean():5.2f}  centre {shift.mean():6.2f}  {int(ok.sum())} of {len(ok)} ok",
                flush=True,
            )


def settle(scene: nb.Scene, settings: nb.Settings) -> tuple[float, np.ndarray, str]:
    """CPU ms per step, the modules' final positions, the status."""
    t0 = time.process_time()
    traj = nb.simulate(scene, settings, DURATION, sample_every=DURATION)
    return 1e3 * (time.process_time() - t0) / traj.steps, traj.positions[-1], traj.status


if __name__ == "__main__":
    main()
