"""Issue 19 (hardening, round 3), the run store's part: a run stopped in generation 0 continues, another
path to a store finds its lock, a spliced or edited store is refused, populations of any size resume."""

import os
import sqlite3
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from stored_fitness import square

import neubot as nb
from neubot.evolution.genome import RealGenome
from neubot.evolution.store import RunStore, StoreError

ROOT = Path(__file__).resolve().parents[1]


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


def test_a_reader_holding_a_transaction_for_seconds_does_not_kill_the_writer(tmp_path):
    # item 4: a reader in a read transaction for more than 5 s made the running GA's next save fail with
    # "database is locked". The writer now waits for it (busy timeout 60 s).
    path = tmp_path / "run.sqlite"
    ga = toy(store=path)
    ga.run(1)
    reader = textwrap.dedent(f"""
        import sqlite3, sys, time
        db = sqlite3.connect({str(path)!r}, isolation_level=None)
        db.execute("BEGIN")
        db.execute("SELECT COUNT(*) FROM individuals").fetchone()  # holds SQLite's shared lock from here
        print("reading", flush=True)
        time.sleep(6)
        db.execute("COMMIT")
        print("done", flush=True)
    """)
    child = subprocess.Popen([sys.executable, "-c", reader], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "reading"  # the transaction is open while the GA saves
    ga.run(2)  # two saves, the first while the reader holds its lock
    rest, _ = child.communicate(timeout=30)
    assert rest.strip() == "done" and child.returncode == 0
    assert ga.store.generations() == 4
    ga.store.close()


def test_resume_of_a_file_other_than_the_folders_store_is_refused(tmp_path, capsys):
    # item 5: `neubot resume DIR/other.sqlite` used to start a new run in DIR/ga.sqlite
    from neubot import cli

    other = tmp_path / "other.sqlite"
    toy(store=other).run(1)
    assert cli.main(["resume", str(other)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"neubot: error: {other}") and len(err.splitlines()) == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["other.sqlite"]  # no new store beside it


def stored_run(tmp_path):
    """A small run's folder (its best can be read with `neubot best`)."""
    from dataclasses import replace

    from neubot.evolution import runfile, runs

    (run,) = runfile.load_runs(ROOT / "examples" / "runs" / "main.toml")
    run = replace(run, population=6, children=3, workers=1, task={**run.task, "duration": 2.0, "settle": 0.0})
    runs.evolve(run, tmp_path / "run", generations=3, progress=False, views=False)
    return tmp_path / "run" / "ga.sqlite"


def best_of(store, capsys) -> tuple[int, str]:
    """`neubot best STORE`: its exit code and what it printed to stderr."""
    from neubot import cli

    capsys.readouterr()
    code = cli.main(["best", str(store), "--out", str(store.parent / "best"), "--no-views"])
    return code, capsys.readouterr().err.strip()


def refused(store, capsys, match: str) -> None:
    code, err = best_of(store, capsys)
    assert code != 0 and len(err.splitlines()) == 1, err
    assert err.startswith(f"neubot: error: {store}: ") and match in err, err
    with pytest.raises(StoreError, match=match):
        nb.GA.resume(store, progress=False)


def test_a_setup_key_damaged_in_the_table_or_its_index_is_refused(tmp_path, capsys):
    # item 8, found by fuzz/fuzz_stores.py: a bit flipped in the key 'tournament' of the setup table kept
    # the checksum (it read the keys through their index) and resume failed with KeyError: 'tournament'
    path = stored_run(tmp_path)
    assert best_of(path, capsys)[0] == 0
    reference = (path.parent / "best" / "best_genes.json").read_text()
    intact = path.read_bytes()
    spots = [k for k in range(len(intact)) if intact.startswith(b"tournament", k)]
    assert len(spots) >= 2  # the table's row and the index's entry (and the run description's JSON)
    refusals = 0
    for spot in spots:
        damaged = bytearray(intact)
        damaged[spot + 9] ^= 0x04  # 'tournament' -> 'tournamenp'
        store = tmp_path / f"at{spot}" / "ga.sqlite"
        store.parent.mkdir()
        store.write_bytes(damaged)
        code, err = best_of(store, capsys)
        if code == 0:  # the index's copy: nothing reads the setup through it, so the run is read whole
            assert (store.parent / "best" / "best_genes.json").read_text() == reference
        else:
            assert len(err.splitlines()) == 1 and err.startswith(f"neubot: error: {store}: "), err
            refusals += 1
    assert refusals >= 2  # the table's key and the run description's


def test_a_deleted_generation_or_a_blob_for_a_number_is_refused(tmp_path, capsys):
    # item 8: deleting generation 3's row left its individuals and `neubot best` reported generation 2's
    # best; a BLOB in place of a speed raised TypeError from the checksum's hashing
    intact = stored_run(tmp_path)
    for name, sql, match in (
        ("deleted", "DELETE FROM generations WHERE generation = 3", "generation 3 is missing"),
        ("middle", "DELETE FROM generations WHERE generation = 1", "generation 1 is missing"),
        ("blob", "UPDATE individuals SET speed_xy = X'00' WHERE id = 2", "does not match its checksum"),
    ):
        store = tmp_path / name / "ga.sqlite"
        store.parent.mkdir()
        store.write_bytes(intact.read_bytes())
        with sqlite3.connect(store) as db:
            db.execute(sql)
        db.close()
        refused(store, capsys, match)


def test_every_page_overwritten_gives_the_same_best_or_one_line_naming_the_store(tmp_path, capsys):
    # item 8: SQLite's messages for a damaged page span several lines (a schema, a list of pages)
    intact = stored_run(tmp_path)
    code, _ = best_of(intact, capsys)
    assert code == 0
    reference = (intact.parent / "best" / "best_genes.json").read_text()
    data = intact.read_bytes()
    outcomes = {"same": 0, "refused": 0}
    for page in range(len(data) // 4096):
        store = tmp_path / f"page{page}" / "ga.sqlite"
        store.parent.mkdir()
        store.write_bytes(data[: page * 4096] + bytes(4096) + data[(page + 1) * 4096 :])
        code, err = best_of(store, capsys)
        if code == 0:
            assert (store.parent / "best" / "best_genes.json").read_text() == reference, page
            outcomes["same"] += 1
        else:
            assert len(err.splitlines()) == 1 and err.startswith(f"neubot: error: {store}: "), (page, err)
            outcomes["refused"] += 1
    assert outcomes["refused"] >= len(data) // 4096 - 2, outcomes  # nearly every page matters


def test_text_that_is_not_utf8_is_damage_named_with_the_file(tmp_path, capsys):
    # found by fuzz/long_run.sh (stores through neubot best): 4 bits flipped in the schema's text gave a
    # bare UnicodeDecodeError message without the store's name
    intact = stored_run(tmp_path).read_bytes()
    assert intact.count(b"tablesetupsetup") == 1  # sqlite_master's row: type, name, table name
    store = tmp_path / "damaged" / "ga.sqlite"
    store.parent.mkdir()
    store.write_bytes(intact.replace(b"tablesetupsetup", b"table\xc4etupsetup"))
    refused(store, capsys, "not a readable run store")  # (its message: 'utf-8' codec can't decode ...)
