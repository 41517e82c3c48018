"""The sine baseline of ch. 8 against the coupled CPG of ch. 10 on the 6-module snake, same GA budget
(the run files examples/runs/sine_snake.toml and snake_cpg.toml at that budget).

.venv/bin/python examples/sine_vs_cpg.py [--generations 40] [--seed 1]
"""

import argparse

from evolve_predefined import predefined_run

from neubot.evolution import runs

p = argparse.ArgumentParser()
p.add_argument("--generations", type=int, default=40)
p.add_argument("--population", type=int, default=40)
p.add_argument("--children", type=int, default=20)
p.add_argument("--seed", type=int, default=1)
args = p.parse_args()
rows = []
for controller in ("sine", "cpg"):
    run = predefined_run(
        "snake",
        controller,
        args.seed,
        fitness=1,
        generations=args.generations,
        population=args.population,
        children=args.children,
        workers=2,
    )
    r = runs.evolve(run, f"runs/snake-{controller}-seed{args.seed}", progress=False)
    rows.append((controller, r))
    print(r.summary(), flush=True)
print(f"\n{'controller':>10} {'fitness':>8} {'m/min':>7} {'s/gen':>6}")
for controller, r in rows:
    per_generation = r.seconds / max(1, r.generations_run)
    print(f"{controller:>10} {r.ga.best.fitness:>8.3f} {r.best_speed:>7.2f} {per_generation:>6.2f}")
