"""Command line: `neubot evolve` (the README's main job), `resume`, `best`, `runs`, `demo`, `simulate`."""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

from neubot.evolution.ga import EvaluationError


def _report(traj, wall: float, settle: float = 0.0) -> None:
    """What an episode did; the speeds over the part after `settle` seconds (what a task scores)."""
    print(f"status            {traj.status}")
    wall_text = f", {wall * 1e3:.1f} ms wall ({traj.steps / wall:,.0f} steps/s)" if wall > 0 else ""
    print(f"simulated         {traj.duration:g} s in {traj.steps} steps{wall_text}")
    scored = traj.after(settle) if settle > 0 else traj
    window = f"from t = {scored.t[0]:g} s to {scored.t[-1]:g} s" if settle > 0 else "the whole episode"
    print(f"start -> end (m)  {np.round(scored.com[0], 3)} -> {np.round(scored.com[-1], 3)} ({window})")
    print(
        f"speed (m/min)     {scored.horizontal_speed_m_per_min:.2f} horizontal, {scored.speed_m_per_min:.2f} net 3-D "
        f"(centre of mass, {window})"
    )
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
    from pathlib import Path

    import neubot as nb
    from neubot.evolution import runs
    from neubot.evolution.store import RunStore

    robot_file = Path(args.robot)
    store = runs.store_path(args.run or robot_file.parent)
    if args.run and not store.exists():
        raise ValueError(f"{args.run}: no run store (ga.sqlite) here")
    task, source = nb.Task(), "the defaults (no run beside the robot file)"
    if store.exists():  # a run's robot: simulate it as the run scored it
        stored = RunStore(store, writer=False)
        try:
            stored.verify()
            setup = stored.load_setup()
        finally:
            stored.close()
        if setup.get("task"):
            task, source = nb.Task.from_dict(setup["task"]), f"the run's, from {store}"
    if args.settings:
        task = task.replace(settings=nb.Settings.load(args.settings))
    changes = {k: getattr(args, k) for k in ("duration", "settle", "sample_every") if getattr(args, k) is not None}
    task = task.replace(**changes)
    robot = nb.Robot.load(robot_file, task.settings)
    if robot.controller is None and robot.actuated_joints:
        print(
            f"neubot: warning: {robot_file} has no controller (the thesis's structure format holds none): its "
            "joints hold still; a run's best_robot.json holds the evolved controller",
            file=sys.stderr,
        )
    joints = {
        "unbreakable": "do not break",
        "fail": "break (the robot fails)",
        "pieces": "break (it goes on in pieces)",
    }
    print(
        f"task              {task.settle:g} s of settling, then {task.duration:g} s scored ({source}); "
        f"joints {joints[task.broken]}"
    )
    t0 = time.perf_counter()
    traj = task.simulate(robot)
    _report(traj, time.perf_counter() - t0, task.settle)
    return 0 if traj.ok else 1


def _evolve(args) -> int:
    from dataclasses import replace

    from neubot.evolution import runfile, runs
    from neubot.evolution.map_elites import Options

    runs_ = runfile.load_runs(args.run_file, seed=args.seed)
    changes = {
        k: getattr(args, k) for k in ("population", "children", "workers", "executor") if getattr(args, k) is not None
    }
    if changes:
        runs_ = [replace(r, **changes) for r in runs_]
        for r in runs_:
            try:
                runfile.check_run(r)
            except (TypeError, ValueError) as e:
                raise ValueError(f"{args.run_file}: seed {r.seed}: {e}") from None
    qd = bool(runs_[0].map_elites)
    if (args.generations if qd else args.evaluations) is not None:
        raise ValueError(
            f"{args.run_file}: a {'MAP-Elites' if qd else 'GA'} run counts "
            f"{'evaluations: give --evaluations' if qd else 'generations: give --generations'}"
        )
    base = args.out or f"runs/{runs_[0].name}"
    for run in runs_:
        out = f"{base}/seed{run.seed}"
        total = run.generations if args.generations is None else args.generations
        method = (
            f"MAP-Elites over {', '.join(Options(**run.map_elites).descriptors)}, up to "
            f"{run.evaluations if args.evaluations is None else args.evaluations} evaluations"
            if qd
            else f"N {run.population}, C {run.children}, {total} generation{'s' * (total != 1)} in all, "
            f"{run.selection} selection"
        )
        print(
            f"neubot evolve: {run.name}, seed {run.seed}: genome {run.kind}{_options(run.genome)}, {method}, "
            f"fitness {run.fitness or 'default'}{_learning(run)}, {run.workers} {run.executor} -> {out}",
            flush=True,
        )
        result = runs.evolve(run, out, generations=total, views=not args.no_views, evaluations=args.evaluations)
        if result.ga.store is not None:
            result.ga.store.close()  # the run is done: its lock goes (nothing is left beside the store)
        print(result.summary())
        if result.trajectory is not None:
            _report(result.trajectory, 0.0, result.ga.task.settle if result.ga.task else 0.0)
        print(f"wrote {out}: ga.sqlite (every individual), " + ", ".join(_written(result, args.no_views)))
    if len(runs_) > 1:
        print(runs.format_table(runs.runs_table(base)))
    flag = "--evaluations N" if qd else "--generations N"
    more = f"{flag} (more than {result.ga.evaluations if qd else total})"
    print(
        f"next: open {out}/best.html in a browser (the best robot swimming); `neubot runs {base}` tabulates the "
        f"runs; the same command with {more} takes the run further"
        if not args.no_views and runs_[-1].kind != "oscillator"
        else f"next: `neubot runs {base}` tabulates the runs; the same command with {flag} continues"
    )
    return 0


