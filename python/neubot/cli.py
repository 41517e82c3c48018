"""Command line: `neubot evolve` (the README's main job), `resume`, `best`, `runs`, `demo`, `simulate`."""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from .ga import EvaluationError


def _report(traj, wall: float) -> None:
    print(f"status            {traj.status}")
    wall_text = f", {wall * 1e3:.1f} ms wall ({traj.steps / wall:,.0f} steps/s)" if wall > 0 else ""
    print(f"simulated         {traj.duration:g} s in {traj.steps} steps{wall_text}")
    print(f"start -> end (m)  {np.round(traj.com[0], 3)} -> {np.round(traj.com[-1], 3)}")
    print(f"net speed         {traj.speed_m_per_min:.2f} m/min")
    for e in traj.events:
        joint = f"joint {e.joint} " if e.joint >= 0 else ""
        where = f"modules {e.modules} faces {e.faces} " if e.modules[0] >= 0 else ""
        print(f"event             t={e.t:.2f} s {e.kind} {joint}{where}{e.detail}")


def _demo(args) -> int:
    import neubot as nb

    settings = nb.Settings.load(args.settings) if args.settings else nb.Settings()
    robot = nb.structures.snake(args.modules).with_controller(
        nb.SineController(amplitude=args.amplitude, frequency=args.frequency, phase_lag=args.phase_lag)
    )
    print(
        f"neubot demo: a {args.modules}-module snake with a sine controller "
        f"(amplitude {args.amplitude} rad, {args.frequency} Hz, phase lag {args.phase_lag} rad), "
        f"{args.duration:g} s in water"
    )
    t0 = time.perf_counter()
    traj = nb.simulate(robot, settings=settings, duration=args.duration, sample_every=1.0)
    _report(traj, time.perf_counter() - t0)
    return 0 if traj.ok else 1


def _simulate(args) -> int:
    import neubot as nb

    settings = nb.Settings.load(args.settings) if args.settings else nb.Settings()
    robot = nb.Robot.load(args.robot, settings)
    t0 = time.perf_counter()
    traj = nb.simulate(robot, settings=settings, duration=args.duration, sample_every=args.sample_every)
    _report(traj, time.perf_counter() - t0)
    return 0 if traj.ok else 1


def _evolve(args) -> int:
    if args.config:
        return _evolve_config(args)
    from . import experiments
    from .settings import Settings

    settings = Settings.load(args.settings) if args.settings else Settings()
    generations = 30 if args.generations is None else args.generations
    seed = 1 if args.seed is None else args.seed
    out = args.out or f"runs/{args.structure}-{args.controller}-seed{seed}"
    print(
        f"neubot evolve: the {args.controller} controller of the {args.structure} (thesis ch. "
        f"{'10' if args.controller == 'cpg' else '8'}), fitness no. {args.fitness} of Table 10.1, "
        f"population {args.population}, {args.children} children a generation, {generations} "
        f"generations in all, seed {seed}, {args.threads} threads"
    )
    result = experiments.evolve(
        args.structure,
        args.controller,
        args.fitness,
        generations,
        args.population,
        args.children,
        seed,
        args.threads,
        settings,
        out=out,
    )
    print(result.summary())
    _report(result.trajectory, 0.0)
    print(
        f"wrote {out}/best_genes.json, best_robot.json, best_trajectory.npz, history.csv and ga.sqlite "
        f"(the same command with a larger --generations continues the run)"
    )
    return 0


def _evolve_config(args) -> int:
    from dataclasses import replace

    from . import coevolution

    runs = coevolution.load_runs(args.config)
    if args.seed is not None:
        runs = [r for r in runs if r.seed == args.seed]
        if not runs:
            raise ValueError(f"{args.config}: no run has seed {args.seed}")
    if args.workers is not None:
        runs = [replace(r, workers=args.workers) for r in runs]
    if args.executor is not None:
        runs = [replace(r, executor=args.executor) for r in runs]
    base = args.out or f"runs/{runs[0].name}"
    for run in runs:
        out = f"{base}/seed{run.seed}"
        total = run.generations if args.generations is None else args.generations
        print(
            f"neubot evolve: {run.name}, seed {run.seed} (thesis ch. 11): N {run.population}, C {run.children}, "
            f"{total} generations in all, {run.selection} selection, fitness {run.fitness}, genome "
            f"{run.genome}, {run.workers} {run.executor} -> {out}",
            flush=True,
        )
        result = coevolution.evolve(run, out, generations=total, views=not args.no_views)
        print(result.summary())
        print(
            f"wrote {out}: ga.sqlite (every individual), best_robot.json, best_robot.txt, best_genes.json, "
            f"best_trajectory.npz, history.csv{'' if args.no_views else ', best.html, best.gif'}"
        )
    if len(runs) > 1:
        print(coevolution.format_table(coevolution.runs_table(base)))
    return 0


def _resume(args) -> int:
    from . import coevolution

    _, run = coevolution.load_result(args.run)
    folder = coevolution.store_path(args.run).parent
    total = run.generations if args.generations is None else args.generations
    print(f"neubot resume: {run.name} seed {run.seed} in {folder}, up to {total} generations in all", flush=True)
    result = coevolution.evolve(run, folder, generations=total, views=not args.no_views)
    print(result.summary())
    return 0


