"""Co-evolution runs (ch. 11.2): selection, the run store's records, resuming after kill -9, and the same
run on a Dask cluster, even when one of its workers dies."""

import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
from pathlib import Path

import cloudpickle
import numpy as np
import pytest
from killing import kill_once_stored

import neubot as nb
from neubot.evolution.ga import Individual
from neubot.evolution.genome import TreeGenome

cloudpickle.register_pickle_by_value(sys.modules[__name__])  # Dask workers cannot import the tests


def small_genome():
    return TreeGenome(init_modules=4, max_modules=6)


SMALL_TASK = nb.Task(settle=1.0, duration=3.0)  # tiny, fast episodes: 1 s of settling and 3 s of evaluation


def small_ga(**options):
    defaults = dict(
        genome=small_genome(),
        task=SMALL_TASK,
        fitness=nb.fitness.generic,
        population=8,
        children=4,
        seed=5,
        selection="roulette",
        progress=False,
    )
    return nb.GA(**{**defaults, **options})


def population(ga):
    return [(ga.genome.to_json(ind.genes), ind.fitness, ind.id) for ind in ga.population]


def test_roulette_and_rank_probabilities():
    ga = small_ga()
    ga.population = [Individual(None, f, ga.genome) for f in (3.0, 1.0, 0.0, -2.0, -np.inf)]
    assert np.allclose(ga._selection_weights(), [0.75, 0.25, 0, 0, 0])  # p = f / sum f; <= 0 weighs 0
    ga.population = [Individual(None, f, ga.genome) for f in (0.0, -np.inf)]
    assert np.allclose(ga._selection_weights(), [0.5, 0.5])  # nothing positive: uniform
    ga.selection = "rank"
    ga.population = [Individual(None, f, ga.genome) for f in (9.0, 5.0, 1.0)]
    assert np.allclose(ga._selection_weights(), [3 / 6, 2 / 6, 1 / 6])
    draws = [ga._select(ga._selection_weights()).fitness for _ in range(3000)]
    assert abs(draws.count(9.0) / 3000 - 0.5) < 0.04
    with pytest.raises(ValueError, match="selection must be one of"):
        small_ga(selection="lottery")


def test_the_store_records_every_individual(tmp_path):
    store = tmp_path / "run.sqlite"
    ga = small_ga(store=store)
    ga.run(3)
    rows = ga.store.individuals()
    assert [r["id"] for r in rows] == list(range(8 + 3 * 4)) and ga.evaluations == 20
    assert [r["generation"] for r in rows] == [0] * 8 + [1] * 4 + [2] * 4 + [3] * 4
    for r in rows[:8]:
        assert r["parents"] == [] and r["ops"] == ["random"]
    for r in rows[8:]:
        assert len(r["parents"]) == 2 and all(0 <= p < r["id"] for p in r["parents"])
        assert set(r["ops"]) <= {"crossover", "destructive", "productive", "swap_node", "swap_subtree", "gaussian"}
    for r in rows:
        ga.genome.check(r["genes"])
        assert r["modules"] == ga.genome.n_modules(r["genes"])
        assert r["status"] in ("ok", "stacked", "nan", "unstable", "broken")
        assert (r["fitness"] is None) == (r["status"] != "ok")
        if r["status"] == "ok":
            assert r["speed"] >= 0
    # the best of the population is a recorded individual, with the same fitness
    best = ga.best
    assert rows[best.id]["fitness"] == best.fitness and rows[best.id]["genes"] == best.genes
    # plain SQL works on it
    with sqlite3.connect(store) as db:
        (n,) = db.execute("SELECT COUNT(*) FROM individuals WHERE generation = 2").fetchone()
    assert n == 4


class Flaky:
    """The generic fitness, or an exception while `fail` is set."""

    fail = False

    def __call__(self, traj):
        if self.fail:
            raise RuntimeError("fitness failed")
        return nb.fitness.generic(traj)


def test_a_failed_generation_leaves_no_trace():
    reference = small_ga()
    reference.run(2)
    flaky = Flaky()
    ga = small_ga(fitness=flaky)
    ga.run(1)
    kept = population(ga)
    flaky.fail = True
    with pytest.raises(RuntimeError, match="fitness failed"):
        ga.run(1)
    assert ga.generation == 1 and ga.evaluations == 12 and population(ga) == kept
    assert len(ga.history.best) == 2
    flaky.fail = False
    ga.run(1)  # repeats generation 2 from the same random state
    assert population(ga) == population(reference)


