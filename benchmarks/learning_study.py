"""Issue 22's comparison on set 1 at one budget of simulations: the plain GA, the GA with lifetime
learning, and MAP-Elites.

Set 1's seeds 1-4 (INM 5, 5, 5, 3) run as examples/runs/set1.toml (plain GA: N 100, C 50, one simulation
an individual), examples/runs/set1_learning.toml (N 20, C 10, each body's brain learned by CMA-ES for 25
trials) and examples/runs/set1_map_elites.toml (an archive over modules, extent, symmetry and
straightness, filled in batches of 50 by the tree genome's operators), and their variants (METHODS:
learning_7, 7 trials a body instead of 25; learning_7_local, the same with a step of a twentieth of each
gene's range; learning_best, only the best fifth of each generation's bodies by their inherited brain
learn (Learning.share 0.2), the others cost one simulation; map_elites_curiosity, parents drawn by
curiosity; map_elites_brains, half of each batch made by tuning an elite's brain on its own body;
map_elites_bodies, an archive over body descriptors only, fine enough to give most bodies a cell), each
for as many simulations as fit in the budget
(--budget, 10,000 by default; every learning trial counts; MAP-Elites runs to --qd-budget, 20,000 by
default, the issue's target for it). Every run is kept in its store under
OUT/METHOD/seedN and resumes where it stopped; the table is read from the stores, at the budget, so a
store taken further gives the same table:

    python benchmarks/learning_study.py run [--budget 10000] [--out runs/learning_study] [--seeds 1,2,3,4]
    python benchmarks/learning_study.py table [--budget 10000] [--out runs/learning_study] [--png curves.png]

Columns, per method and seed (speeds: the recorded individuals' horizontal net speed over the scored
30 s, Outcome.speed_xy, in m/min; "sims": simulations spent when an individual was recorded, so a
learning body counts all its trials):
  best        the run's best speed within the budget
  to 80%      simulations until the run first recorded 80 % of its own best
  to GA best  simulations until it first matched the plain GA's best of the same seed (the issue's target:
              learning within 3,000 on at least 3 of the 4 seeds); "-" when it never did
  shapes      distinct body shapes (neubot.evolution.genome.tree.shape) among the individuals recorded
              within the budget at 50 % or more of the plain GA's best of the same seed
  held        the same count among what the run holds at its end (the GA: its population; MAP-Elites:
              its archive, after `end` simulations: the issue's target is 100 at 20,000), with
              MAP-Elites' coverage and QD-score there
--population and --children replace the GA run files' (a smaller budget needs a smaller generation 0);
--motor sets Settings.motor for all (default: the run files', i.e. neubot's default reading, which the
table's header names).
"""

from __future__ import annotations

import argparse
import math
import os
from collections import Counter
from dataclasses import replace
from pathlib import Path

from neubot.evolution import runfile, runs
from neubot.evolution.genome.tree import shape
from neubot.evolution.store import RunStore

RUNS = Path(__file__).resolve().parents[1] / "examples" / "runs"
# method: (its run file, what it changes in the file's [learning] or [map_elites] table)
METHODS = {
    "ga": ("set1.toml", {}),
    "learning": ("set1_learning.toml", {}),
    "learning_7": ("set1_learning.toml", {"learning": {"budget": 7, "popsize": 3}}),  # 3.6x the bodies
    # CMA-ES's first step a twentieth of each gene's range: at a fifth, its samples averaged half the
    # inherited brain's fitness and 12 % of them stacked the body (new joint offsets), in seed 1's run
    "learning_7_local": ("set1_learning.toml", {"learning": {"budget": 7, "popsize": 3, "sigma0": 0.05}}),
    # 2 of each generation's 10 bodies learn (4 of generation 0's 20): 1,720 bodies in 10,000 simulations
    "learning_best": ("set1_learning.toml", {"learning": {"share": 0.2}}),
    "map_elites": ("set1_map_elites.toml", {}),
    "map_elites_curiosity": ("set1_map_elites.toml", {"map_elites": {"selection": "curiosity"}}),
    # half of each batch tunes one elite's brain (its body kept) by a step of a twentieth of each range
    "map_elites_brains": ("set1_map_elites.toml", {"map_elites": {"brain_share": 0.5, "brain_step": 0.05}}),
    # a cell for nearly every body (441,000 cells over body descriptors alone), parents by curiosity
    "map_elites_bodies": (
        "set1_map_elites.toml",
        {
            "map_elites": {
                "descriptors": ["modules", "actuated", "branching", "extent", "symmetry"],
                "bins": [15, 15, 7, 28, 10],
                "selection": "curiosity",
            }
        },
    ),
}
# A method's kind, read off its run file: "ga", "learning" or "map_elites" (the methods that change nothing)
KIND = {file: method for method, (file, changes) in METHODS.items() if not changes}
TARGET = 3000  # simulations within which learning should match the plain GA's best (issue 22)
QD_TARGET = 100  # distinct shapes at >= 50 % of the plain GA's best that MAP-Elites should hold at 20,000


