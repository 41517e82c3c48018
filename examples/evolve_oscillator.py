"""Evolve the 8-neuron oscillator of thesis ch. 9.2 from random genomes (GA of Table 9.1, fitness of
Table 9.2) and report what the best network does.

    python examples/evolve_oscillator.py --generations 600 --seed 1 [--workers 2] [--out out/oscillator.json]
"""

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

import neubot as nb
from neubot.brains import oscillators as osc


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--generations", type=int, default=600)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--population", type=int, default=100)
    p.add_argument("--children", type=int, default=50)
    p.add_argument("--workers", type=int, default=0, help="processes for the evaluations (0: serial)")
    p.add_argument("--out", type=Path, default=Path("out/evolved_oscillator.json"))
    args = p.parse_args()

    pool = ProcessPoolExecutor(args.workers) if args.workers > 0 else None
    ga = nb.GA(
        genome=osc.genome(),
        fitness=osc.fitness,
        population=args.population,
        children=args.children,
        seed=args.seed,
        executor=pool,
    )
    start = time.perf_counter()
    best = ga.run(args.generations)
    seconds = time.perf_counter() - start
    if pool:
        pool.shutdown()

    net = best.phenotype
    factors = osc.fitness_factors(net)
    search = osc.drive_sweep(net)  # the ch. 9.2.3 search (step 0.1)
    f_min, f_max = search.monotonic_frequencies()
    at_one = osc.run(net, 1.0)
    print(f"{args.generations} generations in {seconds:.0f} s ({seconds / max(args.generations, 1):.2f} s each)")
    print(f"best fitness {best.fitness:.4f}: {factors}")
    print(f"internal connections {osc.connection_count(net)}; at drive 1: {at_one}")
    print(
        f"oscillates over drive {search.range[0]:.2f}-{search.range[1]:.2f}; "
        f"frequency rises monotonically {f_min:.2f} -> {f_max:.2f} Hz (ratio {f_max / max(f_min, 1e-9):.2f})"
    )
    for d, f, a in zip(search.drive, search.frequency, search.amplitude):
        print(f"  drive {d:4.2f}: {f:5.2f} Hz, amplitude {a:.3f}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(
        json.dumps(
            {
                "seed": args.seed,
                "generations": args.generations,
                "seconds": seconds,
                "fitness": best.fitness,
                "genes": np.asarray(best.genes).tolist(),
                "history_best": ga.history.best.tolist(),
                "history_mean": ga.history.mean.tolist(),
                "sweep": {
                    "drive": search.drive.tolist(),
                    "frequency": search.frequency.tolist(),
                    "amplitude": search.amplitude.tolist(),
                },
            },
            indent=1,
        )
    )
    print(f"saved {args.out}")


if __name__ == "__main__":
    main()
