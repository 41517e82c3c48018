"""Issue 18 changed how runs are described (nb.Task apart from the genome, TreeOperators, GA(genome,
task, fitness)), not what they do: short GA runs of every kind of genome give, bit for bit, what neubot
0.1 gave for the same runs described with its API (tests/data/v1_runs.json, written by neubot 0.1 itself:
tests/data/make_v1_stores.py, whose RUNS are these runs in 0.1's terms)."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

import neubot as nb

EXPECTED = json.loads((Path(__file__).parent / "data" / "v1_runs.json").read_text())
L1, L2 = nb.Light((1.0, 0.0, 0.0)), nb.Light((-1.0, 0.5, 0.0))
LITERAL = nb.Settings(motor="literal")  # 0.1's motor reading (the default is per_step since 0.3)
FAIL = "fail"  # 0.1's broken-joint policy (keep_intact=True; the default is "unbreakable" since 0.4)
O1, O2 = nb.Obstacle((0.6, 0.0, 0.0), (0.1, 0.4, 0.4)), nb.Obstacle((0.0, -0.5, 0.0), (0.3, 0.1, 0.3))
RUNS = {  # name: (genome, task, fitness under 0.2's API, GA options, generations)
    "tree": (
        lambda: (
            nb.TreeGenome(init_modules=4, max_modules=6),
            nb.Task(settings=LITERAL, broken=FAIL, settle=1.0, duration=3.0),
            nb.fitness.generic,
        ),
        dict(population=6, children=3, seed=5, selection="roulette"),
        2,
    ),
    "tree_operators_pieces": (
        lambda: (
            nb.TreeGenome(
                init_modules=5,
                operators=nb.TreeOperators(p_struct=0.2, p_mutation=0.3, p_crossover=0.7, struct_scope="tree"),
            ),
            nb.Task(
                settings=LITERAL.replace(joint_force_limit=0.5),
                duration=2.0,
                settle=5.0,  # TreeGenome's default in 0.1, its default task's in 0.2
                sample_every=0.5,
                broken="pieces",  # keep_intact=False
            ),
            nb.fitness.generic,
        ),
        dict(population=6, children=4, seed=2, selection="rank"),
        2,
    ),
    "tree_light_trials": (
        lambda: (
            nb.TreeGenome(init_modules=4, feedback=True),
            nb.Task(settings=LITERAL, broken=FAIL, duration=2.0, settle=0.5, trials=(nb.Trial((L1,)), nb.Trial((L2,)))),
            nb.fitness.reach_light,
        ),
        dict(population=4, children=2, seed=1),
        2,
    ),
    "tree_obstacle_trials": (
        lambda: (
            nb.TreeGenome(init_modules=3),
            nb.Task(
                settings=LITERAL,
                broken=FAIL,
                duration=2.0,
                settle=0.5,
                trials=(nb.Trial((L1,), (O1,)), nb.Trial((), (O2,))),
            ),
            nb.fitness.generic,
        ),
        dict(population=4, children=2, seed=6),
        2,
    ),
    "cpg": (
        lambda: (
            nb.CpgRobotGenome(nb.structures.snake()),
            nb.Task(settings=LITERAL, broken=FAIL, duration=5.0),
            nb.fitness.generic,
        ),
        dict(population=4, children=2, seed=3),
        2,
    ),
    "sine": (
        lambda: (
            nb.SineRobotGenome(nb.structures.snake()),
            nb.Task.of(lights=[L1], settings=LITERAL, broken=FAIL, duration=5.0),
            nb.fitness.TABLE_10_1[2],
        ),
        dict(population=4, children=2, seed=4, tournament=3),
        2,
    ),
    "oscillator": (
        lambda: (nb.oscillators.genome(), None, nb.oscillators.fitness),
        dict(population=6, children=3, seed=2),
        3,
    ),
}


def same(a, b) -> bool:
    """Equal floats, NaN equal to NaN."""
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b))


def test_every_run_of_0_1_is_here():
    assert sorted(RUNS) == sorted(EXPECTED)


@pytest.mark.parametrize("name", RUNS)
def test_a_run_gives_what_neubot_0_1_gave(name):
    make, options, generations = RUNS[name]
    genome, task, fitness = make()
    ga = nb.GA(genome, task, fitness, progress=False, **options)
    ga.run(generations)
    expected = EXPECTED[name]
    assert len(expected["best"]) == generations + 1
    assert all(map(same, ga.history.best.tolist(), expected["best"])), (ga.history.best.tolist(), expected["best"])
    assert all(map(same, ga.history.mean.tolist(), expected["mean"])), (ga.history.mean.tolist(), expected["mean"])
    assert [[i.id, i.fitness] for i in ga.population] == expected["population"]
    assert json.loads(genome.to_json(ga.best.genes)) == expected["best_genes"]
    assert ga.best.outcome.status == expected["best_status"]
    assert same(float(ga.best.outcome.speed), expected["best_speed"])
    assert np.isfinite(ga.best.fitness)  # a run that did something


def test_broken_joints_matter_in_the_pieces_run():
    """The "pieces" run is not the "fail" one: its robots break joints (keep_intact=False in 0.1)."""
    make, options, generations = RUNS["tree_operators_pieces"]
    genome, task, fitness = make()
    ga = nb.GA(genome, task.replace(broken="fail"), fitness, progress=False, **options)
    ga.run(generations)
    assert ga.history.best.tolist() != EXPECTED["tree_operators_pieces"]["best"]
