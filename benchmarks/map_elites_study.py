"""Issue 22, part 2: the plain GA and MAP-Elites side by side on set 1 (thesis ch. 11.4), at one budget.

Both run the genome, task and fitness of examples/runs/set1.toml, its seeds 1-4 (INM 5, 5, 5, 3): the GA
as set1.toml describes it (N 100, C 50: (budget - 100) / 50 generations), MAP-Elites as
examples/runs/set1_map_elites.toml does. Runs are kept in stores under OUT/METHOD/seedN and resume where
they stopped, so the study can be run again with a larger budget:

    python benchmarks/map_elites_study.py [--budget 20000] [--seeds 1,2,3,4] [--reference 6.31] [--out DIR]
    python benchmarks/map_elites_study.py --table-only [--out DIR]        # from the stores, any time

One table: per method and seed, the best horizontal speed of any allowed robot evaluated (m/min:
Outcome.speed_xy, the centre of mass over the scored 30 s), the evaluations it took to reach 80 % of that
run's best, the distinct morphologies (distinct neubot.evolution.genome.tree.shape) at 50 % or more of
the reference speed (--reference; default: the best speed of the study's own GA runs) held at the end
(MAP-Elites: the archive's elites; the GA: its last population) and among all evaluations, and for
MAP-Elites its coverage and QD-score. The issue's target: at 20,000 evaluations MAP-Elites holds at least
100 such morphologies at half the plain GA's best speed.
"""

from __future__ import annotations

import argparse
import math
import time
from dataclasses import replace
from pathlib import Path

from neubot.evolution import runfile, runs
from neubot.evolution.genome.tree import shape
from neubot.evolution.qd_store import MapElitesStore
from neubot.evolution.store import RunStore

RUNS = Path(__file__).resolve().parents[1] / "examples" / "runs"
METHODS = {"ga": "set1.toml", "map_elites": "set1_map_elites.toml"}
ALLOWED = {"new", "improved", "rejected"}  # MAP-Elites fates of robots that were not forbidden nor failed


def study_run(method: str, seed: int, budget: int) -> tuple[runfile.Run, int]:
    """The run of `method` for `seed`, and its generations (GA) or evaluations (MAP-Elites) for `budget`."""
    (run,) = runfile.load_runs(RUNS / METHODS[method], seed=seed)
    if method == "ga":
        return run, max(0, math.ceil((budget - run.population) / run.children))
    (ga_run,) = runfile.load_runs(RUNS / METHODS["ga"], seed=seed)
    assert (run.genome, run.task, run.settings, run.fitness) == (ga_run.genome, ga_run.task, ga_run.settings, 1)
    return run, budget


def evaluated(store: Path) -> list[dict]:
    """Every evaluation of a stored run, in order, with "allowed" (MAP-Elites: not forbidden nor failed;
    the GA: its episode did not fail)."""
    saved = RunStore(store, writer=False)
    try:
        rows = saved.individuals()
        qd = saved.load_setup().get("method") == "map_elites"
    finally:
        saved.close()
    if qd:
        batches = MapElitesStore(store, writer=False)
        try:
            fates = [f for b in batches.batches() for f in b["fates"]]
        finally:
            batches.close()
        for row, fate in zip(rows, fates):
            row["allowed"] = fate in ALLOWED
    else:
        for row in rows:
            row["allowed"] = row["fitness"] is not None
    return rows


def held(folder: Path) -> tuple[list, dict]:
    """What a run holds at its end (MAP-Elites: its elites; the GA: its population) and its MAP-Elites
    statistics ({} for the GA)."""
    source, _ = runs.load_result(folder)
    try:
        if hasattr(source, "elites"):
            return source.elites(), source.stats()
        return list(source.population), {}
    finally:
        assert source.store is not None
        source.store.close()


def row(method: str, seed: int, folder: Path, reference: float) -> dict:
    every = evaluated(folder / "ga.sqlite")
    rows = [r for r in every if r["allowed"] and r["speed_xy"] is not None]
    best = max((r["speed_xy"] for r in rows), default=math.nan)
    to_80 = next((k + 1 for k, r in enumerate(rows) if r["speed_xy"] >= 0.8 * best), None)
    individuals, stats = held(folder)
    fast = {shape(i.genes) for i in individuals if i.outcome and i.outcome.speed_xy >= 0.5 * reference}
    seen = {shape(r["genes"]) for r in rows if r["speed_xy"] >= 0.5 * reference}
    return {
        "method": method,
        "seed": seed,
        "evaluations": len(every),
        "best m/min": best,
        "evals to 80%": to_80,
        "held >= 50%": len(fast),
        "seen >= 50%": len(seen),
        "coverage": stats.get("coverage"),
        "QD-score": stats.get("qd_score"),
    }


def table(rows: list[dict]) -> str:
    def cell(v) -> str:
        return "" if v is None else f"{v:.3f}" if isinstance(v, float) else str(v)

    cols = list(rows[0])
    cells = [cols] + [[cell(r[c]) for c in cols] for r in rows]
    widths = [max(len(r[i]) for r in cells) for i in range(len(cols))]
    return "\n".join("  ".join(v.rjust(w) for v, w in zip(r, widths)) for r in cells)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--budget", type=int, default=20_000, help="evaluations per run (default 20,000)")
    p.add_argument("--seeds", default="1,2,3,4", help="set 1's seeds (default 1,2,3,4)")
    p.add_argument("--methods", default="ga,map_elites", help=f"among {', '.join(METHODS)}")
    p.add_argument("--reference", type=float, help="[m/min] the plain GA's best; default: this study's GA runs'")
    p.add_argument("--workers", type=int, default=2, help="threads evaluating robots")
    p.add_argument("--out", default="runs/map_elites_study", help="folder of the stores")
    p.add_argument("--table-only", action="store_true", help="run nothing: the table of the stores")
    args = p.parse_args(argv)
    seeds = [int(s) for s in args.seeds.split(",")]
    methods = args.methods.split(",")
    unknown = sorted(set(methods) - set(METHODS))
    if unknown:
        p.error(f"--methods: unknown {unknown[0]!r}; known: {', '.join(METHODS)}")
    out = Path(args.out)
    done = []
    for method in methods:
        for seed in seeds:
            folder = out / method / f"seed{seed}"
            if not args.table_only:
                run, budget = study_run(method, seed, args.budget)
                run = replace(run, workers=args.workers)
                t0 = time.perf_counter()
                result = runs.evolve(run, folder, generations=budget, evaluations=budget, progress=False)
                assert result.ga.store is not None
                result.ga.store.close()
                print(f"{method} seed {seed}: {time.perf_counter() - t0:.0f} s; {result.summary()}", flush=True)
            if (folder / "ga.sqlite").exists():
                done.append((method, seed, folder))
    if not done:
        print(f"no stored runs under {out}")
        return 1
    reference = args.reference
    if reference is None:
        ga_best = [max((r["speed_xy"] or 0.0) for r in evaluated(f / "ga.sqlite")) for m, _, f in done if m == "ga"]
        if not ga_best:
            p.error("no GA run here to take the reference speed from: give --reference")
        reference = max(ga_best)
    print(f"\nreference speed {reference:.3f} m/min (morphologies at >= 50 %: {0.5 * reference:.3f} m/min)")
    print(table([row(m, s, f, reference) for m, s, f in done]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
