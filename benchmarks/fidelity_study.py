"""Issue 17's study: which motor reading and scoring reproduce ch. 11's 9-11 m/min co-evolved robots.

Every candidate profile (a reading of the thesis where it is ambiguous: the PID, the broken-joint rule,
the selection) runs the thesis's first set (examples/runs/set1.toml, its seeds 1-4: INM 5, 5, 5, 3) and
rotation (rotation.toml, seeds 1-3: INM 5, 5, 7) in run stores under OUT/PROFILE/{set1,rotation}/seedN.
Every run resumes where it stopped, so the study can run in the background over several sessions:

    python benchmarks/fidelity_study.py run --generations 150 [--profiles literal-fail,...] [--out DIR]
    python benchmarks/fidelity_study.py table [--out DIR] [--at 150]   # from the stores, any time

The long runs (all eight seeds of sets 1 and 4 to 1,000 generations, the six of rotation to 300) use the
same stores, so they go on where they stopped; `--seeds 5,6` takes some of the run file's seeds:

    python benchmarks/fidelity_study.py run --profiles perstep-unbreakable --sets set1,set4 --seeds all \
        --generations 1000
    python benchmarks/fidelity_study.py run --profiles perstep-torque-onoff-unbreakable --sets rotation \
        --seeds all --generations 300

The table gives, per profile and set, the best robot's speeds by every measure (net 3-D, horizontal,
centre-of-mass path, head path; neubot.Trajectory), its modules and straightness (horizontal net /
path), and over all evaluations the shares that tripped the angular-speed guard ("unstable"), broke a
joint, or were stacked at placement, beside the thesis's figures.
"""

from __future__ import annotations

import argparse
import json
import math
import sqlite3
import time
from dataclasses import replace
from pathlib import Path

from neubot.evolution import runfile, runs

RUNS = Path(__file__).resolve().parents[1] / "examples" / "runs"
# Set -> (run file, the study's seeds); `--seeds all` takes every seed of the run file.
SETS = {
    "set1": ("set1.toml", (1, 2, 3, 4)),
    "set4": ("set4.toml", (1, 2, 3, 4)),
    "rotation": ("rotation.toml", (1, 2, 3)),
}
STUDY_SETS = ("set1", "rotation")
# Profile -> ([settings], [task], [ga], [genome]) changes to the run file. The K_D sweep keeps K_P and
# scales K_D so that the joint's lag K_D / K_P is 0.7 s (Table A.4 read literally), 0.35 s and 0.175 s.
# torque-onoff reads ch. 11.6 as Table A.4 writes it: rot_vel a torque, one on/off gene per joint.
# Every profile names its motor reading and its broken-joint policy, as the defaults changed (motor:
# literal until 0.3, per_step since; broken: fail until 0.4, unbreakable since).
LITERAL, PER_STEP = {"motor": "literal"}, {"motor": "per_step"}
FAIL, PIECES, UNBREAKABLE = {"broken": "fail"}, {"broken": "pieces"}, {"broken": "unbreakable"}
TORQUE_ONOFF = {"rot_drive": "torque", "rot_gene": "on_off"}
PROFILES = {
    "literal-fail": (LITERAL, FAIL, {}, {}),
    "literal-pieces": (LITERAL, PIECES, {}, {}),
    "perstep-fail": (PER_STEP, FAIL, {}, {}),
    "perstep-pieces": (PER_STEP, PIECES, {}, {}),
    "perstep-unbreakable": (PER_STEP, UNBREAKABLE, {}, {}),
    # the same, under the tree solver, whose LCP does not fail where ODE's dense one does (docs/physics.md)
    "perstep-unbreakable-tree": ({**PER_STEP, "solver": "tree"}, UNBREAKABLE, {}, {}),
    # and with the network stepped once a physics step (Settings.cpg_dt; docs/oscillators.md): the fastest
    # profile, issue 21's one-run budget
    "perstep-unbreakable-tree-cpg7.5": ({**PER_STEP, "solver": "tree", "cpg_dt": 0.0075}, UNBREAKABLE, {}, {}),
    # and with 8 contact points a pair of modules (Settings.module_contacts; docs/physics.md, "Fewer contact
    # points"): a change of model, timed against the 20 minutes
    "perstep-unbreakable-tree-cpg7.5-contacts8": (
        {**PER_STEP, "solver": "tree", "cpg_dt": 0.0075, "module_contacts": 8},
        UNBREAKABLE,
        {},
        {},
    ),
    "kd0.35-fail": ({**LITERAL, "kd": 0.035}, FAIL, {}, {}),
    "kd0.175-fail": ({**LITERAL, "kd": 0.0175}, FAIL, {}, {}),
    "torque-onoff-fail": (LITERAL, FAIL, {}, TORQUE_ONOFF),
    "perstep-torque-onoff-fail": (PER_STEP, FAIL, {}, TORQUE_ONOFF),
    "perstep-torque-onoff-unbreakable": (PER_STEP, UNBREAKABLE, {}, TORQUE_ONOFF),
}
ROTATION_READING = ("rot_drive", "rot_torque", "rot_gene")  # the profiles' own, not the run file's
# profiles that change nothing in the other sets
ONLY = {name: ("rotation",) for name, profile in PROFILES.items() if profile[3]}
TARGET = 9.0  # [m/min] horizontal: the thesis's slowest figure for set 1 (ch. 11.4)
THESIS = {  # ch. 11.4 and 11.6: the best speeds the thesis reports [m/min]
    "set1": "9.5, 11, 9 (three of its eight runs); robots of 4-6 modules",
    "set4": "10.3 (6 modules) and 10 (7 modules, 4 joints actuated) of eight runs; most best robots use no solid joint",
    "rotation": "9.25 (a 4-module propeller, in all six runs)",
}


