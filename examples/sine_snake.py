"""The sine baseline of thesis ch. 8 on the 6-module snake: speed for a few parameter choices.

Run: .venv/bin/python examples/sine_snake.py
With the thesis's soft PID (C K_P = 0.5 N m/rad against C K_D = 0.35 N m s/rad) a joint follows its
setpoint with a gain of about K_P / (K_D 2 pi f) above 0.2 Hz, so useful setpoint amplitudes are large.
"""

import itertools
import time

import numpy as np

import neubot as nb

robot = nb.structures.snake(6)
rows = []
t0 = time.perf_counter()
choices = list(itertools.product((0.8, 1.5, 3.0), (0.5, 1.0, 2.0), (0.6, 1.6, 2.5)))
trajs = nb.simulate_many(
    [robot.with_controller(nb.SineController(a, f, lag)) for a, f, lag in choices], duration=30.0, threads=2
)
wall = time.perf_counter() - t0
print(f"{'amplitude':>9} {'freq Hz':>8} {'lag rad':>8} {'m/min':>7} {'joint amp':>10}  status")
for (a, f, lag), tr in sorted(zip(choices, trajs), key=lambda x: -x[1].speed_m_per_min):
    joint_amp = np.nanmax(np.abs(tr.joint_angles[5:]))
    print(
        f"{a:>9} {f:>8} {lag:>8} {tr.speed_m_per_min:>7.2f} {joint_amp:>10.2f}  {tr.status}"
        f"{' (' + str(len(tr.events)) + ' events)' if tr.events else ''}"
    )
print(f"{len(choices)} episodes of 30 s in {wall:.2f} s on 2 threads")
