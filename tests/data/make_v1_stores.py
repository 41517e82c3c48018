"""Make the neubot 0.1 run stores (store version 1, PRAGMA user_version 0) that test_store_migration.py
migrates or refuses, by running neubot 0.1 itself (commit 6a11766), not by imitating its format:

    mkdir /tmp/old && git archive 6a11766 python/neubot | tar -x -C /tmp/old
    ln -s $(python -c 'import neubot._core as c; print(c.__file__)') /tmp/old/python/neubot/
    cd tests/data && PYTHONPATH=/tmp/old/python python make_v1_stores.py .

Writes:
  v1_coevolution.sqlite   a run file's co-evolution run (neubot.coevolution.evolve, setup "run_config"),
                          2 generations of population 4
  v1_coevolution.json     what neubot 0.1 gives when the same run goes on to generation 3 (history,
                          population), for the migrated store to be compared with
  v1_python_genome.sqlite a GA started from Python (its genome only a pickled TreeGenome), 2 generations
  v1_runs.json            short GA runs of every kind of genome under neubot 0.1's API (RUNS below), for
                          test_same_as_0_1.py to check that 0.2 gives the same runs bit for bit
"""

import json
import shutil
import sqlite3
import sys
import tempfile
from pathlib import Path

import neubot as nb
from neubot import coevolution
from neubot.genome.robots import SineRobotGenome

assert not hasattr(nb, "Task"), "run this with neubot 0.1 (commit 6a11766) on PYTHONPATH"

RUN_FILE = """\
name = "v1"
generations = 3
population = 4
children = 2
selection = "roulette"
fitness = 1
seeds = [7]
executor = "threads"
workers = 1

[genome]
controller = "cpg"
init_modules = 3
p_mut = 0.6
duration = 4.0
settle = 1.0

[settings]
module_mu = 0.5
"""


L1, L2 = nb.Light((1.0, 0.0, 0.0)), nb.Light((-1.0, 0.5, 0.0))
O1, O2 = nb.Obstacle((0.6, 0.0, 0.0), (0.1, 0.4, 0.4)), nb.Obstacle((0.0, -0.5, 0.0), (0.3, 0.1, 0.3))
RUNS = {  # name: (genome and fitness under neubot 0.1's API, GA options, generations)
    "tree": (
        lambda: (nb.TreeGenome(init_modules=4, max_modules=6, settle=1.0, duration=3.0), nb.fitness.generic),
        dict(population=6, children=3, seed=5, selection="roulette"),
        2,
    ),
    "tree_operators_pieces": (
        lambda: (
            nb.TreeGenome(
                init_modules=5,
                p_struct=0.2,
                p_mut=0.3,
                p_cross=0.7,
                struct_scope="tree",
                keep_intact=False,
                duration=2.0,
                sample_every=0.5,
                settings=nb.Settings(joint_force_limit=0.5),
            ),
            nb.fitness.generic,
        ),
        dict(population=6, children=4, seed=2, selection="rank"),
        2,
    ),
    "tree_light_trials": (
        lambda: (
            nb.TreeGenome(init_modules=4, feedback=True, duration=2.0, settle=0.5, light_trials=[[L1], [L2]]),
            nb.fitness.reach_light,
        ),
        dict(population=4, children=2, seed=1),
        2,
    ),
    "tree_obstacle_trials": (
        lambda: (
            nb.TreeGenome(init_modules=3, duration=2.0, settle=0.5, trials=[([L1], [O1]), ([], [O2])]),
            nb.fitness.generic,
        ),
        dict(population=4, children=2, seed=6),
        2,
    ),
    "cpg": (
        lambda: (nb.CpgRobotGenome(nb.structures.snake(), duration=5.0), nb.fitness.generic),
        dict(population=4, children=2, seed=3),
        2,
    ),
    "sine": (
        lambda: (SineRobotGenome(nb.structures.snake(), duration=5.0, lights=[L1]), nb.fitness.TABLE_10_1[2]),
        dict(population=4, children=2, seed=4, tournament=3),
        2,
    ),
    "oscillator": (
        lambda: (nb.oscillators.genome(), nb.oscillators.fitness),
        dict(population=6, children=3, seed=2),
        3,
    ),
}


def runs() -> dict:
    out = {}
    for name, (make, options, generations) in RUNS.items():
        genome, fitness = make()
        ga = nb.GA(genome=genome, fitness=fitness, progress=False, **options)
        ga.run(generations)
        out[name] = {
            "best": [float(x) for x in ga.history.best],
            "mean": [float(x) for x in ga.history.mean],
            "population": [[ind.id, ind.fitness] for ind in ga.population],
            "best_genes": json.loads(genome.to_json(ga.best.genes)),
            "best_status": ga.best.outcome.status if ga.best.outcome else None,
            "best_speed": ga.best.outcome.speed if ga.best.outcome else None,
        }
    return out


def main(out: Path) -> None:
    work = Path(tempfile.mkdtemp())
    (work / "v1.toml").write_text(RUN_FILE)
    (run,) = coevolution.load_runs(work / "v1.toml")
    coevolution.evolve(run, work / "two", generations=2, progress=False)
    shutil.copy(work / "two" / "ga.sqlite", out / "v1_coevolution.sqlite")
    longer = coevolution.evolve(run, work / "three", generations=3, progress=False)
    ga = longer.ga
    expected = {
        "generation": ga.generation,
        "best": [float(x) for x in ga.history.best],
        "mean": [float(x) for x in ga.history.mean],
        "population": [[ind.id, ind.fitness] for ind in ga.population],
        "best_genes": ga.best.genes,
        "evaluations": ga.evaluations,
    }
    (out / "v1_coevolution.json").write_text(json.dumps(expected, indent=1) + "\n")

    genome = nb.TreeGenome(init_modules=3, duration=2.0, settle=0.5)
    python = work / "python.sqlite"
    nb.GA(
        genome=genome, fitness=nb.fitness.generic, population=4, children=2, seed=3, progress=False, store=python
    ).run(2)
    shutil.copy(python, out / "v1_python_genome.sqlite")
    for name in ("v1_coevolution.sqlite", "v1_python_genome.sqlite"):
        with sqlite3.connect(out / name) as db:
            db.execute("VACUUM")
    shutil.rmtree(work)
    (out / "v1_runs.json").write_text(json.dumps(runs(), indent=1) + "\n")


if __name__ == "__main__":
    main(Path(sys.argv[1]))