def the_runs(method: str, seeds: list[int], options: dict, motor: str | None) -> list[runfile.Run]:
    file, changes = METHODS[method]
    chosen = [r for r in runfile.load_runs(RUNS / file) if r.seed in seeds]
    out = []
    for run in chosen:
        run = replace(run, **{table: {**getattr(run, table), **values} for table, values in changes.items()})
        run = replace(run, **(options if not run.map_elites else {"workers": options["workers"]}))
        if motor is not None:
            run = replace(run, settings={**run.settings, "motor": motor})
        runfile.check_run(run)
        out.append(run)
    return out


def cost(run: runfile.Run, n: int) -> int:
    """Simulations a generation of n new individuals costs: one each, and budget - 1 more for each that
    learns (all of them, or Learning.learners(n) of them)."""
    learning = run.make_learning()
    return n if learning is None else n + learning.learners(n) * (learning.budget - 1)


def generations_within(run: runfile.Run, budget: int) -> int:
    """The most generations (after generation 0's N individuals, C each) whose simulations fit in the budget."""
    first = cost(run, run.population)
    if budget < first:
        raise SystemExit(
            f"{run.name}: generation 0 alone costs {first} simulations (N {run.population}), more "
            f"than the budget of {budget}: raise --budget or lower --population"
        )
    return (budget - first) // cost(run, run.children)


def run_all(methods: list[str], seeds: list[int], budgets: dict, out: Path, options: dict, motor) -> None:
    for method in methods:
        for run in the_runs(method, seeds, options, motor):
            folder = out / method / f"seed{run.seed}"
            if run.map_elites:
                print(f"{method} seed {run.seed}: {budgets[method]} evaluations", flush=True)
                result = runs.evolve(run, folder, evaluations=budgets[method], progress=False)
            else:
                generations = generations_within(run, budgets[method])
                print(
                    f"{method} seed {run.seed}: {generations} generations ({budgets[method]} simulations)", flush=True
                )
                result = runs.evolve(run, folder, generations=generations, progress=False)
            assert result.ga.store is not None
            result.ga.store.close()
            print("  " + result.summary(), flush=True)


def _recorded(store: Path, budget: int) -> tuple[list[tuple[int, float, str]], int, str]:
    """(simulations spent, speed_xy, shape) of each individual recorded within the budget that has a
    speed (failed ones have none), in order; the simulations recorded within the budget; and the profile
    the run's task used: its motor reading and broken-joint policy (a task stored without one: "fail")."""
    stored = RunStore(store, writer=False)
    try:
        stored.verify()
        setup = stored.load_setup()
        trials = Counter(t["individual"] for t in stored.trials())  # empty for a run that does not learn
        spent, rows, within = 0, [], 0
        for r in stored.individuals():
            spent += trials.get(r["id"], 1)
            if spent > budget:
                break
            within = spent
            if r["speed_xy"] is not None:
                rows.append((spent, r["speed_xy"], shape(r["genes"])))
        task = setup["task"]
        return rows, within, f"{task['settings'].get('motor', '?')}, {task.get('broken', 'fail')}"
    finally:
        stored.close()


def _held(folder: Path) -> tuple[list, dict, int]:
    """What a run holds at its end (the GA: its population; MAP-Elites: its elites), MAP-Elites'
    statistics ({} for the GA) and the simulations spent by then."""
    source, _ = runs.load_result(folder)
    try:
        if hasattr(source, "elites"):
            stats = source.stats()
            return source.elites(), stats, stats["evaluations"]
        return list(source.population), {}, source.simulations
    finally:
        assert source.store is not None
        source.store.close()


def _first(rows, threshold: float) -> int | None:
    return next((sims for sims, speed, _ in rows if speed >= threshold), None)


