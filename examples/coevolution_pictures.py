"""The ch. 11 figures of a set of co-evolution runs: for each run its best robot's morphology (Fig. 11.5,
11.10), the view from above and side of its path, and its neural outputs (Fig. 11.6, 11.11, 11.14); across
the runs, best and mean fitness per generation, the gallery of the best robots, and the robots' size and
share stacked per generation (ch. 11.5).

Run: .venv/bin/python examples/coevolution_pictures.py runs/set1 --out docs/images/set1
(the runs as written by `neubot evolve examples/runs/set1.toml`).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from neubot.evolution import runs
from neubot.evolution.genome.tree import shape
from neubot.sim import fitness
from neubot.viz import plots


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder", help="a folder of run folders (each holding ga.sqlite)")
    p.add_argument("--out", required=True, help="where the PNG files go")
    args = p.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    folders = sorted(store.parent for store in Path(args.folder).rglob("ga.sqlite"))
    if not folders:
        raise SystemExit(f"no run store (ga.sqlite) under {args.folder}")
    histories, robots, titles = [], [], []
    for folder in folders:
        ga, run = runs.load_result(folder)
        name = f"{run.name}-seed{run.seed}"
        best = ga.best
        scored = ga.task.scored(ga.simulate(best, sample_every=0.05))
        label = (
            f"seed {run.seed} (INM {run.genome.get('init_modules', '?')}):\n"
            f"{best.outcome.speed_xy:.1f} m/min horizontal, {best.robot.n_modules} modules"
        )
        plots.morphology(best.robot, title=label).savefig(out / f"{name}_morphology.png", dpi=110)
        plots.trajectory_views(scored, title=label).savefig(out / f"{name}_trajectory.png", dpi=110)
        if scored.neural.shape[1]:
            plots.neural_outputs(scored.neural[-200:], t=scored.t[-200:], title=label).savefig(
                out / f"{name}_neural.png", dpi=110
            )
        histories.append(ga.history)
        robots.append(best.robot)
        titles.append(label)
        rows = ga.store.individuals()
        plots.run_statistics(rows, title=f"{name}: robot size and stacking").savefig(
            out / f"{name}_statistics.png", dpi=110
        )
        # straightness: net displacement over the path's length, from the 1 s samples the fitness sees
        coarse = ga.task.scored(ga.simulate(best))
        straight = np.linalg.norm(coarse.com[-1] - coarse.com[0]) / max(fitness.integrated_traj(coarse), 1e-12)
        first = [r["modules"] for r in rows if r["generation"] == 0]
        last = [r["modules"] for r in rows if r["generation"] == ga.generation]
        stacked = np.mean([r["status"] == "stacked" for r in rows])
        print(
            f"{name}: generation {ga.generation}, {best.outcome.speed_xy:.2f} m/min horizontal, "
            f"{best.outcome.speed:.2f} net 3-D, {best.robot.n_modules} modules "
            f"{shape(best.genes)}, straightness {straight:.2f} (net / path), modules evaluated: "
            f"{np.mean(first):.1f} at generation 0, {np.mean(last):.1f} at the last; {100 * stacked:.0f}% stacked"
        )
    labels = [t.split(":")[0] for t in titles]
    plots.runs_fitness(histories, labels).savefig(out / "fitness.png", dpi=110)
    plots.gallery(robots, titles).savefig(out / "gallery.png", dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
