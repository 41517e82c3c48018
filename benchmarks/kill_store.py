"""kill -9 a co-evolution run at random moments, resume it each time, and compare the end with a run that
was never stopped (issue 9's store promises). Prints one line per kill and a summary; asserts nothing.
Run: .venv/bin/python benchmarks/kill_store.py [--kills 20] [--generations 30] [--seed 0]
"""

from __future__ import annotations

import argparse
import signal
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import numpy as np

import neubot as nb

RUNNER = textwrap.dedent("""
    import sys
    import neubot as nb
    store, generations = sys.argv[1], int(sys.argv[2])
    try:
        ga = nb.GA.resume(store, progress=False)
    except (FileNotFoundError, ValueError):
        # no store yet, or one killed before its first generation was committed (a stored generation
        # makes nb.GA refuse the file below, so a damaged run is not started over)
        genome = nb.TreeGenome(init_modules=4, max_modules=6)
        task = nb.Task(settle=1.0, duration=3.0)
        ga = nb.GA(genome, task, nb.fitness.generic, population=8, children=4, seed=5,
                   selection="roulette", progress=False, store=store)
    ga.run(generations - ga.generation)
""")


def population(ga):
    return [(ga.genome.to_json(i.genes), i.fitness, i.id) for i in ga.population]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--kills", type=int, default=20)
    p.add_argument("--generations", type=int, default=1000, help="long enough that every kill lands mid-run")
    p.add_argument("--seed", type=int, default=0, help="of the kill times")
    args = p.parse_args()
    rng = np.random.default_rng(args.seed)
    with tempfile.TemporaryDirectory() as tmp:
        script = Path(tmp) / "runner.py"
        script.write_text(RUNNER)
        t0 = time.perf_counter()
        subprocess.run(
            [sys.executable, str(script), str(Path(tmp) / "whole.sqlite"), str(args.generations)], check=True
        )
        whole_s = time.perf_counter() - t0
        reference = nb.GA.resume(Path(tmp) / "whole.sqlite", read_only=True)
        store = Path(tmp) / "killed.sqlite"
        for k in range(args.kills):
            delay = float(rng.uniform(0.4, 1.4))  # start-up (imports) included
            proc = subprocess.Popen([sys.executable, str(script), str(store), str(args.generations)])
            time.sleep(delay)
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            try:
                at = nb.GA.resume(store, read_only=True).generation
            except (FileNotFoundError, ValueError) as e:  # killed before the first generation was stored
                at = f"none ({e})"
            print(f"kill {k + 1:2d} after {delay:5.2f} s: the store is at generation {at}", flush=True)
        subprocess.run([sys.executable, str(script), str(store), str(args.generations)], check=True)
        resumed = nb.GA.resume(store)  # verifies every stored generation's checksum
        same = population(resumed) == population(reference) and np.array_equal(
            resumed.history.best, reference.history.best
        )
        verdict = "the same population and history as" if same else "DIFFERENT from"
        print(
            f"{args.kills} kills, then finished: generation {resumed.generation}, {verdict} the run never "
            f"stopped (an uninterrupted run takes {whole_s:.1f} s)"
        )


if __name__ == "__main__":
    main()
