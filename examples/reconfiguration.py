"""Reconfiguration (issue 11; thesis ch. 3.1, 3.2, 6.4): two lone modules dock and part, a snake swaps
its tail for a newcomer, six lone modules assemble into a snake. Prints what happened; with --pictures
DIR also writes an HTML view and a GIF of each run (needs the viz extra).

    .venv/bin/python examples/reconfiguration.py [--pictures DIR]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import neubot as nb
from neubot import viz
from neubot.model.assembly import assembled_robot, replacement_scene, self_assembly_scene

SETTINGS = nb.Settings(magnets=True, ballast=0.01, seabed=False)
C = nb.Command


def events(traj) -> None:
    for e in traj.events:
        extra = f", offset {e.offset:+.2f} rad" if e.kind == "dock" else ""
        print(f"  t = {e.t:6.2f} s  {e.kind:<12} modules {e.modules}, faces {e.faces}{extra}")


def dock_and_part():
    pair = nb.Robot()
    pair.add_module(position=(0, 0, 0))
    pair.add_module(position=(0.4, 0, 0), orientation=(0, 0, 0, 1))  # faces 0 look at each other
    swim = [C.thrust(0, m, 0.01, jet=j) for m in (0, 1) for j in (0, 1)]
    stop = [C.thrust(6, 0, 0.0), C.thrust(6, 1, 0.0)]
    traj = nb.simulate(
        pair.with_controller(nb.ScheduleController(swim + stop + [C.release(8, 0, 0)])), SETTINGS, 14.0, 0.25
    )
    d = np.linalg.norm(traj.positions[:, 1] - traj.positions[:, 0], axis=1)
    print("Two lone modules swim together on their jets, dock, stop, and part when module 0's face repels:")
    events(traj)
    print(f"  distance between centres: {d[0]:.3f} m at 0 s, {d[traj.t == 6][0]:.3f} m docked, {d[-1]:.3f} m at 14 s")
    return traj


def replace_tail():
    scene, tail = replacement_scene(swim_at=60.0)
    traj = nb.simulate(scene, SETTINGS, 100.0, 0.5)
    print(f"A 6-module snake releases its tail (module {tail.child}); a lone module (6) takes its place:")
    events(traj)
    body = traj.positions[:, [0, 1, 2, 3, 4, 6]].mean(axis=1)
    k0, k1 = int(np.searchsorted(traj.t, 65.0)), len(traj.t) - 1
    speed = np.linalg.norm(body[k1] - body[k0]) / (traj.t[k1] - traj.t[k0]) * 60
    alone = nb.simulate(nb.structures.snake(6).with_controller(nb.SineController()), SETTINGS, 40.0, 0.5)
    reference = np.linalg.norm(alone.com[80] - alone.com[10]) / 35 * 60
    print(f"  the tail ends {np.linalg.norm(traj.positions[-1, 5] - traj.positions[-1, 4]):.2f} m from the snake;")
    print(f"  from 60 s the repaired snake swims, its sine driving the newcomer in the tail's place: {speed:.2f} m/min")
    print(f"  from 65 to 100 s (structures.snake(6) in the same water, ballasted alike: {reference:.2f} m/min)")
    return traj


def self_assemble(seed: int = 0):
    traj = nb.simulate(self_assembly_scene(6, seed), SETTINGS, 160.0, 1.0)
    built = assembled_robot(traj, 0)
    print(f"Six lone modules (seed {seed}) assemble by homing and polarity into a {built.n_modules}-module snake:")
    events(traj)
    return traj


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--pictures", type=Path, help="write an HTML view and a GIF of each run here")
    args = p.parse_args()
    runs = {"dock_and_part": dock_and_part(), "replace_tail": replace_tail(), "self_assembly": self_assemble()}
    if args.pictures:
        args.pictures.mkdir(parents=True, exist_ok=True)
        for name, traj in runs.items():
            viz.save_html(traj, args.pictures / f"{name}.html")
            viz.save_video(traj, args.pictures / f"{name}.gif", fps=10)
            print(f"wrote {args.pictures / name}.html and .gif")


if __name__ == "__main__":
    main()
