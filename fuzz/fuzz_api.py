"""Random extreme-value calls of the Python API, each in a forked child (isolate.py).

    python fuzz/fuzz_api.py -n CALLS [--seed S] [--stats FILE]

Each call builds a robot (a predefined structure or a random tree), sets a few Settings fields, module
fields, controller parameters, duration and sample_every to values drawn from a pool of extremes (0, tiny,
huge, inf, nan, negative, wrong types) and runs simulate or simulate_many. Outcomes are counted as in
fuzz_readers.py ("clean" for ValueError/TypeError naming the value, "status:S", "crash", "hang"); exits 1
if any call crashed or hung.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import tempfile
import warnings
from collections import Counter
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import isolate  # noqa: E402
from fuzz_readers import classify  # noqa: E402

import neubot as nb  # noqa: E402

warnings.simplefilter("ignore")
EXTREMES = [
    0.0,
    -0.0,
    1e-300,
    -1e-300,
    1e-9,
    1e-6,
    1e-3,
    0.5,
    1.0,
    2.0,
    3.0,
    7.0,
    -1.0,
    1e6,
    1e9,
    1e150,
    1e300,
    1e308,
    -1e308,
    float("inf"),
    float("-inf"),
    float("nan"),
    5e-324,
]
ODD = [True, "x", None, 3, -3, [1.0]]
DT = [1e-5, 1e-3, 0.0075, 0.05, 0.1, 0.0, -1.0, 1e-300, 10.0, float("inf"), float("nan")]
DURATION = [0.0, 1e-3, 0.05, 0.5, 2.0, 1e9, 1e20, float("inf"), float("nan"), -1.0]
SETTINGS_FIELDS = [
    "g",
    "rho",
    "c_d",
    "c_t",
    "module_mu",
    "module_bounce",
    "module_cfm",
    "module_erp",
    "joint_force_limit",
    "world_cfm",
    "world_erp",
    "kp",
    "ki",
    "kd",
    "force",
    "seabed_z",
    "surface_z",
    "max_angular_speed",
    "guard_interval",
    "box_ratio",
    "module_mass",
    "seabed",
    "p_magnet",
    "magnet_depth",
    "magnet_range",
    "dock_distance",
    "dock_angle",
    "jet_max_thrust",
    "ballast",
]
MODULE_VECTORS = ["position", "velocity", "angular_velocity", "external_force", "external_torque"]


def value(rng: random.Random):
    return rng.choice(ODD) if rng.random() < 0.1 else rng.choice(EXTREMES)


def random_robot(rng: random.Random) -> nb.Robot:
    kind = rng.choice(["snake", "tetrapod", "arrow", "spiral", "tree", "lone"])
    if kind == "snake":
        return nb.structures.snake(rng.randint(2, 8))
    if kind in ("tetrapod", "arrow", "spiral"):
        return getattr(nb.structures, kind)()
    robot = nb.Robot()
    robot.add_module()
    if kind == "tree":
        for _ in range(rng.randint(1, 8)):
            try:
                robot.grow(
                    rng.randrange(robot.n_modules),
                    rng.randrange(6),
                    offset=rng.choice([0, 1.5708]),
                    actuated=rng.random() < 0.7,
                )
            except ValueError:
                pass  # that face is taken
    return robot


def call(seed: int):
    rng = random.Random(seed)
    robot = random_robot(rng)
    for _ in range(rng.randint(0, 2)):  # module fields, set past add_module's checks as a user could
        m = rng.choice(robot.modules)
        field = rng.choice(MODULE_VECTORS + ["mass", "side"])
        m.__dict__[field] = tuple(value(rng) for _ in range(3)) if field in MODULE_VECTORS else value(rng)
    if rng.random() < 0.6:
        names = rng.sample(["amplitude", "frequency", "phase_lag", "offset"], rng.randint(0, 2))
        params = {k: value(rng) for k in names}
        robot = robot.with_controller(nb.SineController(**params))
    elif rng.random() < 0.5:  # lone-module controllers (issue 11): jets, schedules of extreme commands
        thrusts = {rng.randrange(8): value(rng) for _ in range(rng.randint(1, 3))}
        m = rng.randrange(robot.n_modules)
        commands = [
            nb.Command.thrust(rng.choice([0.0, 0.1, 1.0]), m, value(rng) if rng.random() < 0.5 else 0.05),
            nb.Command.release(0.2, m, rng.randrange(6)),
            nb.Command.drive(0.3, value(rng) if rng.random() < 0.5 else 0.0),
        ]
        robot = robot.with_controller(
            nb.JetController(thrusts) if rng.random() < 0.5 else nb.ScheduleController(rng.sample(commands, 2))
        )
    if rng.random() < 0.3:
        robot.set_polarity(
            rng.randrange(robot.n_modules), rng.randrange(6), "repel", rng.choice(["attract", "neutral"])
        )
    changes = {k: value(rng) for k in rng.sample(SETTINGS_FIELDS, rng.randint(0, 3))}
    if rng.random() < 0.4:
        changes["magnets"] = True
    if rng.random() < 0.3:
        changes["dt"] = rng.choice(DT)
    settings = nb.Settings(**changes)
    duration = rng.choice(DURATION) if rng.random() < 0.3 else 0.5
    sample_every = rng.choice(EXTREMES + [settings.dt]) if rng.random() < 0.2 else 0.1
    if rng.random() < 0.2:
        return "/".join(
            t.status
            for t in nb.simulate_many(
                [robot, robot], settings=settings, duration=duration, sample_every=sample_every, threads=2
            )
        )
    return nb.simulate(robot, settings=settings, duration=duration, sample_every=sample_every).status


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-n", "--calls", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--stats", type=Path, default=Path(tempfile.gettempdir()) / "neubot-fuzz-api.json")
    args = parser.parse_args(argv)
    counts, examples = Counter(), {}
    for k in range(args.calls):
        out = isolate.run(call, args.seed + k, timeout=60.0)
        kind = classify(out)
        if kind.startswith("unclear") and out.value[0] == "TypeError":
            kind = "clean"  # a value of the wrong type: TypeError is the documented answer
        counts[kind] += 1
        if kind.startswith("unclear") or out.crashed:
            examples.setdefault(kind, f"seed {args.seed + k}: {out.value}")
    report = {"calls": args.calls, "seed": args.seed, "counts": dict(sorted(counts.items())), "examples": examples}
    args.stats.write_text(json.dumps(report, indent=1))
    print(json.dumps(report), flush=True)
    return 1 if counts["crash"] + counts["hang"] else 0


if __name__ == "__main__":
    sys.exit(main())