def _learning(run) -> str:
    learning = run.make_learning()
    if learning is None:
        return ""
    who = "a body" if learning.share == 1 else f"for the best {learning.share:.0%} of the new bodies"
    return f", {learning.mode} learning of {learning.budget} trials {who}"


def _options(genome: dict) -> str:
    options = ", ".join(f"{k} {v}" for k, v in genome.items() if k != "kind")
    return f" ({options})" if options else ""


def _written(result, no_views: bool) -> list[str]:
    files = ["best_genes.json", "history.csv"]
    if result.trajectory is not None:
        files[1:1] = ["best_robot.json", "best_robot.txt", "best_trajectory.npz"]
        files += [] if no_views else ["best.html", "best.gif"]
    if result.run.map_elites:
        files += ["elites.csv", "curves.csv"] + ([] if no_views else ["elites.html", "elites/"])
    return files


def _resume(args) -> int:
    from neubot.evolution import runs

    store = runs.store_path(args.run)
    _, run = runs.load_result(store)
    if store.name != "ga.sqlite":
        raise ValueError(f"{store}: a run's store is its folder's ga.sqlite; give the folder that holds it")
    folder = store.parent
    total = run.generations if args.generations is None else args.generations
    evaluations = run.evaluations if args.evaluations is None else args.evaluations
    budget = f"{evaluations} evaluations" if run.map_elites else f"{total} generations"
    print(f"neubot resume: {run.name} seed {run.seed} in {folder}, up to {budget} in all", flush=True)
    result = runs.evolve(run, folder, generations=total, views=not args.no_views, evaluations=evaluations)
    if result.ga.store is not None:
        result.ga.store.close()
    print(result.summary())
    return 0


def _best(args) -> int:
    from neubot.evolution import runs

    ga, run = runs.load_result(args.run)
    traj = ga.simulate() if ga.task is not None else None
    written = runs.write_best(
        ga, traj, args.out, views=not args.no_views, name=f"{run.name} seed {run.seed}", top=args.top
    )
    best = ga.best
    speed = f", {runs.best_speeds(best)}" if traj else ""
    print(f"best of {args.run} at generation {ga.generation}: individual {best.id}, fitness {best.fitness:.3f}{speed}")
    for path in written:
        print(f"wrote {path}")
    return 0


def _runs(args) -> int:
    from neubot.evolution import runs

    rows = runs.runs_table(args.folder)
    if not rows:
        print(f"no run stores (ga.sqlite) under {args.folder}")
        return 1
    print(runs.table_csv(rows) if args.csv else runs.format_table(rows), end="\n" * (not args.csv))
    return 0


