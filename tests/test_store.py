"""The run store keeps SQLite's promises (one writer, its own files, an intact history), and fitness values
that are not real numbers are named errors or a documented rule."""

import math
import sqlite3
import subprocess
import sys
import textwrap
import warnings

import numpy as np
import pytest

import neubot as nb
from neubot.evolution.ga import EvaluationError
from neubot.evolution.genome import RealGenome
from neubot.evolution.store import RunStore, StoreError


def square(x):
    return -float(np.sum(x**2))


def toy(store=None, fitness=square, **kw):
    return nb.GA(
        genome=RealGenome(-np.ones(3), np.ones(3)),
        fitness=fitness,
        population=6,
        children=3,
        seed=1,
        progress=False,
        store=store,
        **kw,
    )


HOLD = textwrap.dedent("""
    import sys, time
    from neubot.evolution.store import RunStore
    store = RunStore(sys.argv[1])
    print("holding", flush=True)
    time.sleep(60)
""")


def test_a_second_writer_is_refused_by_name(tmp_path):
    path = tmp_path / "run.sqlite"
    with subprocess.Popen([sys.executable, "-c", HOLD, str(path)], stdout=subprocess.PIPE, text=True) as holder:
        try:
            assert holder.stdout.readline().strip() == "holding"
            with pytest.raises(StoreError, match=rf"another process \(pid {holder.pid}\) is writing this run store"):
                toy(store=path)
            RunStore(path, writer=False).close()  # readers are welcome
        finally:
            holder.kill()
    toy(store=path).run(1)  # the lock went with the process


def test_two_gas_started_at_once_never_splice(tmp_path):
    path = tmp_path / "run.sqlite"
    script = textwrap.dedent(f"""
        import sys, numpy as np, neubot as nb
        from neubot.evolution.genome import RealGenome
        def f(x): return -float(np.sum(x ** 2))
        ga = nb.GA(genome=RealGenome(-np.ones(3), np.ones(3)), fitness=f, population=6, children=3,
                   seed=int(sys.argv[1]), progress=False, store={str(path)!r})
        ga.run(200)
    """)
    procs = [
        subprocess.Popen([sys.executable, "-c", script, str(seed)], stderr=subprocess.PIPE, text=True)
        for seed in (1, 2)
    ]
    errors = [p.communicate(timeout=120)[1] for p in procs]
    codes = [p.returncode for p in procs]
    assert sorted(codes) == [0, 1]  # one ran, the other was refused
    assert "is writing this run store" in errors[codes.index(1)] or "holds a run already" in errors[codes.index(1)]
    winner = 1 + codes.index(0)
    alone = nb.GA(
        genome=RealGenome(-np.ones(3), np.ones(3)),
        fitness=square,
        population=6,
        children=3,
        seed=winner,
        progress=False,
    )
    alone.run(200)
    stored = RunStore(path, writer=False)
    assert stored.history()[0] == list(alone.history.best) and stored.evaluations() == 6 + 200 * 3
    # the runner's fitness lived in its __main__: loading the run here says so by name
    with pytest.raises(StoreError, match="run.sqlite: the run's fitness cannot be loaded"):
        stored.load_setup()


def test_the_same_process_may_resume_the_run_it_made(tmp_path):
    path = tmp_path / "run.sqlite"
    first = toy(store=path)
    first.run(2)
    second = nb.GA.resume(path)  # takes the store over; the first GA may no longer write
    second.run(1)
    with pytest.raises(StoreError, match="closed"):
        first.run(1)
    again = nb.GA.resume(path, read_only=True)
    assert again.generation == 3 and [i.fitness for i in again.population] == [i.fitness for i in second.population]


