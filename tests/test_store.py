"""The run store keeps SQLite's promises (one writer, its own files, an intact history), and fitness values
that are not real numbers are named errors or a documented rule."""

import functools
import json
import sqlite3
import subprocess
import sys
import textwrap
import warnings

import numpy as np
import pytest
from stored_fitness import always_failed, env, minus_zero, square

import neubot as nb
from neubot.evolution.ga import EvaluationError
from neubot.evolution.genome import RealGenome
from neubot.evolution.references import reference
from neubot.evolution.store import RunStore, StoreError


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


@pytest.mark.slow
def test_two_gas_started_at_once_never_splice(tmp_path):
    path = tmp_path / "run.sqlite"
    script = textwrap.dedent(f"""
        import sys, numpy as np, neubot as nb
        from neubot.evolution.genome import RealGenome
        from stored_fitness import square
        ga = nb.GA(RealGenome(-np.ones(3), np.ones(3)), fitness=square, population=6, children=3,
                   seed=int(sys.argv[1]), progress=False, store={str(path)!r})
        ga.run(200)
        print("ran seed", sys.argv[1])
    """)
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", script, str(seed)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=env(),
        )
        for seed in (1, 2)
    ]
    outs, errors = zip(*(p.communicate(timeout=120) for p in procs))
    codes = [p.returncode for p in procs]
    assert sorted(codes) == [0, 1], errors  # one ran, the other was refused
    assert "is writing this run store" in errors[codes.index(1)] or "holds a run already" in errors[codes.index(1)]
    winner = 1 + codes.index(0)
    assert outs[codes.index(0)].strip() == f"ran seed {winner}" and outs[codes.index(1)] == ""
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
    # the fitness is stored by name, and this process finds the same function under it
    assert stored.load_setup()["fitness"] == "stored_fitness:square"
    assert nb.GA.resume(path, read_only=True).fitness is square