def the_runs(profile: str, set_name: str, seeds: str = "study") -> list[runfile.Run]:
    """The set's runs under the profile; `seeds`: "study" (the study's), "all" (the run file's) or "5,6"."""
    settings, task, ga, genome = PROFILES[profile]
    file, study = SETS[set_name]
    chosen = runfile.load_runs(RUNS / file)
    if seeds != "all":
        wanted = study if seeds == "study" else {int(s) for s in seeds.split(",")}
        chosen = [run for run in chosen if run.seed in wanted]
    out = []
    for run in chosen:
        run = replace(
            run,
            name=f"{profile}-{set_name}",
            settings={**run.settings, **settings},
            task={**run.task, **task},
            # the rotation readings only where the profile gives them (rotation.toml's are its choice)
            genome={**{k: v for k, v in run.genome.items() if k not in ROTATION_READING}, **genome},
            **ga,
        )
        runfile.check_run(run)
        out.append(run)
    return out


def run_all(profiles: list[str], sets: list[str], seeds: str, generations: int, out: Path, workers: int) -> None:
    for profile in profiles:
        for set_name in (s for s in sets if s in ONLY.get(profile, SETS)):
            for run in the_runs(profile, set_name, seeds):
                folder = out / profile / set_name / f"seed{run.seed}"
                t0 = time.perf_counter()
                result = runs.evolve(replace(run, workers=workers), folder, generations=generations, views=False)
                print(
                    f"{profile} {set_name} seed {run.seed}: {result.summary()} ({time.perf_counter() - t0:.0f} s)",
                    flush=True,
                )


def _summary(store: Path, at: int | None) -> dict | None:
    """The run's best robot and its evaluation shares, up to generation `at` (None: all of the run)."""
    upto = (1 << 62) if at is None else at
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    try:
        gens = db.execute("SELECT MAX(generation) FROM generations WHERE generation <= ?", (upto,)).fetchone()[0]
        best = db.execute(
            "SELECT speed, speed_xy, path_speed, head_speed, modules, genes FROM individuals WHERE fitness IS NOT NULL "
            "AND generation <= ? ORDER BY fitness DESC, id LIMIT 1",
            (upto,),
        ).fetchone()
        counts = dict(
            db.execute(
                "SELECT status, COUNT(*) FROM individuals WHERE generation <= ? GROUP BY status", (upto,)
            ).fetchall()
        )
        broken = db.execute(
            "SELECT COUNT(*) FROM individuals WHERE broken = 1 AND generation <= ?", (upto,)
        ).fetchone()[0]
    finally:
        db.close()
    if best is None:
        return None
    n = sum(counts.values())
    speed, speed_xy, path_speed, head_speed, modules, genes = best
    return {
        "generations": gens,
        "speed": speed,
        "speed_xy": speed_xy,
        "path_speed": path_speed,
        "head_speed": head_speed,
        "modules": modules,
        "actuated": _actuated(json.loads(genes)),
        "straightness": speed_xy / path_speed if path_speed else math.nan,
        "unstable": counts.get("unstable", 0) / n,
        "broken": broken / n,
        "stacked": counts.get("stacked", 0) / n,
    }


def _actuated(genes: dict) -> int | None:
    """The joints with a motor of a tree genome's robot: every node below the root but the solid ones
    (set 4's gene); None for other genomes."""
    if "tree" not in genes:
        return None

    def below(node: dict) -> int:
        children = [c for c in node.get("children", []) if c is not None]  # a slot per face, None: empty
        return sum((not child.get("solid", False)) + below(child) for child in children)

    return below(genes["tree"])


