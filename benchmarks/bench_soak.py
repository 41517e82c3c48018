"""Soak: 100,000 short episodes of random robots in one process; resident memory and statuses.

Each episode is a random tree of 1 to 10 modules (random faces, offsets, rigid or actuated joints, seeded),
with a random sine controller (amplitude up to 6 rad, so some episodes fail physically) and random
settings within the documented bounds (masses 0.5 to 2 kg, the seabed on or off, gains up to 10 times the
thesis's), for 1.5 s (200 steps) sampled every 0.5 s; every tenth episode goes through simulate_many.
Prints the resident memory every 10,000 episodes and, at the end, the growth since the first episode and
since episode 10,000, past the warm-up of allocators and caches (target: under 10 MB) and the count of
each status. Asserts nothing.
Run: nice -n 19 .venv/bin/python benchmarks/bench_soak.py [--episodes N]
"""

from __future__ import annotations

import argparse
import os
import random
import time
from collections import Counter

import neubot as nb

DURATION, SAMPLE_EVERY = 1.5, 0.5


def rss_mb() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def random_robot(rng: random.Random) -> nb.Robot:
    robot = nb.Robot()
    robot.add_module(position=(0, 0, 0), mass=rng.choice([None, rng.uniform(0.5, 2.0)]))
    for _ in range(rng.randint(0, 9)):
        try:
            robot.grow(
                rng.randrange(robot.n_modules),
                rng.randrange(6),
                offset=rng.choice([0.0, 1.5708, 3.1416]),
                actuated=rng.random() < 0.8,
            )
        except ValueError:
            pass  # that face is taken
    return robot.with_controller(
        nb.SineController(
            amplitude=rng.uniform(0, 6),
            frequency=rng.uniform(0.1, 3),
            phase_lag=rng.uniform(-3, 3),
            offset=rng.uniform(-0.5, 0.5),
        )
    )


def random_settings(rng: random.Random) -> nb.Settings:
    return nb.Settings(
        seabed=rng.random() < 0.5,
        kp=0.1 * rng.uniform(0.1, 10),
        kd=0.07 * rng.uniform(0.1, 10),
        c_d=rng.uniform(0.5, 2),
        joint_force_limit=rng.choice([11.0, 1e9]),
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--episodes", type=int, default=100_000)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    statuses, marks, t0, done = Counter(), {}, time.perf_counter(), 0
    print(f"{'episodes':>9} {'RSS MB':>8} {'s':>7}")
    while done < args.episodes:
        settings = random_settings(rng)
        if done % 10 == 9:
            batch = [random_robot(rng) for _ in range(min(10, args.episodes - done))]
            trajs = nb.simulate_many(batch, settings=settings, duration=DURATION, sample_every=SAMPLE_EVERY, threads=1)
        else:
            trajs = [nb.simulate(random_robot(rng), settings=settings, duration=DURATION, sample_every=SAMPLE_EVERY)]
        for t in trajs:
            statuses[t.status] += 1
            done += 1
            if done % 10_000 == 0 or done == 1:
                marks[done] = rss_mb()
                print(f"{done:>9,} {marks[done]:>8.2f} {time.perf_counter() - t0:>7.0f}", flush=True)
    end = rss_mb()
    print(
        f"growth: {end - marks[1]:+.2f} MB since episode 1, "
        f"{end - marks.get(10_000, marks[1]):+.2f} MB since episode 10,000 (target: under 10 MB)"
    )
    print("statuses: " + ", ".join(f"{k} {v:,}" for k, v in statuses.most_common()))


if __name__ == "__main__":
    main()
