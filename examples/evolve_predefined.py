"""Evolve the coupled CPG of a predefined robot (thesis ch. 10) and report its speed.

    .venv/bin/python examples/evolve_predefined.py snake      # or tetrapod, arrow, spiral
    .venv/bin/python examples/evolve_predefined.py all        # the four, one after the other

The thesis ran 1000 generations of N = 100, C = 50; the default budget here (N = 40, C = 20, 40
generations) takes minutes on 2 cores. Results go to runs/<structure>-<controller>-f<fitness>-seed<seed>/;
running the same command again continues a stored run.
"""

from __future__ import annotations

import argparse

import neubot as nb
from neubot import experiments


def main(structure: str | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument(
        "structure",
        nargs="?" if structure else None,
        default=structure,
        choices=sorted(nb.structures.STRUCTURES) + ["all"],
    )
    p.add_argument("--controller", default="cpg", choices=["cpg", "sine"])
    p.add_argument("--fitness", type=int, default=1, help="Table 10.1 number")
    p.add_argument("--generations", type=int, default=40)
    p.add_argument("--population", type=int, default=40)
    p.add_argument("--children", type=int, default=20)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--threads", type=int, default=2)
    args = p.parse_args()
    names = sorted(nb.structures.STRUCTURES) if args.structure == "all" else [args.structure]
    for name in names:
        r = experiments.evolve(
            name,
            args.controller,
            args.fitness,
            args.generations,
            args.population,
            args.children,
            args.seed,
            args.threads,
            out=f"runs/{name}-{args.controller}-f{args.fitness}-seed{args.seed}",
        )
        d = r.trajectory.displacement
        print(r.summary())
        print(
            f"   displacement {d.round(3)} m over {r.trajectory.duration:g} s, "
            f"{len(r.trajectory.events)} events; written to {r.out}",
            flush=True,
        )


if __name__ == "__main__":
    main()
