"""Run stores of neubot 0.1 (pickled setup) under neubot 0.2 (issue 18): a run file's co-evolution run is
migrated to JSON and continues bit for bit as neubot 0.1 would have continued it; a run whose genome was a
pickled object is refused with its version and what to do; and no pickle of a store is ever executed.

tests/data/v1_*.sqlite were written by neubot 0.1 itself (tests/data/make_v1_stores.py says how), with
v1_coevolution.json what neubot 0.1 made of the same run one generation further."""

import json
import os
import pickle
import shutil
import sqlite3
from pathlib import Path

import pytest

import neubot as nb
from neubot import cli
from neubot.evolution import runfile, runs, store_migration
from neubot.evolution.store import APPLICATION_ID, VERSION, RunStore, StoreError, _checksum

DATA = Path(__file__).parent / "data"
REFUSED = (
    r"a run store of version 1 \(neubot 0\.1: pickled setup\), which this neubot \(store version 2\) reads only "
    r"when it can rebuild the run from plain data; {why}\. Continue the run with neubot 0\.1 "
    r"\(pip install 'neubot<0\.2'\), or start it again with this one"
)


def copy(name, tmp_path, to=None) -> Path:
    path = tmp_path / (to or name)
    path.parent.mkdir(parents=True, exist_ok=True)
    shutil.copy(DATA / name, path)
    return path


def pragmas(path):
    with sqlite3.connect(path) as db:
        return db.execute("PRAGMA application_id").fetchone()[0], db.execute("PRAGMA user_version").fetchone()[0]