def test_foreign_empty_truncated_and_changed_files_are_refused(tmp_path):
    foreign = tmp_path / "foreign.sqlite"
    with sqlite3.connect(foreign) as db:
        db.execute("CREATE TABLE t (x)")
    with pytest.raises(StoreError, match="foreign.sqlite: not a neubot run store"):
        nb.GA.resume(foreign)
    with pytest.raises(StoreError, match="not a neubot run store"):
        toy(store=foreign)
    empty = tmp_path / "empty.sqlite"
    empty.write_bytes(b"")
    with pytest.raises(StoreError, match="empty.sqlite: holds no run"):
        nb.GA.resume(empty)
    text = tmp_path / "notes.sqlite"
    text.write_text("these are my notes, not a database\n" * 200)
    with pytest.raises(StoreError, match="notes.sqlite: not a readable run store"):
        nb.GA.resume(text)
    assert text.read_text().startswith("these are my notes")  # and it is left as it was

    good = tmp_path / "run.sqlite"
    toy(store=good).run(5)
    truncated = tmp_path / "truncated.sqlite"
    truncated.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    with pytest.raises(StoreError, match="truncated.sqlite"):
        nb.GA.resume(truncated)

    changed = tmp_path / "changed.sqlite"
    changed.write_bytes(good.read_bytes())
    with sqlite3.connect(changed) as db:  # one number of an old generation, changed behind the store's back
        db.execute("UPDATE individuals SET fitness = fitness + 1e-9 WHERE id = 7")
    with pytest.raises(StoreError, match="changed.sqlite: generation 1 does not match its checksum"):
        nb.GA.resume(changed)
    data = bytearray(good.read_bytes())
    blob_at = data.find(b"\x80\x04")  # inside a pickled population
    data[blob_at + 40 : blob_at + 72] = b"\x00" * 32
    overwritten = tmp_path / "overwritten.sqlite"
    overwritten.write_bytes(bytes(data))
    with pytest.raises(StoreError, match="overwritten.sqlite"):
        nb.GA.resume(overwritten)
    nb.GA.resume(good).run(1)  # the original is intact


@pytest.mark.parametrize("value", ["abc", "1.5", None, np.zeros(3), True, [1.0]])
def test_a_fitness_that_is_not_a_number_names_the_individual(value):
    ga = toy(fitness=lambda x: value)
    with pytest.raises(
        EvaluationError,
        match=r"generation 0, individual 0: TypeError: the fitness function "
        r"returned .* not a real number",
    ):
        ga.run(1)


def test_nan_and_inf_fitness_rank_last_and_are_counted_and_warned_once():
    calls = {"n": 0}

    def sometimes_nan(x):
        calls["n"] += 1
        return float("nan") if calls["n"] % 3 == 0 else (float("inf") if calls["n"] % 7 == 0 else square(x))

    ga = toy(fitness=sometimes_nan)
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        ga.run(10)
    assert sum("rank last" in str(w.message) for w in seen) == 1
    assert ga.nonfinite == sum(1 for k in range(1, calls["n"] + 1) if k % 3 == 0 or k % 7 == 0)
    assert all(np.isfinite(ind.fitness) for ind in ga.population[:3])
    assert np.all(np.isfinite(ga.history.best))


def test_a_store_of_the_earlier_format_is_upgraded(tmp_path):
    """neubot 0.1 stores: no application id, no individuals table, no checksums, (genes, fitness) pairs."""
    import pickle

    path = tmp_path / "old.sqlite"
    ga = toy()
    ga.run(2)
    with sqlite3.connect(path) as db:
        db.executescript(
            "CREATE TABLE setup (key TEXT PRIMARY KEY, value BLOB NOT NULL);"
            "CREATE TABLE generations (generation INTEGER PRIMARY KEY, best REAL, mean REAL, "
            "rng TEXT NOT NULL, population BLOB NOT NULL);"
        )
        setup = {"genome": ga.genome, "fitness": square, "population": 6, "children": 3, "tournament": 2}
        db.executemany("INSERT INTO setup VALUES (?, ?)", [(k, pickle.dumps(v)) for k, v in setup.items()])
        import json

        db.execute(
            "INSERT INTO generations VALUES (?, ?, ?, ?, ?)",
            (
                2,
                ga.history.best[-1],
                ga.history.mean[-1],
                json.dumps(ga.rng.bit_generator.state),
                pickle.dumps([(i.genes, i.fitness) for i in ga.population]),
            ),
        )
    resumed = nb.GA.resume(path)
    resumed.run(1)
    ga.run(1)
    assert [i.fitness for i in resumed.population] == [i.fitness for i in ga.population]
    again = nb.GA.resume(path, read_only=True)
    assert again.generation == 3 and [i.fitness for i in again.population] == [i.fitness for i in ga.population]


