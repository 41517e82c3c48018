"""The sine baseline of thesis ch. 8 on the 6-module snake: speed for a few parameter choices.

Run: .venv/bin/python examples/sine_snake.py [literal]
Under the default motor reading (per_step) a joint follows its setpoint, and large or quick waves load
the joints past jointForceLimit (11 N): they break, and the robot swims on in pieces. Under the literal
reading (`literal`: C K_D = 0.35 N m s/rad on dθ/dt) a joint follows with a gain of about
K_P / (K_D 2 pi f) above 0.2 Hz, so useful amplitudes are large (3 rad at 1 Hz was the fastest).
"""

import itertools
import sys
import time

import numpy as np

import neubot as nb

motor = sys.argv[1] if len(sys.argv) > 1 else "per_step"
robot = nb.structures.snake(6)
t0 = time.perf_counter()
if motor == "literal":
    choices = list(itertools.product((0.8, 1.5, 3.0), (0.5, 1.0, 2.0), (0.6, 1.6, 2.5)))
else:
    choices = list(itertools.product((0.5, 1.0, 1.5), (0.4, 0.6, 0.8), (1.2, 2.0, 2.5)))
trajs = nb.simulate_many(
    [robot.with_controller(nb.SineController(a, f, lag)) for a, f, lag in choices],
    settings=nb.Settings(motor=motor),
    duration=30.0,
    threads=2,
)
wall = time.perf_counter() - t0
print(f"{'amplitude':>9} {'freq Hz':>8} {'lag rad':>8} {'m/min':>7} {'joint amp':>10}  joints broken")
for (a, f, lag), tr in sorted(zip(choices, trajs), key=lambda x: -x[1].horizontal_speed_m_per_min):
    joint_amp = np.nanmax(np.abs(tr.joint_angles[5:]))
    broken = sum(e.kind == "joint_broken" for e in tr.events)
    print(f"{a:>9} {f:>8} {lag:>8} {tr.horizontal_speed_m_per_min:>7.2f} {joint_amp:>10.2f}  {broken or ''}")
print("(m/min: net horizontal speed of the centre of mass over the 30 s; joint amp: largest joint angle [rad])")
print(f"{len(choices)} episodes of 30 s in {wall:.2f} s on 2 threads")
