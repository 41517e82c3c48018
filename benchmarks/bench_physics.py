"""Physics steps per second on one core, neubot against MuJoCo on the same robots in the same run.

Robots: staircase snakes (all joints actuated) of 1 to 100 modules under a sine controller, each under
ODE's dense step (the default) and under Settings(solver="tree") (cpp/neubot/tree_step.hpp), the same
snake of 15 modules with every other joint rigid (neubot with rigid groups as one body, and with the ODE
fixed joints of before, Settings(merge_rigid=False)), and scenes of 10 to 100 lone modules. MuJoCo runs
the same chains (benchmarks/mujoco_model.py: bodies, boxes, hinges, PD actuators, water drag and
buoyancy, seabed) through its C++ rollout (mujoco.rollout) with the sine setpoints precomputed. neubot is
timed through nb.simulate, Python overhead included. On a shared 2-core machine timings are noisy: the
two simulators alternate and each figure is the best of REPEATS. Fitted exponents: the slope of
log(time per step) against log(modules). Prints a table and writes its figures to
benchmarks/results/bench_physics.csv (benchmarks/record.py).

Run: .venv/bin/python benchmarks/bench_physics.py [--repeats 5]
Needs the bench extra (pip install '.[bench]') for MuJoCo; without it only neubot is timed.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

import neubot as nb

sys.path.insert(0, str(Path(__file__).resolve().parent))
import record
from mujoco_model import mjcf, sine_controls

try:
    import mujoco
    from mujoco import rollout
except ImportError:  # neubot alone
    mujoco = None

# The default sine: under the literal reading's amplitude 3 rad the chains of 15 and more modules lost
# joints in their first steps (9 of 29 at 30 modules), so neubot timed a robot in pieces against a
# whole one in MuJoCo (11k against 1.8k steps/s for the same 30 modules). Joints that cannot break, as
# MuJoCo's, and a check that none did, keep the two on the same robot.
_DEFAULT = nb.SineController()
SINE = {"amplitude": _DEFAULT.amplitude, "frequency": _DEFAULT.frequency, "lag": _DEFAULT.phase_lag}
CHAINS = (1, 6, 10, 15, 30, 50, 100)
SCENES = (10, 30, 100)


# Simulated time per episode: the thesis's 35 s up to 15 modules, less for the slow long chains (the
# figure is per step either way).
def duration(n: int) -> float:
    return 35.0 if n <= 15 else (7.5 if n <= 30 else 1.5)


def chain(n: int) -> nb.Robot:
    if n == 1:
        robot = nb.Robot()
        robot.add_module()
    else:
        robot = nb.structures.snake(n)
    return robot


def scene(n: int) -> nb.Robot:
    """n lone modules on a square grid 0.3 m apart (they do not touch)."""
    robot = nb.Robot()
    side = int(np.ceil(np.sqrt(n)))
    for i in range(n):
        robot.add_module(position=(0.3 * (i % side), 0.3 * (i // side), 0.0))
    return robot


class Neubot:
    def __init__(self, robot: nb.Robot, settings: nb.Settings, seconds: float):
        ctl = nb.SineController(amplitude=SINE["amplitude"], frequency=SINE["frequency"], phase_lag=SINE["lag"])
        self.robot, self.settings, self.seconds = robot.with_controller(ctl), settings, seconds

    def run(self) -> int:
        traj = nb.simulate(self.robot, settings=self.settings, duration=self.seconds, sample_every=1.0)
        assert traj.ok and not traj.events, (traj.status, traj.events[:1])
        assert traj.tree_steps == (traj.steps if self.settings.solver == "tree" else 0)  # the solver timed
        return traj.steps


class MuJoCo:
    def __init__(self, robot: nb.Robot, settings: nb.Settings, seconds: float):
        self.model = mujoco.MjModel.from_xml_string(mjcf(robot, settings))
        self.data = mujoco.MjData(self.model)
        self.steps = round(seconds / settings.dt)  # as neubot counts them
        spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        self.state = np.empty((1, mujoco.mj_stateSize(self.model, spec)))
        mujoco.mj_getState(self.model, self.data, self.state[0], spec)
        nu = self.model.nu
        self.control = sine_controls(nu, self.steps, settings.dt, **SINE)[None] if nu else None

    def run(self) -> int:
        state, _ = rollout.rollout(self.model, self.data, self.state, self.control, nstep=self.steps)
        assert np.isfinite(state).all()
        return self.steps


def best_us_per_step(sims: dict, repeats: int) -> dict:
    """Microseconds per step of each simulator, best of `repeats`, the simulators taking turns."""
    best = {k: float("inf") for k in sims}
    for _ in range(repeats):
        for name, sim in sims.items():
            t0 = time.perf_counter()
            steps = sim.run()
            best[name] = min(best[name], (time.perf_counter() - t0) / steps * 1e6)
    return best


def exponent(ns, us) -> float:
    return float(np.polyfit(np.log(ns), np.log(us), 1)[0])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    print(f"{record.versions(('mujoco', 'numpy'))}; {record.machine()}")
    s = nb.Settings(joint_force_limit=float("inf"))  # MuJoCo's hinges do not break either
    rows = []

    def row(case, n, us_neubot, us_mujoco=float("nan"), note=""):
        ratio = us_mujoco / us_neubot
        rows.append(
            {
                "case": case,
                "modules": n,
                "neubot_us_per_step": us_neubot,
                "mujoco_us_per_step": us_mujoco,
                "ratio_mujoco_over_neubot": ratio,
                "note": note,
            }
        )
        print(f"{case:<18} {n:>4} {1e6 / us_neubot:>12,.0f} {us_neubot:>9.2f} {us_mujoco:>9.2f} {ratio:>7.2f}  {note}")

    print(
        f"{'case':<18} {'M':>4} {'neubot st/s':>12} {'neub us':>9} {'mujoco us':>9} {'ratio':>7}  (ratio: "
        "MuJoCo time / neubot time, > 1: neubot faster)"
    )
    for n in CHAINS:
        r = chain(n)
        sims = {"neubot": Neubot(r, s, duration(n)), "tree": Neubot(r, s.replace(solver="tree"), duration(n))}
        if mujoco:
            sims["mujoco"] = MuJoCo(r, s, duration(n))
        t = best_us_per_step(sims, args.repeats)
        row("chain", n, t["neubot"], t.get("mujoco", float("nan")))
        row("chain_tree", n, t["tree"], t.get("mujoco", float("nan")), "solver='tree'")
    r = nb.structures.snake(15, half_rigid=True)
    t = best_us_per_step(
        {
            "one_body": Neubot(r, s, 35.0),
            "fixed": Neubot(r, s.replace(merge_rigid=False), 35.0),
            **({"mujoco": MuJoCo(r, s, 35.0)} if mujoco else {}),
        },
        args.repeats,
    )
    row("half_rigid", 15, t["one_body"], t.get("mujoco", float("nan")), "rigid groups as one body")
    row(
        "half_rigid_fixed",
        15,
        t["fixed"],
        t.get("mujoco", float("nan")),
        f"ODE fixed joints (before): one body is {t['fixed'] / t['one_body']:.2f}x faster",
    )
    for n in SCENES:
        r = scene(n)
        sims = {"neubot": Neubot(r, s, 7.5)}
        if mujoco:
            sims["mujoco"] = MuJoCo(r, s, 7.5)
        t = best_us_per_step(sims, args.repeats)
        row("lone_modules", n, t["neubot"], t.get("mujoco", float("nan")))

    def fit(case, lo, hi, key):
        pts = [(x["modules"], x[key]) for x in rows if x["case"] == case and lo <= x["modules"] <= hi]
        return exponent(*zip(*pts)) if len(pts) > 1 and np.isfinite([p[1] for p in pts]).all() else float("nan")

    print("fitted exponents b of time per step ~ modules^b:")
    cases = [(c, lo, hi) for c in ("chain", "chain_tree") for lo, hi in ((6, 15), (10, 100), (30, 100))]
    for case, lo, hi in (*cases, ("lone_modules", 10, 100)):
        b_n, b_m = fit(case, lo, hi, "neubot_us_per_step"), fit(case, lo, hi, "mujoco_us_per_step")
        print(f"  {case} {lo}-{hi} modules: neubot {b_n:.2f}, MuJoCo {b_m:.2f}")
        rows.append(
            {
                "case": f"exponent_{case}_{lo}_{hi}",
                "modules": "",
                "neubot_us_per_step": b_n,
                "mujoco_us_per_step": b_m,
                "ratio_mujoco_over_neubot": "",
                "note": "fitted exponent",
            }
        )
    figures = []
    for x in rows:
        if x["note"] == "fitted exponent":
            figures += [(f"{x['case']}: {who}", x[f"{who}_us_per_step"], "1") for who in ("neubot", "mujoco")]
        else:
            what = f"{x['case']} {x['modules']}"
            figures += [
                (f"neubot time per step: {what}", x["neubot_us_per_step"], "us"),
                (f"mujoco time per step: {what}", x["mujoco_us_per_step"], "us"),
                (f"mujoco time / neubot time: {what}", x["ratio_mujoco_over_neubot"], "1"),
            ]
    record.write("bench_physics", figures, packages=("mujoco",))


if __name__ == "__main__":
    main()