def _row(profile: str, set_name: str, runs: str, best: dict, found: list[dict]) -> tuple:
    """A table row: `best`'s speeds and shape, the target's counts and the mean shares over `found`."""
    mean = {k: sum(s[k] for s in found) / len(found) for k in ("unstable", "broken", "stacked")}
    return (
        profile,
        set_name,
        runs,
        f"{min(s['generations'] for s in found)}",
        f"{best['speed']:.2f}",
        f"{best['speed_xy']:.2f}",
        f"{best['path_speed']:.2f}",
        f"{best['head_speed']:.2f}",
        str(best["modules"]),
        "-" if best["actuated"] is None else str(best["actuated"]),
        f"{best['straightness']:.2f}",
        f"{sum(s['speed_xy'] >= TARGET for s in found)} of {len(found)}",
        f"{sum(s['speed'] >= TARGET for s in found)} of {len(found)}",
        f"{mean['unstable']:.1%}",
        f"{mean['broken']:.1%}",
        f"{mean['stacked']:.1%}",
    )


def table(out: Path, at: int | None = None, each: bool = False) -> str:
    """The study's table; `each`: a row per run below each profile and set's."""
    head = (
        "profile",
        "set",
        "runs",
        "gens",
        "3-D",
        "horiz.",
        "path",
        "head",
        "modules",
        "actuated",
        "straight",
        ">= 9",
        ">= 9 3-D",
        "unstable",
        "broken",
        "stacked",
    )
    rows = [head]
    for profile in PROFILES:
        for set_name in ONLY.get(profile, SETS):
            stores = sorted((out / profile / set_name).glob("seed*/ga.sqlite"), key=lambda p: int(p.parent.name[4:]))
            summaries = [(p.parent.name, _summary(p, at)) for p in stores]
            seeds = [seed for seed, s in summaries if s is not None]
            found = [s for _, s in summaries if s is not None]
            if not found:
                continue
            best = max(found, key=lambda s: s["speed_xy"])  # the fastest run by horizontal speed
            rows.append(_row(profile, set_name, str(len(found)), best, found))
            if each:
                rows += [_row("", "", seed, s, [s]) for seed, s in zip(seeds, found)]
    widths = [max(len(r[i]) for r in rows) for i in range(len(head))]
    text = "\n".join("  ".join(v.ljust(w) for v, w in zip(r, widths)) for r in rows)
    notes = "\n".join(f"thesis, {k}: {v}" for k, v in THESIS.items())
    upto = "" if at is None else f" up to generation {at}"
    return (
        f"{text}\n(speeds [m/min] of the best robot of the fastest run by horizontal speed, over the scored "
        f"30 s; >= 9: the runs whose best robot swims {TARGET:g} m/min or more horizontally, the issue's target "
        f"being 6 of 8 on set 1, and by net 3-D displacement, which counts climbing and sinking; shares over "
        f"every evaluation of the runs{upto})\n{notes}"
    )


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("command", choices=["run", "table"])
    p.add_argument("--generations", type=int, default=150, help="generations in all for each run")
    p.add_argument("--profiles", default=",".join(PROFILES), help="comma-separated, from: " + ", ".join(PROFILES))
    p.add_argument("--out", type=Path, default=Path("runs/fidelity"), help="where the run stores are")
    p.add_argument("--sets", default=",".join(STUDY_SETS), help="comma-separated, from: " + ", ".join(SETS))
    p.add_argument(
        "--seeds",
        default="study",
        help="the study's seeds (study), the run file's (all), or a comma-separated list of the run file's seeds",
    )
    p.add_argument("--at", type=int, help="table: the runs as they stood at this generation")
    p.add_argument("--workers", type=int, default=2, help="threads for the evaluations")
    p.add_argument("--each", action="store_true", help="table: a row for every run too")
    args = p.parse_args()
    if args.command == "run":
        profiles, sets = args.profiles.split(","), args.sets.split(",")
        for given, known, what in ((profiles, PROFILES, "profile"), (sets, SETS, "set")):
            unknown = sorted(set(given) - set(known))
            if unknown:
                p.error(f"unknown {what} {unknown[0]!r}; known: {', '.join(known)}")
        if args.seeds not in ("study", "all") and not all(s.strip().isdigit() for s in args.seeds.split(",")):
            p.error(f"--seeds: 'study', 'all' or seeds such as 5,6; got {args.seeds!r}")
        run_all(profiles, sets, args.seeds, args.generations, args.out, args.workers)
    print(table(args.out, args.at, args.each))


if __name__ == "__main__":
    main()
