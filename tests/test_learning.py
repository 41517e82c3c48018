"""Lifetime learning (issue 22): the brain genes as a vector, the CMA-ES loop's wiring, Lamarckian and
Baldwinian modes, the same run on any executor, resuming after kill -9, run files and bad options."""

import json
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

import neubot as nb
from neubot.evolution.genome import Genome
from neubot.evolution.genome.tree import shape
from neubot.evolution.learning import learn
from neubot.evolution.store import RunStore, StoreError

RUNS = Path(__file__).resolve().parents[1] / "examples" / "runs"
TASK = nb.Task(settle=0.5, duration=2.0)  # tiny episodes
LEARNING = nb.Learning(budget=7, popsize=3)  # the inherited brain, then two CMA-ES generations of 3


def genome():
    return nb.TreeGenome(init_modules=3, max_modules=4)


def small_ga(**options):
    defaults = dict(
        genome=genome(),
        task=TASK,
        fitness=nb.fitness.generic,
        population=4,
        children=2,
        seed=7,
        selection="roulette",
        progress=False,
        learning=LEARNING,
    )
    return nb.GA(**{**defaults, **options})


def contents(store):
    """Everything a run stored about its individuals and their learning trials."""
    return store.individuals(), store.trials()


TARGET = np.array([1.0, -2.0, 0.5, 3.0])


def quadratic(x):
    """A known optimum: TARGET, where the fitness is 0."""
    return -float(np.sum((np.asarray(x) - TARGET) ** 2))


def test_cma_es_through_the_learning_loop_finds_a_known_optimum():
    real = nb.RealGenome(np.full(4, -5.0), np.full(4, 5.0))
    ga = nb.GA(real, fitness=quadratic, population=2, children=1, seed=1, progress=False, learning=nb.Learning(500))
    ga.run(0)  # the initial population only: two bodies, each learning for 500 trials (uniform random
    # samples in this box come as close once in ~2e9: CMA-ES adapts its steps)
    assert ga.evaluations == 2 and ga.simulations == 1000
    rng = np.random.default_rng(1)
    inherited = [real.random(rng) for _ in range(2)]  # the GA's first draws: its initial population
    for ind in ga.population:
        loop = ind.learning
        assert len(loop.trials) == 500 and loop.outcome.fitness == ind.fitness
        assert any(np.array_equal(loop.trials[0].brain, x) for x in inherited)  # trial 0: the inherited brain
        assert ind.fitness > -1e-3 and np.allclose(ind.genes, TARGET, atol=0.03)  # Lamarckian: written back
        assert ind.fitness == max(t.outcome.fitness for t in loop.trials)
        brains = np.array([t.brain for t in loop.trials])
        assert np.all((brains >= -5.0) & (brains <= 5.0))  # CMA-ES's bounds are the genome's


@pytest.mark.parametrize(
    "options",
    [
        {},
        {"controller": "rotation"},
        {"controller": "mixed"},
        {"solid_gene": True},
        {"feedback": True},
        {"max_range": 0},
    ],
)
def test_the_brain_vector_round_trips_and_leaves_the_body_alone(options):
    g = nb.TreeGenome(init_modules=8, max_modules=10, **options)
    rng = np.random.default_rng(3)
    for _ in range(20):
        genes = g.mutate(g.random(rng), rng)
        x, lower, upper = g.brain(genes)
        assert x.shape == lower.shape == upper.shape and np.all((lower <= x) & (x <= upper))
        assert g.with_brain(genes, x) == genes  # exact round trip
        assert g.with_brain(genes, x) is not genes
        top = g.with_brain(genes, upper)
        assert shape(top) == shape(genes) and np.array_equal(g.brain(top)[0], upper)
        assert top["drive"] == [1.12, 1.12] and g.decode(top).n_modules == g.n_modules(genes)
        bottom = g.brain(g.with_brain(genes, lower))[0]
        assert np.array_equal(bottom, lower)
        # the head's genes and the joints' kinds are not brain genes
        assert g.with_brain(genes, lower)["tree"]["offset"] == genes["tree"]["offset"]
        with pytest.raises(ValueError, match="brain genes, got a vector of"):
            g.with_brain(genes, x[:-1])
        with pytest.raises(ValueError):
            g.with_brain(genes, upper + 1.0)
    n_joints = g.n_modules(genes) - 1
    n_gains = 8 if options.get("feedback") else 0
    assert len(x) >= 2 + n_gains + n_joints  # drives, gains, an offset per joint (and ranges)
    if options.get("max_range") == 0 or options.get("controller") == "rotation":
        assert len(x) == 2 + n_gains + n_joints


