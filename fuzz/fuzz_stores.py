"""Damaged run stores against the two paths that read them: `neubot best` (read) and GA.resume + one more
generation (resume), each in a forked child (isolate.py).

    python fuzz/fuzz_stores.py {best,resume} -n INPUTS [--seed S] [--stats FILE] [--crashes DIR]

A small run (examples/runs/main.toml at population 6, children 3, 2 s episodes) is evolved for 3
generations once; each input is a copy of its store damaged by one seeded change: bytes flipped, a page
overwritten with noise or zeros, the file cut short, one cell of a table edited through SQLite (a
number changed, a text cut or swapped, a NULL), or one row deleted. The reader's result on the copy is
compared with its result on the intact store.

Outcomes: "same" (the result of the intact store: the damage hit what the reader does not use),
"clean" (an error naming the store: one `neubot: error: STORE: ...` line from the CLI, a StoreError,
ValueError or OSError from GA.resume), "unclear:WHAT" (another exception, or an error that does not name
the file), "silent-wrong" (no error, a different result), "crash" and "hang". The counts go to --stats
as JSON (and are printed); exits 1 if any input was unclear, silently wrong, crashed or hung.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import random
import shutil
import sqlite3
import sys
import tempfile
import warnings
from collections import Counter
from dataclasses import replace
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import isolate  # noqa: E402

from neubot.cli import main as cli  # noqa: E402
from neubot.evolution import runfile, runs  # noqa: E402
from neubot.evolution.ga import GA  # noqa: E402

warnings.simplefilter("ignore")
CHILD_TIMEOUT = 120.0
PAGE = 4096
EDITS = ["0", "-1", "1e308", "'x'", "NULL", "'{}'", "'[]'", "X'00'"]


def make_store(folder: Path) -> Path:
    (run,) = runfile.load_runs(HERE.parent / "examples" / "runs" / "main.toml")
    run = replace(run, population=6, children=3, workers=1, task={**run.task, "duration": 2.0, "settle": 0.0})
    runs.evolve(run, folder, generations=3, progress=False, views=False)
    return folder / "ga.sqlite"


def read_best(store: str) -> tuple[str, str]:
    """`neubot best STORE`: ("ok", the best's genes file) or ("error", what the CLI printed)."""
    out = Path(store).parent / "best"
    errors = io.StringIO()
    with contextlib.redirect_stderr(errors), contextlib.redirect_stdout(io.StringIO()):
        code = cli(["best", store, "--out", str(out), "--no-views"])
    if code != 0:
        return "error", errors.getvalue()
    return "ok", (out / "best_genes.json").read_text()


def resume_one(store: str) -> tuple[str, str]:
    """GA.resume(STORE) and one more generation: ("ok", the best's fitness and genes, the history)."""
    ga = GA.resume(store, progress=False)
    try:
        ga.run(1)
        best = ga.best
        return "ok", json.dumps([best.fitness, ga.genome.to_json(best.genes), list(ga.history.best)])
    finally:
        if ga.store is not None:
            ga.store.close()


READERS = {"best": read_best, "resume": resume_one}


def damage(path: Path, rng: random.Random) -> str:
    """Change the store at `path` in one seeded way; returns what was done."""
    data = bytearray(path.read_bytes())
    kind = rng.choice(["flip", "page", "cut", "edit", "delete"])
    if kind == "flip":
        n = rng.choice([1, 1, 2, 4, 8])
        for _ in range(n):
            data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
        path.write_bytes(data)
        return f"flip {n} bits"
    if kind == "page":
        page = rng.randrange(len(data) // PAGE)
        fill = bytes(PAGE) if rng.random() < 0.5 else rng.randbytes(PAGE)
        data[page * PAGE : (page + 1) * PAGE] = fill
        path.write_bytes(data)
        return f"page {page} overwritten"
    if kind == "cut":
        size = rng.randrange(len(data))
        path.write_bytes(data[:size])
        return f"cut to {size} bytes"
    db = sqlite3.connect(path)
    try:
        tables = [t for (t,) in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")]
        table = rng.choice(tables)
        rows = [r for (r,) in db.execute(f"SELECT rowid FROM {table}")]
        if not rows:
            return f"{table} is empty: nothing changed"
        row = rng.choice(rows)
        if kind == "delete":
            db.execute(f"DELETE FROM {table} WHERE rowid = ?", (row,))
            db.commit()
            return f"{table} row {row} deleted"
        columns = [c[1] for c in db.execute(f"PRAGMA table_info({table})")]
        column = rng.choice(columns)
        value = db.execute(f"SELECT {column} FROM {table} WHERE rowid = ?", (row,)).fetchone()[0]
        if isinstance(value, (int, float)) and rng.random() < 0.5:
            new = value * rng.choice([2, -1, 0.5]) + rng.choice([0, 1])
        elif isinstance(value, str) and value and rng.random() < 0.6:
            k = rng.randrange(len(value))
            new = value[:k] + rng.choice(["", "9", "-", '"', "}", "e999"]) + value[k + 1 :]
        else:
            db.execute(f"UPDATE {table} SET {column} = {rng.choice(EDITS)} WHERE rowid = ?", (row,))
            db.commit()
            return f"{table}.{column} row {row} set to an odd value"
        db.execute(f"UPDATE {table} SET {column} = ? WHERE rowid = ?", (new, row))
        db.commit()
        return f"{table}.{column} row {row} edited"
    except sqlite3.Error as e:  # the edit itself failed (a constraint): the file is unchanged
        return f"edit refused by SQLite ({e})"
    finally:
        db.close()


def classify(out: isolate.Outcome, reference: str, store: str) -> str:
    if out.kind in ("signal", "hang"):
        return "crash" if out.kind == "signal" else "hang"
    if out.kind == "raised":
        name, message = out.value
        if name in ("StoreError", "ValueError", "OSError", "FileNotFoundError") and store in message:
            return "clean"
        return f"unclear:{name}"
    status, value = out.value
    if status == "error":
        lines = value.strip().splitlines()
        return "clean" if len(lines) == 1 and lines[0].startswith(f"neubot: error: {store}") else "unclear:message"
    return "same" if value == reference else "silent-wrong"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("reader", choices=sorted(READERS))
    parser.add_argument("-n", "--inputs", type=int, default=500)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--stats", type=Path, default=None)
    parser.add_argument("--crashes", type=Path, default=HERE / "crashes")
    args = parser.parse_args(argv)
    reader = READERS[args.reader]
    scratch = Path(tempfile.mkdtemp(prefix=f"neubot-fuzz-store-{args.reader}-"))
    try:
        intact = make_store(scratch / "intact")
        work = scratch / "work"
        work.mkdir()
        copy = work / "ga.sqlite"
        shutil.copyfile(intact, copy)
        reference = isolate.run(reader, str(copy), timeout=CHILD_TIMEOUT)
        assert reference.kind == "returned" and reference.value[0] == "ok", reference
        counts: Counter = Counter()
        examples: dict[str, str] = {}
        for k in range(args.inputs):
            shutil.rmtree(work)
            work.mkdir()
            shutil.copyfile(intact, copy)
            what = damage(copy, random.Random(f"{args.seed}-{k}"))
            kind = classify(isolate.run(reader, str(copy), timeout=CHILD_TIMEOUT), reference.value[1], str(copy))
            counts[kind] += 1
            if kind not in ("same", "clean") and kind not in examples:
                examples[kind] = f"input {k}: {what}"
                args.crashes.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(copy, args.crashes / f"store-{args.reader}-{k}.sqlite")
        report = {
            "reader": f"store-{args.reader}",
            "inputs": args.inputs,
            "counts": dict(sorted(counts.items())),
            "examples": examples,
        }
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    stats = args.stats or Path(tempfile.gettempdir()) / f"neubot-fuzz-store-{args.reader}.json"
    stats.parent.mkdir(parents=True, exist_ok=True)
    stats.write_text(json.dumps(report, indent=1))
    print(json.dumps(report), flush=True)
    bad = sum(n for kind, n in counts.items() if kind not in ("same", "clean"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
