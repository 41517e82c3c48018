"""Evolve the coupled CPG of a predefined robot (thesis ch. 10), or its sine baseline (ch. 8), and report
its speed.

    .venv/bin/python examples/evolve_predefined.py snake      # or tetrapod, arrow, spiral
    .venv/bin/python examples/evolve_predefined.py all        # the four, one after the other
    .venv/bin/python examples/evolve_predefined.py snake --controller sine

Each is a run file of examples/runs/ (STRUCTURE_cpg.toml, or sine_snake.toml with the structure changed)
run by neubot.evolution.runs, as `neubot evolve` runs it, at a smaller budget. The thesis ran 1000
generations of N = 100, C = 50 (the run files: 300); the default budget here (N = 40, C = 20, 40
generations) takes minutes on 2 cores. --motor and --broken change the physics and the broken-joint
policy (docs/predefined.md compares them). Results go to
OUT/<structure>-<controller>-f<fitness>[-<motor>][-<broken>]-seed<seed>/ (OUT: --out, default runs);
running the same command again continues a stored run.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

import neubot as nb
from neubot.evolution import runfile, runs

RUN_FILES = Path(__file__).resolve().parent / "runs"


def predefined_run(structure: str, controller: str, seed: int, **changes) -> runfile.Run:
    """The run of examples/runs/ for this structure and controller (cpg: ch. 10, sine: ch. 8), for `seed`,
    with `changes` to its fields (generations, population, fitness, ...), checked."""
    name = f"{structure}_cpg.toml" if controller == "cpg" else "sine_snake.toml"
    (run,) = runfile.load_runs(RUN_FILES / name, seed=seed)
    if run.genome["structure"] != structure:  # the sine baseline runs on any structure (one file holds it)
        changes.update(name=f"sine-{structure}", genome={**run.genome, "structure": structure})
    run = replace(run, **changes)
    runfile.check_run(run)
    return run


def main(structure: str | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument(
        "structure",
        nargs="?" if structure else None,
        default=structure,
        choices=sorted(nb.structures.STRUCTURES) + ["all"],
    )
    p.add_argument("--controller", default="cpg", choices=["cpg", "sine"])
    p.add_argument("--fitness", type=int, default=1, help="Table 10.1 number")
    p.add_argument("--generations", type=int, default=40)
    p.add_argument("--population", type=int, default=40)
    p.add_argument("--children", type=int, default=20)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--motor", choices=["per_step", "literal"], help="Settings.motor (default: the default's)")
    p.add_argument("--broken", choices=["fail", "pieces", "unbreakable"], help="Task.broken (default: the run file's)")
    p.add_argument("--workers", "--threads", type=int, default=2, help="threads for the evaluations")
    p.add_argument("--out", type=Path, default=Path("runs"), help="the folder of the run folders")
    args = p.parse_args()
    names = sorted(nb.structures.STRUCTURES) if args.structure == "all" else [args.structure]
    motor = {} if args.motor is None else {"motor": args.motor}
    broken = {} if args.broken is None else {"broken": args.broken}
    for name in names:
        run = predefined_run(
            name,
            args.controller,
            args.seed,
            fitness=args.fitness,
            generations=args.generations,
            population=args.population,
            children=args.children,
            workers=args.workers,
        )
        run = replace(run, settings={**run.settings, **motor}, task={**run.task, **broken})
        tag = "".join(f"-{v}" for v in (args.motor, args.broken) if v)
        r = runs.evolve(run, args.out / f"{name}-{args.controller}-f{args.fitness}{tag}-seed{args.seed}")
        d = r.trajectory.displacement
        print(r.summary(), f"[motor {r.ga.task.settings.motor}, broken {r.ga.task.broken}]")
        outcome = r.ga.best.outcome
        print(
            f"   the best's evaluation: {outcome.status if outcome else '-'}; its replay: displacement "
            f"{d.round(3)} m over {r.trajectory.duration:g} s, {len(r.trajectory.events)} events; written to {r.out}",
            flush=True,
        )


if __name__ == "__main__":
    main()