def _best(args) -> int:
    from . import coevolution

    ga, _ = coevolution.load_result(args.run)
    traj = ga.genome.simulate(ga.best.genes)
    written = coevolution.write_best(ga, traj, args.out, views=not args.no_views)
    best = ga.best
    print(
        f"best of {args.run} at generation {ga.generation}: individual {best.id}, fitness {best.fitness:.3f}, "
        f"{traj.after(ga.genome.settle).speed_m_per_min:.2f} m/min, {best.robot.n_modules} modules"
    )
    for path in written:
        print(f"wrote {path}")
    return 0


def _runs(args) -> int:
    from . import coevolution

    rows = coevolution.runs_table(args.folder)
    if not rows:
        print(f"no run stores (ga.sqlite) under {args.folder}")
        return 1
    print(coevolution.table_csv(rows) if args.csv else coevolution.format_table(rows), end="\n" * (not args.csv))
    return 0


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="neubot", description="Simulate and evolve underwater modular robots.")
    sub = p.add_subparsers(dest="command", required=True)
    fmt = argparse.ArgumentDefaultsHelpFormatter  # every option's help shows its default

    d = sub.add_parser("demo", help="simulate a predefined robot swimming and print what it did", formatter_class=fmt)
    d.add_argument("--modules", type=int, default=6, help="modules of the snake")
    d.add_argument("--amplitude", type=float, default=3.0, help="of the sine setpoint [rad]")
    d.add_argument("--frequency", type=float, default=1.0, help="[Hz]")
    d.add_argument("--phase-lag", type=float, default=2.5, help="between successive joints [rad]")
    d.add_argument("--duration", type=float, default=30.0, help="[s]")
    d.add_argument("--settings", help="a settings file (thesis Table A.1 grammar)")
    d.set_defaults(handler=_demo)

    s = sub.add_parser("simulate", help="simulate a robot file (.json or thesis structure format)", formatter_class=fmt)
    s.add_argument("robot", help="a robot file")
    s.add_argument("--duration", type=float, default=30.0, help="[s]")
    s.add_argument("--sample-every", type=float, default=1.0, help="[s] between recorded samples")
    s.add_argument("--settings", help="a settings file (thesis Table A.1 grammar)")
    s.set_defaults(handler=_simulate)

    e = sub.add_parser(
        "evolve",
        formatter_class=fmt,
        help="co-evolve body and brain from a run file (thesis ch. 11), or evolve the controller "
        "of a predefined robot (ch. 8, 10)",
        description="With CONFIG (a TOML run file, e.g. examples/runs/set1.toml): every run of it "
        "(or the one of --seed) into OUT/seedN, each continued where it stopped if its "
        "store exists. Without: the --structure options.",
    )
    e.add_argument("config", nargs="?", help="a TOML run file (see neubot.coevolution)")
    e.add_argument(
        "--generations",
        type=int,
        default=None,
        help="generations in all (a stored run continues up to this); default: the run file's, or 30",
    )
    e.add_argument("--seed", type=int, default=None, help="with CONFIG: only the run of this seed; else the seed (1)")
    e.add_argument("--out", help="output folder (default runs/NAME, or runs/STRUCTURE-CONTROLLER-seedSEED)")
    e.add_argument("--workers", type=int, default=None, help="with CONFIG: evaluations in parallel (the file's)")
    e.add_argument(
        "--executor",
        choices=["threads", "processes", "dask"],
        default=None,
        help="with CONFIG: where evaluations run (the file's)",
    )
    e.add_argument("--no-views", action="store_true", help="with CONFIG: skip best.html and best.gif")
    e.add_argument(
        "--structure",
        default="snake",
        choices=["snake", "tetrapod", "arrow", "spiral"],
        help="without CONFIG: the predefined robot (ch. 10)",
    )
    e.add_argument("--controller", default="cpg", choices=["cpg", "sine"], help="without CONFIG: ch. 10 or 8")
    e.add_argument(
        "--fitness", type=int, default=1, choices=[1, 2, 3, 4, 5], help="without CONFIG: the Table 10.1 number"
    )
    e.add_argument("--population", type=int, default=100, help="without CONFIG: N")
    e.add_argument("--children", type=int, default=50, help="without CONFIG: C, children a generation")
    e.add_argument("--threads", type=int, default=2, help="without CONFIG: evaluations in parallel")
    e.add_argument("--settings", help="without CONFIG: a settings file (thesis Table A.1 grammar)")
    e.set_defaults(handler=_evolve)

    r = sub.add_parser("resume", formatter_class=fmt, help="continue a stored co-evolution run")
    r.add_argument("run", help="a run folder (holding ga.sqlite) or its ga.sqlite")
    r.add_argument("--generations", type=int, default=None, help="generations in all (default: the run's)")
    r.add_argument("--no-views", action="store_true", help="skip best.html and best.gif")
    r.set_defaults(handler=_resume)

    b = sub.add_parser("best", formatter_class=fmt, help="write the best robot of a stored run")
    b.add_argument("run", help="a run folder (holding ga.sqlite) or its ga.sqlite")
    b.add_argument("--out", required=True, help="folder for best_robot.json, .txt, best.html, best.gif, ...")
    b.add_argument("--no-views", action="store_true", help="skip best.html and best.gif")
    b.set_defaults(handler=_best)

    t = sub.add_parser("runs", formatter_class=fmt, help="a table of the runs stored under a folder")
    t.add_argument("folder")
    t.add_argument("--csv", action="store_true", help="CSV instead of aligned text")
    t.set_defaults(handler=_runs)

    args = p.parse_args(argv)
    try:
        return args.handler(args)
    except (ValueError, OSError, EvaluationError) as e:
        print(f"neubot: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