def test_lamarckian_writes_the_learned_brain_back_and_baldwinian_does_not(tmp_path):
    lamarck = small_ga(store=tmp_path / "l.sqlite")
    baldwin = small_ga(store=tmp_path / "b.sqlite", learning=nb.Learning(budget=7, popsize=3, mode="baldwinian"))
    lamarck.run(2)
    baldwin.run(2)
    g = lamarck.genome
    first_l, first_b = lamarck.store.individuals(0), baldwin.store.individuals(0)
    # generation 0: the same bodies and seeds, so the same trials and fitnesses; only the genes kept differ
    assert [r["fitness"] for r in first_l] == [r["fitness"] for r in first_b]
    loops = baldwin.store.learned([r["id"] for r in first_b])
    learned_somewhere = False
    for rl, rb in zip(first_l, first_b):
        loop = loops[rb["id"]]
        assert list(g.brain(rb["genes"])[0]) == list(loop.trials[0].brain)  # Baldwinian: inherited genes
        assert list(g.brain(rl["genes"])[0]) == list(loop.brain)  # Lamarckian: the best trial's brain
        assert rl["genes"] == g.with_brain(rb["genes"], loop.brain)
        learned_somewhere |= loop.best != 0 and rl["genes"] != rb["genes"]
    assert learned_somewhere  # some body found a better brain than the one it was born with
    # the robot that scored the fitness is the learned one in both modes
    for ga in (lamarck, baldwin):
        best = ga.best
        assert np.array_equal(g.brain(best.scored_genes)[0], best.learning.brain)
        assert (best.scored_genes == best.genes) == (ga is lamarck or best.learning.best == 0)
    # so after the first generation the two runs differ
    assert contents(lamarck.store)[0] != contents(baldwin.store)[0]
    # and every trial is stored with its body: budget trials a body, one of them best
    individuals, trials = contents(baldwin.store)
    assert len(trials) == 7 * len(individuals) == 7 * (4 + 2 * 2) and baldwin.simulations == len(trials)
    assert [t["individual"] for t in trials] == [r["id"] for r in individuals for _ in range(7)]
    assert all(sum(t["best"] for t in trials if t["individual"] == r["id"]) == 1 for r in individuals)
    # resuming a Baldwinian run rebuilds the learned robots of the population
    resumed = nb.GA.resume(tmp_path / "b.sqlite", progress=False, read_only=True)
    assert [i.scored_genes for i in resumed.population] == [i.scored_genes for i in baldwin.population]


def test_the_same_run_with_one_or_two_workers_threads_or_processes(tmp_path):
    np.random.seed(1)  # cma must not read numpy's global random state: it differs before each run
    serial = small_ga(store=tmp_path / "serial.sqlite")
    serial.run(2)
    runs = []
    for name, pool in (("threads", ThreadPoolExecutor(2)), ("processes", ProcessPoolExecutor(2))):
        np.random.seed(len(runs) + 2)
        with pool:
            ga = small_ga(store=tmp_path / f"{name}.sqlite", executor=pool)
            ga.run(2)
        runs.append(ga)
    for ga in runs:
        assert contents(ga.store) == contents(serial.store)
        assert [(i.id, i.fitness) for i in ga.population] == [(i.id, i.fitness) for i in serial.population]