def test_a_fitness_in_a_scripts_main_is_refused_by_name_before_a_store_is_made(tmp_path):
    """neubot 0.1 pickled the fitness and failed when the run was loaded elsewhere; now the GA says so at
    once, and makes no store."""
    path = tmp_path / "run.sqlite"
    script = textwrap.dedent(f"""
        import numpy as np, neubot as nb
        from neubot.evolution.genome import RealGenome
        def f(x): return -float(np.sum(x ** 2))
        nb.GA(RealGenome(-np.ones(3), np.ones(3)), fitness=f, population=6, children=3, store={str(path)!r})
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120, env=env())
    assert done.returncode == 1 and done.stdout == ""
    assert "TypeError: the fitness function <function f at" in done.stderr
    assert "cannot be stored by name: give a function defined at module level in an importable module" in done.stderr
    assert not path.exists()
    for local in (lambda x: 0.0, functools.partial(lambda x, k: 0.0, k=1), functools.partial(square, 2)):
        with pytest.raises(TypeError, match="cannot be stored by name"):
            toy(store=path, fitness=local)
        assert not path.exists()
    # a functools.partial of an importable function with plain keywords is stored as such
    ga = toy(store=path, fitness=functools.partial(nb.fitness.generic, alpha=0.5))
    assert ga.store.load_setup()["fitness"] == {"function": "neubot.sim.fitness:generic", "keywords": {"alpha": 0.5}}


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
    blob_at = data.find(b'{"ids": [')  # inside a population (JSON)
    assert blob_at > 0
    data[blob_at + 9 : blob_at + 41] = b"\x00" * 32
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


def test_a_store_of_the_earliest_format_is_refused_with_its_version_and_what_to_do(tmp_path):
    """neubot 0.1's first stores: no application id, no individuals table, no checksums, pickled (genes,
    fitness) pairs. Such a store keeps no individuals to rebuild the run from: it is refused, untouched,
    and none of its pickles is loaded (its genome is a pickled object; test_store_migration.py)."""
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
    before = path.read_bytes()
    for open_it in (lambda: nb.GA.resume(path), lambda: nb.GA.resume(path, read_only=True)):
        with pytest.raises(
            StoreError,
            match=r"old.sqlite: a run store of version 0 \(neubot 0\.1: pickled setup\), which this neubot \(store "
            r"version 2\) reads only when it can rebuild the run from plain data; it keeps no individuals "
            r"\(neubot 0\.1's first format\)\. Continue the run with neubot 0\.1 \(pip install 'neubot<0\.2'\), or "
            r"start it again with this one",
        ):
            open_it()
        assert path.read_bytes() == before


def test_a_store_holds_no_pickle(tmp_path):
    """Issue 18: after a GA run with a store, no value of any table is a pickle (or any BLOB), the setup
    values are JSON, and the GA is rebuilt from them."""
    genome = nb.TreeGenome(init_modules=3, operators=nb.TreeOperators(p_struct=0.1))
    task = nb.Task(duration=2.0, settle=0.5, trials=(nb.Trial(), nb.Trial((nb.Light((1.0, 0.0, 0.0)),))))
    for path, ga in (
        (tmp_path / "real.sqlite", toy(store=tmp_path / "real.sqlite")),
        (
            tmp_path / "tree.sqlite",
            nb.GA(
                genome,
                task,
                nb.fitness.generic,
                population=4,
                children=2,
                seed=2,
                progress=False,
                store=tmp_path / "tree.sqlite",
            ),
        ),
    ):
        ga.run(2)
        ga.store.close()
        seen = 0
        with sqlite3.connect(path) as db:
            assert db.execute("PRAGMA user_version").fetchone()[0] == 2
            tables = [r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")]
            assert set(tables) == {"setup", "generations", "individuals"}
            for table in tables:
                columns = [r[1] for r in db.execute(f"PRAGMA table_info({table})")]
                for row in db.execute(f"SELECT * FROM {table}"):
                    for column, value in zip(columns, row):
                        seen += 1
                        assert not isinstance(value, bytes), (table, column)  # no BLOB at all
                        assert not (isinstance(value, str) and value.startswith("\x80")), (table, column)
                        assert not str(value).startswith("b'\\x80"), (table, column)
            setup = {k: json.loads(v) for k, v in db.execute("SELECT key, value FROM setup")}
            for (population,) in db.execute("SELECT population FROM generations"):
                assert set(json.loads(population)) == {"ids", "fitness"}
        assert seen > 50
        assert setup["genome"] == ga.genome.to_config() and setup["fitness"] == reference(ga.fitness, "")
        assert setup["task"] == (None if ga.task is None else ga.task.to_dict())
        again = nb.GA.resume(path, progress=False)
        assert again.genome.to_config() == ga.genome.to_config() and again.task == ga.task
        assert again.fitness is ga.fitness and again.generation == 2
        assert [ga.genome.to_json(i.genes) for i in again.population] == [
            ga.genome.to_json(i.genes) for i in ga.population
        ]


INTERRUPTED = textwrap.dedent("""
    import sys
    from concurrent.futures import ThreadPoolExecutor
    import neubot as nb
    store, threads = sys.argv[1], int(sys.argv[2])
    genome, task = nb.TreeGenome(init_modules=4), nb.Task(settle=1.0, duration=5.0)
    pool = ThreadPoolExecutor(threads) if threads else None
    ga = nb.GA(genome, task, nb.fitness.generic, population=8, children=4, seed=3, progress=False,
               store=store, executor=pool)
    ga.run(1)
    print("running", flush=True)
    try:
        ga.run(100000)
    except KeyboardInterrupt:
        print(f"interrupted at generation {ga.generation}", flush=True)
        sys.exit(130)
""")


@pytest.mark.slow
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


@pytest.mark.parametrize("fitness", [always_failed, minus_zero])
def test_a_generation_with_no_finite_fitness_or_minus_zero_resumes(tmp_path, fitness):
    """SQLite keeps NaN (the history of a generation that all failed) as NULL and -0.0 as 0.0: the
    checksum is of what it gives back, so that such a run still resumes."""
    ga = toy(store=tmp_path / "run.sqlite", fitness=fitness)
    ga.run(2)
    resumed = nb.GA.resume(tmp_path / "run.sqlite", progress=False)
    resumed.run(1)
    assert resumed.generation == 3
