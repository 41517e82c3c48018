"""Run stores of neubot 0.1 (versions 0 and 1: pickled setup and populations) into version 2 (JSON).

No pickle is executed: a restricted unpickler reads only plain values (dicts, lists, numbers, strings),
and a pickled function is read as the name it refers to. A co-evolution run (a run file's, which kept
its description "run_config" as plain data) is rebuilt from that description, checked against every
stored generation's checksum, and rewritten in one transaction. A store whose genome was given from
Python (a pickled object) is refused, with what to do.
"""

from __future__ import annotations

import io
import json
import pickle
import pickletools
import sqlite3
from pathlib import Path

from neubot.evolution.genome.tree import TreeGenome
from neubot.evolution.store import (  # store imports this module when it migrates
    _COLUMNS,
    SETUP_CHECKSUM,
    VERSION,
    StoreError,
    _checksum,
    setup_checksum,
)
from neubot.model.settings import Settings
from neubot.sim import fitness as functions
from neubot.sim.task import Task

OLD_GENOME_KEYS = {"p_mut": "p_mutation", "p_cross": "p_crossover"}  # TreeGenome's names before 0.2
TASK_KEYS = ("duration", "settle", "sample_every")  # TreeGenome options before 0.2 that are the task's
GA_SETTINGS = ("encode_pmut", "max_depth", "max_modules", "init_modules", "type_osc", "rot_vel")
NEW_COLUMNS = (("speed_xy", "REAL"), ("path_speed", "REAL"), ("head_speed", "REAL"), ("broken", "INTEGER"))


class _PlainUnpickler(pickle.Unpickler):
    def find_class(self, module, name):
        raise pickle.UnpicklingError(f"refused to load {module}.{name}")


def _plain(blob: bytes):
    """A pickle of plain values; UnpicklingError for anything that names a class or function."""
    return _PlainUnpickler(io.BytesIO(blob)).load()


def _global_name(blob: bytes) -> str | None:
    """'module:name' of a pickle that is one reference to a function (how a fitness was pickled)."""
    strings: list[str] = []
    names: list[str] = []
    for op, arg, _ in pickletools.genops(blob):
        if op.name in ("SHORT_BINUNICODE", "BINUNICODE", "UNICODE"):
            strings.append(str(arg))
        elif op.name == "GLOBAL":
            names.append(str(arg).replace(" ", ":"))
        elif op.name == "STACK_GLOBAL" and len(strings) >= 2:
            names.append(f"{strings[-2]}:{strings[-1]}")
        elif op.name in ("REDUCE", "BUILD", "NEWOBJ", "OBJ", "INST"):
            return None  # an object, not a plain reference
    return names[0] if len(names) == 1 else None


def _refuse(path: Path, version: int, why: str):
    raise StoreError(
        f"{path}: a run store of version {version} (neubot 0.1: pickled setup), which this neubot (store "
        f"version 2) reads only when it can rebuild the run from plain data; {why}. Continue the run with "
        "neubot 0.1 (pip install 'neubot<0.2'), or start it again with this one"
    )


def _setup_from_run_config(path: Path, version: int, old: dict) -> dict:
    """The version-2 setup rows of a co-evolution run of neubot 0.1."""
    try:
        run = _plain(old["run_config"])
        genome_options = {OLD_GENOME_KEYS.get(k, k): v for k, v in run["genome"].items()}
        task = {k: genome_options.pop(k) for k in TASK_KEYS if k in genome_options}
        if "keep_intact" in genome_options:
            task["broken"] = "fail" if genome_options.pop("keep_intact") else "pieces"
        # 0.1 knew one motor reading, the literal one: its runs say so, as the default is per_step since 0.3
        settings = {"motor": "literal", **{k: v for k, v in run.get("settings", {}).items() if k not in GA_SETTINGS}}
        genome = TreeGenome.from_config(genome_options)
        task_obj = Task(settings=Settings(**settings), **{"settle": 5.0, **task})
        fitness = run["fitness"]
        if isinstance(fitness, int):
            f = functions.TABLE_10_1[fitness]
            fitness = f"{f.__module__}:{f.__qualname__}"
        else:
            fitness = _global_name(old["fitness"]) or fitness
    except (pickle.UnpicklingError, KeyError, TypeError, ValueError) as e:
        _refuse(path, version, f"its run description cannot be read ({type(e).__name__}: {e})")
    # the run's description in the run-file schema of 0.2 (neubot.evolution.runfile.Run), so that it
    # builds the genome and the task stored beside it: the task's keys leave [genome] for [task]
    run = {**run, "genome": {"kind": "tree", **genome_options}, "task": task, "settings": settings}
    return {
        "genome": genome.to_config(),
        "task": task_obj.to_dict(),
        "fitness": fitness,
        "population": _plain(old["population"]),
        "children": _plain(old["children"]),
        "tournament": _plain(old["tournament"]),
        "selection": _plain(old["selection"]) if "selection" in old else "tournament",
        "run_config": run,
    }