def test_with_a_share_only_the_best_bodies_by_their_inherited_brain_learn(tmp_path):
    half = nb.Learning(budget=7, popsize=3, share=0.5)
    ga = small_ga(store=tmp_path / "half.sqlite", learning=half, population=6, children=3)
    ga.run(2)
    every = small_ga(store=tmp_path / "every.sqlite", population=6, children=3)  # share 1, the same seed
    every.run(0)
    loops = ga.store.learned([r["id"] for r in ga.store.individuals()])
    every_loops = every.store.learned([r["id"] for r in every.store.individuals(0)])
    for generation, n in ((0, 6), (1, 3), (2, 3)):
        ids = [r["id"] for r in ga.store.individuals(generation)]
        firsts = [loops[i].trials[0].outcome.fitness for i in ids]
        learners = [i for i in ids if len(loops[i].trials) == 7]
        assert len(learners) == -(-n // 2)  # ceil(share n) of them learn, the others keep one trial
        assert all(len(loops[i].trials) == 1 and loops[i].best == 0 for i in set(ids) - set(learners))
        ranked = sorted(ids, key=lambda i: -firsts[ids.index(i)] if np.isfinite(firsts[ids.index(i)]) else np.inf)
        assert set(learners) == set(ranked[: len(learners)])  # the best by their inherited brain
        if generation == 0:  # a body that learns makes the trials it would make if every body learned
            for i in learners:
                assert loops[i].trials == every_loops[i].trials
    assert ga.simulations == len(ga.store.trials()) == 6 + 3 + 3 + 6 * (3 + 2 + 2) < 7 * ga.evaluations
    resumed = nb.GA.resume(tmp_path / "half.sqlite", progress=False, read_only=True)
    assert (resumed.simulations, resumed.evaluations) == (ga.simulations, ga.evaluations)
    # stopped and resumed, or on two threads: the same run
    ga.run(1)
    ga.store.close()
    again = small_ga(store=tmp_path / "again.sqlite", learning=half, population=6, children=3)
    again.run(2)
    again.store.close()
    with ThreadPoolExecutor(2) as pool:
        resumed = nb.GA.resume(tmp_path / "again.sqlite", executor=pool, progress=False)
        resumed.run(1)
    assert contents(resumed.store) == contents(RunStore(tmp_path / "half.sqlite", writer=False))
    assert resumed.simulations == ga.simulations


def test_a_plain_store_stays_as_it_was_and_a_damaged_trial_is_found(tmp_path):
    plain = small_ga(learning=None, store=tmp_path / "plain.sqlite")
    plain.run(1)
    with sqlite3.connect(tmp_path / "plain.sqlite") as db:
        tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        assert "learning_trials" not in tables and db.execute("PRAGMA user_version").fetchone()[0] == 2
        assert db.execute("SELECT COUNT(*) FROM setup WHERE key = 'learning'").fetchone()[0] == 0
    assert plain.store.trials() == [] and plain.simulations == plain.evaluations
    path = tmp_path / "learns.sqlite"
    ga = small_ga(store=path)
    ga.run(1)
    ga.store.close()
    with sqlite3.connect(path) as db:
        assert db.execute("PRAGMA user_version").fetchone()[0] == 3  # an older neubot refuses it
        db.execute("UPDATE learning_trials SET fitness = fitness + 1 WHERE individual = 5 AND k = 3")
    with pytest.raises(StoreError, match="generation 1 does not match its checksum"):
        RunStore(path, writer=False).verify()


RUNNER = textwrap.dedent("""
    import sys
    import neubot as nb
    store, generations = sys.argv[1], int(sys.argv[2])
    try:
        ga = nb.GA.resume(store, progress=False)
    except FileNotFoundError:
        ga = nb.GA(nb.TreeGenome(init_modules=3, max_modules=4), nb.Task(settle=0.5, duration=2.0),
                   nb.fitness.generic, population=4, children=2, seed=7, selection="roulette", progress=False,
                   store=store, learning=nb.Learning(budget=7, popsize=3))
    print(f"from generation {ga.generation}", flush=True)
    for _ in range(generations - ga.generation):
        ga.run(1)
        print(f"generation {ga.generation}: {ga.simulations} simulations", flush=True)
    print(f"done at generation {ga.generation}")
""")


@pytest.mark.slow  # two interpreters and a 30-generation reference, as test_coevolution's
def test_kill_9_mid_run_then_resume_gives_the_uninterrupted_run(tmp_path):
    script, store, log = tmp_path / "runner.py", tmp_path / "killed.sqlite", tmp_path / "log.txt"
    script.write_text(RUNNER)
    generations = 30
    with open(log, "w") as out:
        proc = subprocess.Popen([sys.executable, str(script), str(store), str(generations)], stdout=out)
        deadline = time.time() + 120
        while time.time() < deadline and proc.poll() is None:  # kill it once a few generations are stored
            if "generation 3:" in log.read_text():
                break
            time.sleep(0.02)
        assert proc.poll() is None, "the run ended before it could be killed"
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    printed = log.read_text().splitlines()
    assert printed[:4] == [
        "from generation 0",
        "generation 1: 42 simulations",  # (4 + 2) bodies of 7 trials
        "generation 2: 56 simulations",
        "generation 3: 70 simulations",
    ]
    assert proc.returncode == -signal.SIGKILL
    stopped_at = nb.GA.resume(store, progress=False, read_only=True).generation
    assert 3 <= stopped_at < generations
    done = subprocess.run(
        [sys.executable, str(script), str(store), str(generations)], capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr[-3000:]
    assert done.stdout.splitlines()[0] == f"from generation {stopped_at}"
    assert done.stdout.splitlines()[-1] == f"done at generation {generations}"
    resumed = nb.GA.resume(store, progress=False)
    reference = small_ga(store=tmp_path / "reference.sqlite")
    reference.run(generations)
    assert contents(resumed.store) == contents(reference.store)
    assert np.array_equal(resumed.history.best, reference.history.best)
    assert [(i.id, i.fitness) for i in resumed.population] == [(i.id, i.fitness) for i in reference.population]


RUN_FILE = """
name = "tiny_learning"
generations = 1
fitness = 1
seeds = [3]

[genome]
kind = "tree"
init_modules = 3
max_modules = 4

[task]
duration = 2.0
settle = 0.5

[ga]
population = 3
children = 2
workers = 1

[learning]
budget = 5
mode = "baldwinian"
popsize = 2
"""


def test_a_run_file_with_learning_runs_and_the_commands_show_the_learned_robot(tmp_path, capsys):
    from neubot import cli
    from neubot.evolution import runfile

    path = tmp_path / "tiny.toml"
    path.write_text(RUN_FILE)
    out = tmp_path / "out"
    assert cli.main(["evolve", str(path), "--out", str(out), "--no-views"]) == 0
    printed = capsys.readouterr().out
    assert "baldwinian learning of 5 trials a body" in printed
    assert "seed 3: generation 1 (25 simulations), best fitness" in printed
    ga = nb.GA.resume(out / "seed3" / "ga.sqlite", progress=False, read_only=True)
    assert ga.learning == nb.Learning(budget=5, mode="baldwinian", popsize=2)
    assert len(ga.store.trials()) == 5 * (3 + 2)
    best = json.loads((out / "seed3" / "best_genes.json").read_text())
    assert best["genes"] == ga.best.genes and best["learned_genes"] == ga.best.scored_genes
    assert nb.Robot.load(out / "seed3" / "best_robot.json") == ga.best.robot  # the learned robot
    assert cli.main(["runs", str(out)]) == 0
    assert "seed3" in capsys.readouterr().out
    assert cli.main(["best", str(out / "seed3"), "--out", str(tmp_path / "best"), "--no-views"]) == 0
    assert nb.Robot.load(tmp_path / "best" / "best_robot.json") == ga.best.robot
    # the example run file: set 1's seeds 1-4 with Lamarckian learning
    runs = runfile.load_runs(RUNS / "set1_learning.toml")
    assert [r.seed for r in runs] == [1, 2, 3, 4]
    assert all(r.make_learning() == nb.Learning(budget=25, popsize=6) for r in runs)
    assert "learning" not in runfile.load_runs(RUNS / "set1.toml")[0].to_dict()  # other runs as they were


class NoBrain(Genome):
    def random(self, rng):
        return 0


def test_bad_options_give_clear_errors(tmp_path):
    for options, message in (
        ({"budget": 0}, "budget must be a whole number >= 1"),
        ({"budget": 2.5}, "budget must be a whole number >= 1"),
        ({"mode": "darwinian"}, "mode must be one of"),
        ({"sigma0": 0.0}, r"sigma0 must be in \(0, 1\]"),
        ({"sigma0": 2.0}, r"sigma0 must be in \(0, 1\]"),
        ({"popsize": 1}, "popsize must be None or a whole number >= 2"),
        ({"share": 0.0}, r"share must be in \(0, 1\]"),
        ({"share": 1.5}, r"share must be in \(0, 1\]"),
    ):
        with pytest.raises(ValueError, match=message):
            nb.Learning(**options)
    with pytest.raises(ValueError, match="unknown option 'budjet'; known: budget, mode, sigma0, popsize, share"):
        nb.Learning.from_dict({"budjet": 3})
    assert nb.Learning.from_dict(nb.Learning(popsize=4).to_dict()) == nb.Learning(popsize=4)
    assert "share" not in nb.Learning().to_dict()  # every body learns: the setup of the stores of before
    assert nb.Learning.from_dict(nb.Learning(share=0.3).to_dict()) == nb.Learning(share=0.3)
    # ceil(share n), at least one, without floating point's 0.3 x 10 = 3.0000000000000004
    assert [nb.Learning(share=q).learners(10) for q in (0.3, 0.7, 0.25, 0.01, 1.0)] == [3, 7, 3, 1, 10]
    with pytest.raises(TypeError, match="learning must be a neubot.Learning"):
        small_ga(learning={"budget": 3})
    with pytest.raises(TypeError, match="NoBrain has no brain genes to learn"):
        nb.GA(NoBrain(), fitness=float, learning=nb.Learning())
    bad = tmp_path / "bad.toml"
    bad.write_text(RUN_FILE.replace('mode = "baldwinian"', 'mode = "lamarck"'))
    with pytest.raises(ValueError, match=r"bad.toml: seed 3: \[learning\] Learning: mode must be one of"):
        from neubot.evolution import runfile

        runfile.load_runs(bad)


def test_a_body_costs_its_budget_even_when_it_fails():
    """Trials that fail rank last and CMA-ES goes on: the loop makes exactly `budget` trials."""
    g = genome()
    genes = g.random(np.random.default_rng(0))
    loop = learn(g, TASK, genes, lambda traj: float("nan"), nb.Learning(budget=5, popsize=2), seed=1)
    assert len(loop.trials) == 5 and loop.best == 0 and np.isnan(loop.outcome.fitness)
    assert len({t.brain for t in loop.trials}) == 5  # CMA-ES sampled new brains all the same