class _DefaultsFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows an option's default, except where it has none to show (None, a switch that is off)."""

    def _get_help_string(self, action):
        if action.default is None or action.default is False or action.required:
            return action.help
        return super()._get_help_string(action)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="neubot", description="Simulate and evolve underwater modular robots.")
    sub = p.add_subparsers(dest="command", required=True)
    fmt = _DefaultsFormatter  # every option's help shows its default

    d = sub.add_parser("demo", help="simulate a predefined robot swimming and print what it did", formatter_class=fmt)
    d.add_argument("--modules", type=int, default=6, help="modules of the snake")
    d.add_argument("--amplitude", type=float, default=3.0, help="of the sine setpoint [rad]")
    d.add_argument("--frequency", type=float, default=1.0, help="[Hz]")
    d.add_argument("--phase-lag", type=float, default=2.5, help="between successive joints [rad]")
    d.add_argument("--duration", type=float, default=30.0, help="[s]")
    d.add_argument("--settings", help="a settings file (thesis Table A.1 grammar)")
    d.set_defaults(handler=_demo)

    s = sub.add_parser("simulate", help="simulate a robot file (.json or thesis structure format)", formatter_class=fmt)
    s.add_argument("robot", help="a robot file; one in a run's folder is simulated as that run scored it")
    s.add_argument("--run", help="the run (folder or ga.sqlite) whose task to use; default: the robot file's folder")
    s.add_argument("--duration", type=float, help="[s] scored, after the settling; default: the run's, or 30")
    s.add_argument("--settle", type=float, help="[s] simulated before the scored part; default: the run's, or 0")
    s.add_argument("--sample-every", type=float, help="[s] between recorded samples; default: the run's, or 1")
    s.add_argument("--settings", help="a settings file (thesis Table A.1 grammar); default: the run's")
    s.set_defaults(handler=_simulate)

    e = sub.add_parser(
        "evolve",
        formatter_class=fmt,
        help="run the evolution a run file describes (thesis ch. 8-11: examples/runs/*.toml)",
        description="Every run of RUN_FILE (one per seed; only the --seed one if given) into OUT/seedN, "
        "each continued where it stopped if its store exists. Run files: neubot.evolution.runfile.",
    )
    e.add_argument("run_file", help="a TOML run file, e.g. examples/runs/set1.toml")
    e.add_argument(
        "--generations", type=int, help="generations in all (a stored run continues up to this); default: the file's"
    )
    e.add_argument(
        "--evaluations", type=int, help="MAP-Elites runs: evaluations in all (as --generations); default: the file's"
    )
    e.add_argument(
        "--seed", type=int, help="only this seed's run (a seed the file does not list takes its first seed's values)"
    )
    e.add_argument("--out", help="output folder; default: runs/NAME")
    e.add_argument("--population", type=int, help="N, the population size; default: the file's")
    e.add_argument("--children", type=int, help="C, children a generation; default: the file's")
    e.add_argument("--workers", type=int, help="evaluations in parallel; default: the file's")
    e.add_argument(
        "--executor", choices=["threads", "processes", "dask"], help="where evaluations run; default: the file's"
    )
    e.add_argument("--no-views", action="store_true", help="skip best.html and best.gif")
    e.set_defaults(handler=_evolve)

    r = sub.add_parser("resume", formatter_class=fmt, help="continue a stored co-evolution run")
    r.add_argument("run", help="a run folder (holding ga.sqlite) or its ga.sqlite")
    r.add_argument("--generations", type=int, default=None, help="generations in all (default: the run's)")
    r.add_argument("--evaluations", type=int, help="MAP-Elites runs: evaluations in all (default: the run's)")
    r.add_argument("--no-views", action="store_true", help="skip best.html and best.gif")
    r.set_defaults(handler=_resume)

    b = sub.add_parser("best", formatter_class=fmt, help="write the best robot of a stored run")
    b.add_argument("run", help="a run folder (holding ga.sqlite) or its ga.sqlite")
    b.add_argument("--out", required=True, help="folder for best_robot.json, .txt, best.html, best.gif, ...")
    b.add_argument("--no-views", action="store_true", help="skip best.html and best.gif")
    b.add_argument("--top", type=int, default=12, help="MAP-Elites runs: elites whose 3D page the gallery links")
    b.set_defaults(handler=_best)

    t = sub.add_parser("runs", formatter_class=fmt, help="a table of the runs stored under a folder")
    t.add_argument("folder", help="a folder holding run folders (each with its ga.sqlite), e.g. runs/set1")
    t.add_argument("--csv", action="store_true", help="CSV instead of aligned text")
    t.set_defaults(handler=_runs)

    argv = sys.argv[1:] if argv is None else list(argv)
    if argv == ["evolve"]:  # bare: the usage, not a default run
        sub.choices["evolve"].print_help()
        return 2
    args = p.parse_args(argv)
    try:
        return args.handler(args)
    except (ValueError, OSError, EvaluationError) as e:
        print(f"neubot: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(
            "neubot: stopped. Every finished generation is stored: the same command continues the run.",
            file=sys.stderr,
        )
        return 130


if __name__ == "__main__":
    sys.exit(main())