INTERRUPTED = textwrap.dedent("""
    import sys
    from concurrent.futures import ThreadPoolExecutor
    import neubot as nb
    store, threads = sys.argv[1], int(sys.argv[2])
    genome = nb.TreeGenome(init_modules=4, settle=1.0, duration=5.0)
    pool = ThreadPoolExecutor(threads) if threads else None
    ga = nb.GA(genome=genome, fitness=nb.fitness.generic, population=8, children=4, seed=3, progress=False,
               store=store, executor=pool)
    ga.run(1)
    print("running", flush=True)
    try:
        ga.run(100000)
    except KeyboardInterrupt:
        print(f"interrupted at generation {ga.generation}", flush=True)
        sys.exit(130)
""")


@pytest.mark.parametrize("threads", [0, 2])
def test_ctrl_c_stops_a_ga_run_and_leaves_its_store_whole(tmp_path, threads):
    import signal
    import time

    store = tmp_path / "run.sqlite"
    with subprocess.Popen(
        [sys.executable, "-c", INTERRUPTED, str(store), str(threads)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    ) as child:
        assert child.stdout.readline().strip() == "running"
        time.sleep(1.0)
        child.send_signal(signal.SIGINT)
        sent = time.perf_counter()
        code = child.wait(timeout=60)
        took = time.perf_counter() - sent
        out, err = child.communicate()
    print(f"{threads} threads: stopped {took * 1e3:.0f} ms after SIGINT; {out.strip()}")
    assert code == 130 and "interrupted at generation" in out, err
    stopped = int(out.split()[-1])
    ga = nb.GA.resume(store)  # verified: every stored generation is whole
    assert ga.generation == stopped >= 1


@pytest.mark.parametrize("after_commit", [False, True])
@pytest.mark.parametrize("done", [0, 2])
def test_an_interrupt_either_side_of_the_commit_leaves_memory_and_store_agreeing(tmp_path, after_commit, done):
    """The race the subprocess test above can hit: Ctrl-C just before, or just after, a generation's commit
    (`done` generations after the initial one, so 0 is initialise())."""
    path = tmp_path / "run.sqlite"
    ga, twin = toy(store=path), toy()
    if done:
        ga.run(done)
    twin.run(done + 2)
    save = ga.store.save_generation

    def interrupted(*args, **kw):
        if after_commit:
            save(*args, **kw)
        raise KeyboardInterrupt

    ga.store.save_generation = interrupted
    with pytest.raises(KeyboardInterrupt):
        ga.run(1) if done else ga.initialise()
    ga.store.save_generation = save
    stored = ga.store.generations()
    assert stored == done + after_commit + (1 if done else 0)
    assert (ga.generation + 1 if ga.population else 0) == stored
    assert ga.evaluations == ga.store.evaluations()
    ga.run(done + 2 - ga.generation)
    assert [i.fitness for i in ga.population] == [i.fitness for i in twin.population]
    assert [i.fitness for i in nb.GA.resume(path, read_only=True).population] == [i.fitness for i in twin.population]


def always_failed(x):  # module level: the store pickles it
    return -math.inf


def minus_zero(x):
    return -0.0


@pytest.mark.parametrize("fitness", [always_failed, minus_zero])
def test_a_generation_with_no_finite_fitness_or_minus_zero_resumes(tmp_path, fitness):
    """SQLite keeps NaN (the history of a generation that all failed) as NULL and -0.0 as 0.0: the
    checksum is of what it gives back, so that such a run still resumes."""
    ga = toy(store=tmp_path / "run.sqlite", fitness=fitness)
    ga.run(2)
    resumed = nb.GA.resume(tmp_path / "run.sqlite", progress=False)
    resumed.run(1)
    assert resumed.generation == 3