def table(out: Path, budget: int, seeds: list[int]) -> str:
    recorded, spent, ends = {}, {}, {}
    profiles = set()
    for method in METHODS:
        for seed in seeds:
            folder = out / method / f"seed{seed}"
            if (folder / "ga.sqlite").exists():
                recorded[method, seed], spent[method, seed], profile = _recorded(folder / "ga.sqlite", budget)
                ends[method, seed] = _held(folder)
                profiles.add(profile)
    lines = [
        f"budget {budget} simulations a run; motor reading, broken-joint policy: {'; '.join(sorted(profiles)) or '-'}"
    ]
    head = ("method", "seed", "sims", "best m/min", "to 80%", "to GA best", "shapes", "held (at end)", "coverage", "QD")
    table_rows = [head]
    hits = {method: 0 for method in METHODS if method != "ga"}
    for (method, seed), rows in recorded.items():
        best = max((speed for _, speed, _ in rows), default=math.nan)
        plain = recorded.get(("ga", seed))
        plain_best = max((speed for _, speed, _ in plain), default=math.nan) if plain else math.nan
        to_plain = _first(rows, plain_best) if math.isfinite(plain_best) else None
        individuals, stats, end = ends[method, seed]
        fast = math.isfinite(plain_best)
        shapes = {s for _, speed, s in rows if speed >= 0.5 * plain_best} if fast else None
        held = {shape(i.genes) for i in individuals if i.outcome and i.outcome.speed_xy >= 0.5 * plain_best}
        kind = KIND[METHODS[method][0]]
        if kind == "learning" and to_plain is not None and to_plain <= TARGET:
            hits[method] += 1
        if kind == "map_elites" and fast and len(held) >= QD_TARGET:
            hits[method] += 1
        table_rows.append(
            (
                method,
                str(seed),
                str(spent[method, seed]),
                f"{best:.2f}",
                str(_first(rows, 0.8 * best)) if math.isfinite(best) else "-",
                "-" if to_plain is None else str(to_plain),
                "-" if shapes is None else str(len(shapes)),
                f"{len(held) if fast else '-'} ({end})",
                f"{stats['coverage']:.1%}" if stats else "",
                f"{stats['qd_score']:.1f}" if stats else "",
            )
        )
    widths = [max(len(r[i]) for r in table_rows) for i in range(len(head))]
    lines += ["  ".join(v.ljust(w) for v, w in zip(r, widths)).rstrip() for r in table_rows]
    for method, hit in hits.items():
        done = sum(1 for k, _ in recorded if k == method)
        if done and KIND[METHODS[method][0]] == "learning":
            lines.append(
                f"{method} matched the plain GA's best within {TARGET} simulations on {hit} of {done} seeds "
                "(target: 3 of 4)"
            )
        elif done:
            lines.append(
                f"{method} held {QD_TARGET} or more shapes at 50 % of the plain GA's best on {hit} of {done} seeds "
                "(target: at 20,000 evaluations)"
            )
    return "\n".join(lines)


def curves(out: Path, budget: int, seeds: list[int], png: Path) -> None:
    """The best speed so far against simulations of every stored run within the budget, one colour a
    method, written to png (docs/learning.md's figure)."""
    from neubot.viz import plots

    series, labels, colours = [], [], []
    for k, method in enumerate(METHODS):
        for seed in seeds:
            store = out / method / f"seed{seed}" / "ga.sqlite"
            if store.exists():
                rows, _, _ = _recorded(store, budget)
                series.append(([sims for sims, _, _ in rows], [speed for _, speed, _ in rows]))
                labels.append(f"{method} seed {seed}")
                colours.append(f"C{k % 10}")
    if not series:
        raise SystemExit(f"no run stored under {out}")
    fig = plots.best_speed_curves(
        series, labels, colours, mark=TARGET, title=f"set 1, best speed within {budget} simulations (dotted: {TARGET})"
    )
    part = png.with_name(png.name + ".part.png")  # written whole, then put in place
    fig.savefig(part, dpi=110)
    os.replace(part, png)
    print(f"wrote {png}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("command", choices=["run", "table"])
    p.add_argument("--budget", type=int, default=10_000, help="simulations a run")
    p.add_argument("--qd-budget", type=int, default=20_000, help="evaluations of a MAP-Elites run")
    p.add_argument("--out", type=Path, default=Path("runs/learning_study"), help="where the run stores are")
    p.add_argument("--seeds", default="1,2,3,4", help="comma-separated seeds of set 1")
    p.add_argument("--methods", default=",".join(METHODS), help="comma-separated, from: " + ", ".join(METHODS))
    p.add_argument("--population", type=int, help="N for the GA runs (default: the run files')")
    p.add_argument("--children", type=int, help="C for the GA runs (default: the run files')")
    p.add_argument("--workers", type=int, default=2, help="threads for the evaluations")
    p.add_argument("--motor", choices=["literal", "per_step"], help="Settings.motor (default: neubot's)")
    p.add_argument("--png", type=Path, help="also draw the best speed so far of every run to this file")
    args = p.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    if args.command == "run":
        methods = args.methods.split(",")
        unknown = sorted(set(methods) - set(METHODS))
        if unknown:
            p.error(f"--methods: unknown {unknown[0]!r}; known: {', '.join(METHODS)}")
        options = {"workers": args.workers}
        options.update({k: getattr(args, k) for k in ("population", "children") if getattr(args, k) is not None})
        budgets = {
            m: max(args.qd_budget, args.budget) if KIND[METHODS[m][0]] == "map_elites" else args.budget for m in METHODS
        }
        run_all(methods, seeds, budgets, args.out, options, args.motor)
    print(table(args.out, args.budget, seeds))
    if args.png:
        curves(args.out, args.budget, seeds, args.png)


if __name__ == "__main__":
    main()
