"""Issue 19 (hardening, round 3), the run store's part: a run stopped in generation 0 continues, another
path to a store finds its lock, a spliced or edited store is refused, populations of any size resume."""

import os
import sqlite3
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from stored_fitness import square

import neubot as nb
from neubot.evolution.genome import RealGenome
from neubot.evolution.store import RunStore, StoreError


def toy(**options) -> nb.GA:
    return nb.GA(
        RealGenome(-np.ones(3), np.ones(3)), None, square, population=6, children=3, seed=3, progress=False, **options
    )


def test_a_run_stopped_in_generation_0_starts_it_again_and_matches_an_uninterrupted_twin(tmp_path):
    path = tmp_path / "run.sqlite"
    toy(store=path).store.close()  # the setup is stored, no generation is (a kill during generation 0)
    assert RunStore(path, writer=False).generations() == 0
    resumed = nb.GA.resume(path, progress=False)
    resumed.run(3)
    twin = toy()
    twin.run(3)
    assert resumed.history.best.tolist() == twin.history.best.tolist()
    assert [i.genes.tolist() for i in resumed.population] == [i.genes.tolist() for i in twin.population]


def test_another_path_to_the_same_store_finds_its_lock(tmp_path):
    path = tmp_path / "run.sqlite"
    link = tmp_path / "link.sqlite"
    hold = textwrap.dedent("""
        import sys, time
        from neubot.evolution.store import RunStore
        store = RunStore(sys.argv[1])
        print("holding", flush=True)
        time.sleep(60)
    """)
    toy(store=path).store.close()
    os.symlink(path, link)
    with subprocess.Popen([sys.executable, "-c", hold, str(path)], stdout=subprocess.PIPE, text=True) as holder:
        try:
            assert holder.stdout.readline().strip() == "holding"
            for other in (link, tmp_path / "." / ".." / tmp_path.name / "run.sqlite"):
                with pytest.raises(StoreError, match=rf"another process \(pid {holder.pid}\) is writing"):
                    nb.GA.resume(other, progress=False)
        finally:
            holder.kill()


def test_a_population_that_disagrees_with_its_individuals_is_refused(tmp_path):
    path = tmp_path / "run.sqlite"
    ga = toy(store=path)
    ga.run(2)
    ga.store.close()
    db = sqlite3.connect(path)
    with db:  # what a second writer did: an individual rewritten under a population that names it
        db.execute("UPDATE individuals SET fitness = -123.0 WHERE id = (SELECT MIN(id) FROM individuals)")
    db.close()
    with pytest.raises(StoreError, match="disagrees with individual|does not match its checksum"):
        nb.GA.resume(path, progress=False)
    with pytest.raises(StoreError):
        nb.GA.resume(path, progress=False, read_only=True)  # readers check too


@pytest.mark.parametrize(("key", "value"), [("population", "10000000"), ("children", "1000000000"), ("genome", "null")])
def test_an_edited_setup_is_refused(tmp_path, key, value):
    path = tmp_path / "run.sqlite"
    toy(store=path).run(1)
    db = sqlite3.connect(path)
    with db:
        db.execute("UPDATE setup SET value = ? WHERE key = ?", (value, key))
    db.close()
    with pytest.raises(StoreError, match="setup does not match its checksum"):
        nb.GA.resume(path, progress=False)


def test_a_population_larger_than_sqlites_variable_limit_resumes(tmp_path, monkeypatch):
    from neubot.evolution import store

    monkeypatch.setattr(store, "CHUNK", 4)  # the same code path as 250,000 ids with the real chunk
    path = tmp_path / "run.sqlite"
    ga = nb.GA(
        RealGenome(-np.ones(2), np.ones(2)), None, square, population=11, children=5, seed=1, progress=False, store=path
    )
    ga.run(2)
    resumed = nb.GA.resume(path, progress=False)
    assert [i.id for i in resumed.population] == [i.id for i in ga.population]
    assert [i.fitness for i in resumed.population] == [i.fitness for i in ga.population]


def test_stores_hold_no_pickle_and_the_setup_is_json(tmp_path):
    path = tmp_path / "run.sqlite"
    toy(store=path).run(2)
    db = sqlite3.connect(path)
    tables = [r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")]
    cells = [v for t in tables for row in db.execute(f"SELECT * FROM {t}") for v in row]
    assert cells and not any(isinstance(v, bytes) for v in cells)  # no BLOB at all
    assert not any(isinstance(v, str) and v.startswith("\x80") for v in cells)
    assert db.execute("PRAGMA user_version").fetchone()[0] == 2
    setup = dict(db.execute("SELECT key, value FROM setup"))
    assert setup["fitness"] == '"stored_fitness:square"'
    assert '"kind": "real"' in setup["genome"]