def blobs(path) -> list:
    """Every value of every column of every table that is a BLOB or starts with the pickle header."""
    found = []
    with sqlite3.connect(path) as db:
        tables = [r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")]
        for table in tables:
            columns = [r[1] for r in db.execute(f"PRAGMA table_info({table})")]
            for row in db.execute(f"SELECT * FROM {table}"):
                for column, value in zip(columns, row):
                    if isinstance(value, bytes) or (isinstance(value, str) and value.startswith("\x80")):
                        found.append((table, column, value[:20]))
    return found


def test_the_old_stores_are_what_neubot_0_1_wrote():
    for name in ("v1_coevolution.sqlite", "v1_python_genome.sqlite"):
        assert pragmas(DATA / name) == (APPLICATION_ID, 0)
        with sqlite3.connect(DATA / name) as db:
            setup = dict(db.execute("SELECT key, value FROM setup"))
            assert all(isinstance(v, bytes) and v.startswith(b"\x80") for v in setup.values())
            assert {"genome", "fitness", "population", "children", "tournament"} <= set(setup)
            assert db.execute("SELECT COUNT(*) FROM generations WHERE checksum IS NOT NULL").fetchone()[0] == 3
        assert len(blobs(DATA / name)) > 8  # the setup and the populations
    assert "run_config" not in dict(sqlite3.connect(DATA / "v1_python_genome.sqlite").execute("SELECT * FROM setup"))


def test_a_coevolution_store_of_neubot_0_1_is_migrated_and_continues_bit_for_bit(tmp_path):
    path = copy("v1_coevolution.sqlite", tmp_path)
    ga = nb.GA.resume(path, progress=False)
    # the run as its run file described it (tests/data/make_v1_stores.py), in the new design's terms
    assert isinstance(ga.genome, nb.TreeGenome) and ga.generation == 2 and ga.evaluations == 8
    config = ga.genome.to_config()
    assert (config["controller"], config["init_modules"], config["p_mutation"]) == ("cpg", 3, 0.6)
    assert "p_mut" not in config and ga.genome.operators == nb.TreeOperators(p_mutation=0.6)
    # from [genome], and 0.1's motor reading (the default until 0.3)
    assert ga.task == nb.Task(settings=nb.Settings(module_mu=0.5, motor="literal"), duration=4.0, settle=1.0)
    assert ga.fitness is nb.fitness.generic  # Table 10.1 no. 1
    assert (ga.population_size, ga.children, ga.selection, ga.tournament) == (4, 2, "roulette", 2)
    # rewritten as version 2: no pickle left, every setup value JSON
    assert pragmas(path) == (APPLICATION_ID, VERSION) and blobs(path) == []
    with sqlite3.connect(path) as db:
        setup = {k: json.loads(v) for k, v in db.execute("SELECT key, value FROM setup")}
    assert setup["genome"] == config and setup["task"] == ga.task.to_dict()
    assert setup["fitness"] == "neubot.sim.fitness:generic"
    # the run description is one of this neubot's run files, and builds the genome and task stored
    run = runfile.Run(**setup["run_config"])
    runfile.check_run(run)
    assert run.genome == {"kind": "tree", "controller": "cpg", "init_modules": 3, "p_mutation": 0.6}
    assert run.task == {"duration": 4.0, "settle": 1.0} and run.settings == {"motor": "literal", "module_mu": 0.5}
    assert run.make_genome().to_config() == config and run.make_task(run.make_genome()) == ga.task
    assert run.fitness_function() is ga.fitness
    # it goes on as neubot 0.1 went on from the same store
    ga.run(1)
    expected = json.loads((DATA / "v1_coevolution.json").read_text())
    assert ga.generation == expected["generation"] == 3 and ga.evaluations == expected["evaluations"]
    assert list(ga.history.best) == expected["best"] and list(ga.history.mean) == expected["mean"]
    assert [[i.id, i.fitness] for i in ga.population] == expected["population"]
    assert ga.best.genes == expected["best_genes"]
    ga.store.close()
    with sqlite3.connect(path) as db:  # the speeds 0.2 added: unknown for 0.1's evaluations, known for ours
        rows = db.execute("SELECT generation, speed, speed_xy, path_speed, head_speed, broken FROM individuals")
        for generation, speed, *added in rows:
            assert speed is not None and (added == [None] * 4) == (generation < 3), (generation, added)
    again = nb.GA.resume(path, progress=False)  # its checksums hold: the migration rewrote them
    assert again.generation == 3 and [i.fitness for i in again.population] == [f for _, f in expected["population"]]


def test_a_migration_that_fails_half_way_leaves_the_old_store(tmp_path, monkeypatch):
    """One transaction: a migration interrupted after it dropped the old setup leaves the store as 0.1 wrote
    it, and the next open migrates it."""
    path = copy("v1_coevolution.sqlite", tmp_path)
    calls = []

    def interrupted(*args):
        calls.append(args)
        if len(calls) > 3:  # the 3 generations' old checksums are checked before the transaction
            raise KeyboardInterrupt
        return checksum(*args)

    checksum = store_migration._checksum

    monkeypatch.setattr(store_migration, "_checksum", interrupted)  # the new checksums: the last step
    with pytest.raises(KeyboardInterrupt):
        nb.GA.resume(path)
    assert len(calls) == 1 + 3  # the old generations checked (0.1's checksums), then the first new one
    monkeypatch.undo()
    assert pragmas(path) == (APPLICATION_ID, 0)
    with sqlite3.connect(path) as db:
        setup = dict(db.execute("SELECT key, value FROM setup"))
        columns = [r[1] for r in db.execute("PRAGMA table_info(individuals)")]
    assert "run_config" in setup and all(v.startswith(b"\x80") for v in setup.values())
    assert "speed_xy" not in columns
    assert nb.GA.resume(path, progress=False).generation == 2


def test_neubot_resume_and_runs_read_a_migrated_run_folder(tmp_path, capsys):
    path = copy("v1_coevolution.sqlite", tmp_path, to="old/seed7/ga.sqlite")
    assert cli.main(["runs", str(tmp_path / "old")]) == 0
    table = capsys.readouterr().out.splitlines()
    assert table[0].split()[:2] == ["run", "gens"] and table[1].split()[:2] == ["seed7", "2"]
    assert cli.main(["resume", str(path.parent), "--generations", "3", "--no-views"]) == 0
    out = capsys.readouterr().out
    assert f"neubot resume: v1 seed 7 in {path.parent}, up to 3 generations in all" in out
    best = json.loads((DATA / "v1_coevolution.json").read_text())["best"][-1]
    assert f"v1 seed 7: generation 3, best fitness {best:.3f}" in out and "; 1 generation in " in out
    ga, run = runs.load_result(path.parent)
    assert ga.generation == 3 and run.name == "v1" and run.seed == 7


def test_a_store_whose_genome_was_a_pickled_object_is_refused_with_its_version_and_what_to_do(tmp_path):
    path = copy("v1_python_genome.sqlite", tmp_path)
    before = path.read_bytes()
    why = "its genome was given from Python and is stored only as a pickled object"
    for open_it in (
        lambda: nb.GA.resume(path),
        lambda: nb.GA.resume(path, read_only=True),
        lambda: RunStore(path, writer=False),
        lambda: nb.GA(nb.TreeGenome(), fitness=nb.fitness.generic, store=path),
    ):
        with pytest.raises(StoreError, match=REFUSED.format(why=why)) as caught:
            open_it()
        assert str(caught.value).startswith(f"{path}: a run store of version 1")
        assert path.read_bytes() == before  # left as it was, for neubot 0.1 to continue
    folder = copy("v1_python_genome.sqlite", tmp_path, to="old/seed3/ga.sqlite").parent
    (row,) = runs.runs_table(tmp_path / "old")
    assert row["run"] == str(folder) and "a run store of version 1" in row["error"]


class Evil:
    """A pickle whose unpickling runs a shell command (what pickle.loads of a stranger's store may do)."""

    def __init__(self, marker):
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


def _replace(path, sql, *args):
    with sqlite3.connect(path) as db:
        db.execute(sql, args)


@pytest.mark.parametrize("where", ["run_config", "genome", "population", "fitness"])
def test_a_pickle_in_an_old_store_is_never_executed(tmp_path, where):
    marker = tmp_path / "pwned"
    evil = pickle.dumps(Evil(marker))
    pickle.loads(evil)  # the pickle is live: plain pickle.loads runs it
    assert marker.exists()
    marker.unlink()
    if where == "genome":  # a Python-given run: its genome row is the only description of the run
        path = copy("v1_python_genome.sqlite", tmp_path)
        _replace(path, "UPDATE setup SET value = ? WHERE key = 'genome'", evil)
        why = "its genome was given from Python and is stored only as a pickled object"
    else:
        path = copy("v1_coevolution.sqlite", tmp_path)
        if where == "run_config":
            _replace(path, "UPDATE setup SET value = ? WHERE key = 'run_config'", evil)
            why = r"its run description cannot be read \(UnpicklingError: refused to load posix.system\)"
        elif where == "population":  # with the checksum neubot 0.1 would have written for it
            with sqlite3.connect(path) as db:
                g, best, mean, rng = db.execute("SELECT generation, best, mean, rng FROM generations").fetchone()
                individuals = db.execute(
                    "SELECT id, generation, genes, fitness, status, speed, modules, parents, ops FROM individuals "
                    "WHERE generation = ? ORDER BY id",
                    (g,),
                ).fetchall()
                db.execute(
                    "UPDATE generations SET population = ?, checksum = ? WHERE generation = ?",
                    (evil, _checksum(g, best, mean, rng, evil, individuals), g),
                )
            why = r"generation 0's population is not plain data \(refused to load posix.system\)"
        else:  # the fitness: read as the name it refers to, never loaded
            old = pickle.loads(
                sqlite3.connect(path).execute("SELECT value FROM setup WHERE key = 'run_config'").fetchone()[0]
            )
            old["fitness"] = "neubot.fitness:generic"
            _replace(path, "UPDATE setup SET value = ? WHERE key = 'run_config'", pickle.dumps(old))
            _replace(path, "UPDATE setup SET value = ? WHERE key = 'fitness'", evil)
            why = None
    if why is None:
        ga = nb.GA.resume(path, progress=False)
        assert ga.fitness is nb.fitness.generic and ga.store.load_setup()["fitness"] == "neubot.fitness:generic"
        assert blobs(path) == []  # the evil pickle is gone, unread
    else:
        before = path.read_bytes()
        with pytest.raises(StoreError, match=REFUSED.format(why=why)):
            nb.GA.resume(path)
        assert path.read_bytes() == before
    assert not marker.exists()