RUNNER = textwrap.dedent("""
    import sys
    import neubot as nb
    from neubot.evolution.genome import TreeGenome
    store, generations = sys.argv[1], int(sys.argv[2])
    genome, task = TreeGenome(init_modules=4, max_modules=6), nb.Task(settle=1.0, duration=3.0)
    try:
        ga = nb.GA.resume(store, progress=False)
    except FileNotFoundError:
        ga = nb.GA(genome, task, nb.fitness.generic, population=8, children=4, seed=5,
                   selection="roulette", progress=False, store=store)
    print(f"from generation {ga.generation}", flush=True)
    ga.run(generations - ga.generation)
    print(f"done at generation {ga.generation}")
""")


@pytest.mark.slow
def test_kill_9_then_resume_gives_the_uninterrupted_run(tmp_path):
    script = tmp_path / "runner.py"
    script.write_text(RUNNER)
    store = tmp_path / "killed.sqlite"
    proc = subprocess.Popen([sys.executable, str(script), str(store), "40"])
    kill_once_stored(proc, store, 4)  # once a few generations are stored
    assert proc.returncode == -signal.SIGKILL
    stopped_at = nb.GA.resume(store, progress=False, read_only=True).generation
    assert 3 <= stopped_at < 40  # killed mid-run
    done = subprocess.run([sys.executable, str(script), str(store), "40"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    assert done.stdout.split("\n")[:2] == [f"from generation {stopped_at}", "done at generation 40"]
    resumed = nb.GA.resume(store, progress=False)
    reference = small_ga()
    reference.run(40)
    assert resumed.generation == 40 and population(resumed) == population(reference)
    assert np.array_equal(resumed.history.best, reference.history.best)
    assert resumed.store.evaluations() == 8 + 40 * 4


class KillWorkerOnce:
    """A fitness that kills the worker process evaluating it, the first time only (a marker file)."""

    def __init__(self, marker):
        self.marker = str(marker)

    def __call__(self, traj):
        if not os.path.exists(self.marker):
            Path(self.marker).write_text(str(os.getpid()))
            os.kill(os.getpid(), signal.SIGKILL)
        return nb.fitness.generic(traj)


@pytest.fixture(scope="module")
def dask_client():
    distributed = pytest.importorskip("dask.distributed")
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None, silence_logs=50
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        yield client


@pytest.mark.slow
def test_a_local_cluster_run_equals_the_serial_one(dask_client):
    serial = small_ga()
    serial.run(3)
    clustered = small_ga(executor=dask_client)
    clustered.run(3)
    assert population(clustered) == population(serial)
    assert np.array_equal(clustered.history.best, serial.history.best)


@pytest.mark.slow
def test_a_killed_dask_worker_loses_nothing(dask_client, tmp_path):
    marker = tmp_path / "killed"
    serial = small_ga()
    serial.run(3)
    clustered = small_ga(executor=dask_client, fitness=KillWorkerOnce(marker))
    clustered.run(3)
    assert marker.exists()  # a worker did die mid-generation, and its episode was run again elsewhere
    assert population(clustered) == population(serial)


def test_a_failed_first_population_leaves_no_trace():
    flaky = Flaky()
    flaky.fail = True
    ga = small_ga(fitness=flaky)
    with pytest.raises(RuntimeError, match="fitness failed"):
        ga.run(1)
    assert ga.population == [] and ga.evaluations == 0
    flaky.fail = False
    ga.run(1)
    reference = small_ga()
    reference.run(1)
    assert population(ga) == population(reference)


@pytest.mark.slow
def test_a_process_pool_run_equals_the_serial_one():
    from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

    serial = small_ga()
    serial.run(2)
    with ProcessPoolExecutor(2) as pool:
        processes = small_ga(executor=pool)
        processes.run(2)
    with ThreadPoolExecutor(2) as pool:
        threads = small_ga(executor=pool)
        threads.run(2)
    assert population(processes) == population(serial) == population(threads)