def migrate(path: Path, db: sqlite3.Connection, version: int) -> None:
    """Rewrite the store behind `db` as version 2 in one transaction, or raise StoreError saying why not."""
    tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
    if version == 0 and "individuals" in tables:
        version = 1  # neubot 0.1 set no user_version; its later format (individuals, checksums) is version 1
    if "individuals" not in tables:
        _refuse(path, version, "it keeps no individuals (neubot 0.1's first format)")
    old = dict(db.execute("SELECT key, value FROM setup").fetchall())
    if "run_config" not in old:
        _refuse(path, version, "its genome was given from Python and is stored only as a pickled object")
    setup = _setup_from_run_config(path, version, old)
    rows = db.execute("SELECT generation, best, mean, rng, population, checksum FROM generations").fetchall()
    columns = "id, generation, genes, fitness, status, speed, modules, parents, ops"
    new_rows = []
    for generation, best, mean, rng, blob, checksum in rows:
        individuals = db.execute(
            f"SELECT {columns} FROM individuals WHERE generation = ? ORDER BY id", (generation,)
        ).fetchall()
        if checksum is not None and checksum != _checksum(generation, best, mean, rng, blob, individuals):
            raise StoreError(f"{path}: generation {generation} does not match its checksum (the file was changed)")
        try:
            population = _plain(blob)
        except pickle.UnpicklingError as e:
            _refuse(path, version, f"generation {generation}'s population is not plain data ({e})")
        if not isinstance(population, dict):
            _refuse(path, version, f"generation {generation} holds whole individuals (neubot 0.1's first format)")
        text = json.dumps({"ids": list(population["ids"]), "fitness": list(population["fitness"])})
        new_rows.append((text, None, generation))
    with db:
        if not db.in_transaction:  # sqlite3 opens none before DDL: without it, DROP TABLE would commit alone
            db.execute("BEGIN IMMEDIATE")
        db.execute("DROP TABLE setup")
        db.execute("CREATE TABLE setup (key TEXT PRIMARY KEY, value TEXT NOT NULL)")
        db.executemany("INSERT INTO setup VALUES (?, ?)", [(k, json.dumps(v)) for k, v in setup.items()])
        db.execute("INSERT INTO setup VALUES (?, ?)", (SETUP_CHECKSUM, json.dumps(setup_checksum(db))))
        # the columns 0.2 added to `individuals` (unknown for 0.1's evaluations: NULL), then the checksums
        # of the generations over every column, as verify() reads them
        have = {r[1] for r in db.execute("PRAGMA table_info(individuals)")}
        for column, kind in NEW_COLUMNS:
            if column not in have:
                db.execute(f"ALTER TABLE individuals ADD COLUMN {column} {kind}")
        for text, _, generation in new_rows:
            best, mean, rng = db.execute(
                "SELECT best, mean, rng FROM generations WHERE generation = ?", (generation,)
            ).fetchone()
            individuals = db.execute(
                f"SELECT {_COLUMNS} FROM individuals WHERE generation = ? ORDER BY id", (generation,)
            ).fetchall()
            checksum = _checksum(generation, best, mean, rng, text, individuals)
            db.execute(
                "UPDATE generations SET population = ?, checksum = ? WHERE generation = ?", (text, checksum, generation)
            )
        db.execute(f"PRAGMA user_version = {VERSION}")
