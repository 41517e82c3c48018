"""The sine baseline of ch. 8 against the coupled CPG of ch. 10 on the 6-module snake, same GA budget.

.venv/bin/python examples/sine_vs_cpg.py [--generations 40] [--seed 1]
"""

import argparse

from neubot import experiments

p = argparse.ArgumentParser()
p.add_argument("--generations", type=int, default=40)
p.add_argument("--population", type=int, default=40)
p.add_argument("--children", type=int, default=20)
p.add_argument("--seed", type=int, default=1)
args = p.parse_args()
rows = []
for controller in ("sine", "cpg"):
    r = experiments.evolve(
        "snake",
        controller,
        1,
        args.generations,
        args.population,
        args.children,
        args.seed,
        threads=2,
        out=f"runs/snake-{controller}-seed{args.seed}",
        progress=False,
    )
    rows.append(r)
    print(r.summary(), flush=True)
print(f"\n{'controller':>10} {'fitness':>8} {'m/min':>7} {'s/gen':>6}")
for r in rows:
    print(f"{r.controller:>10} {r.ga.best.fitness:>8.3f} {r.speed_m_per_min:>7.2f} {r.seconds_per_generation:>6.2f}")
