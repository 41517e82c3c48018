"""How the rotational drag coefficient sets a propeller's speed (issue 17: the rotation runs swim 24-40 %
faster than ch. 11.6's 9.25 m/min).

Table A.4 says the thesis's rotating joints turned at about pi/4 rad/s ("the resulting torque is
2*rot_vel, i.e. here with 0.4 it is 0.8 ~ PI/4 / second"), and ch. 6.3 writes the rotational drag
F_R = L C_T v^2, without the 1/2 rho of the translational drag; neubot's water (cpp/neubot/water.hpp)
makes it dimensionally whole, 1/2 rho A C_T. This script takes a stored rotation run's best robot (Table
A.4's torque and on/off gene: examples/runs/rotation.toml) and simulates it again under several values of
Settings.c_t (1 is Table A.4's; 0.002 = 1 / (1/2 rho) is ch. 6.3's formula read literally), printing the
joints' spin over the scored 30 s and the speeds. Asserts nothing; prints the versions it ran.

Run: .venv/bin/python benchmarks/rotation_drag.py runs/fidelity/perstep-torque-onoff-fail/rotation/seed1
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import record

import neubot as nb


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("run", type=Path, help="a rotation run's folder (its ga.sqlite)")
    p.add_argument("--c-t", default="0.002,0.5,1,2,10,100", help="comma-separated values of Settings.c_t")
    args = p.parse_args()
    ga = nb.GA.resume(args.run / "ga.sqlite", read_only=True)
    best = ga.best
    print(f"{record.versions()}; {record.machine()}")
    print(f"{args.run}: generation {ga.generation}, best robot {best.robot.n_modules} modules")
    for c_t in (float(v) for v in args.c_t.split(",")):
        task = ga.task.replace(settings=ga.task.settings.replace(c_t=c_t))
        traj = task.simulate(best.robot, 0)
        if not traj.ok:  # the guard: the joints spun up past Settings.max_angular_speed
            print(f"  c_t {c_t:7g}: the episode ended at {traj.t[-1]:.2f} s, status {traj.status}")
            continue
        scored = task.scored(traj)  # the window the fitness reads
        angles = np.asarray(scored.joint_angles)
        spin = np.abs(angles[-1] - angles[0]).max() / scored.duration if angles.size else 0.0
        print(
            f"  c_t {c_t:7g}: joints spin {spin:6.2f} rad/s; {scored.horizontal_speed_m_per_min:6.2f} m/min "
            f"horizontal, {scored.speed_m_per_min:6.2f} net 3-D"
        )


if __name__ == "__main__":
    main()
