"""A GA run kept in one SQLite file, so that a long evolution survives a crash and can be continued
(the thesis restarted its week-long GA runs "retrieving the same population, seed, etc.", 11.3), and can
be studied afterwards with sqlite3 or pandas.

After every generation one transaction writes the population, the fitness history, the random
generator's state and every individual evaluated in that generation: a crash loses at most the generation
being computed, and a resumed run continues bit for bit as if it had never stopped. Everything is plain
data: the genome's options, the task and the fitness function (by its importable name) are JSON, and no
pickle is read, so a store from anyone can be opened.

Tables:
  setup        key -> JSON value (genome config, task, fitness reference, GA parameters, the run file's
               description of the run)
  generations  generation, best, mean, rng (JSON), population (JSON ids and fitnesses, best first)
  individuals  one row per evaluation: id, generation, genes (JSON), fitness, status, modules, parents
               (JSON list of ids), ops (JSON list of operator names), the speeds of the scored part
               [m/min] (speed: net 3-D, the thesis's; speed_xy: net horizontal; path_speed: path of the
               centre of mass; head_speed: path of module 0; neubot.Trajectory says more), and broken
               (1 when a joint broke, whatever the task's policy)
  learning_trials  only in runs that learn (neubot.Learning): one row per trial of each body's learning
               loop: individual (its id), k (0: the inherited brain, then CMA-ES's samples in order), brain
               (JSON list, as the genome's brain() orders it), fitness, status, the speeds as above, broken,
               and best (1 for the trial whose outcome is the individual's); a generation of C children
               costs C x budget simulations (with Learning.share, one for each body that did not learn),
               all of them here
e.g. pandas.read_sql("SELECT generation, MAX(speed) FROM individuals GROUP BY generation", sqlite3.connect(p)).

What the store promises, and how:
  one writer      a writing RunStore holds an exclusive lock (flock on PATH.lock, which holds its pid)
                  for its whole life: a writer in another process gets an error naming the file and that
                  process; the lock goes with the process, so a killed run leaves none behind. Within one
                  process the newest writer takes the store over and the older one is closed (as when a
                  notebook resumes the run it has just made). Readers need no lock.
  its own files   SQLite's application_id marks a run store: a foreign database, or a file that holds no
                  run, is refused by name.
  intact history  each generation row carries a SHA-256 of itself and of its individuals, checked when
                  the store is opened to continue it (and SQLite's own quick_check of its pages).
  its version     PRAGMA user_version: 2 since the setup is JSON (neubot 0.2); 3 for a store with learning
                  trials (an older neubot, which would continue such a run without learning, refuses it),
                  and only for those, so that other stores stay as they were. Stores of version 1 and
                  0 (neubot 0.1, pickled setup) are migrated when opened (neubot.evolution.store_migration)
                  if they describe their run as plain data (run files), and refused with what to do if not.
"""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import json
import math
import os
import sqlite3
import weakref
from collections.abc import Mapping
from pathlib import Path

from neubot.evolution.learning import Learned, Trial
from neubot.sim.task import Outcome

_WRITERS: dict[str, weakref.ref] = {}  # realpath -> the RunStore of this process that holds its lock
APPLICATION_ID = 0x4E42_5354  # "NBST"
BUSY_TIMEOUT = 60.0  # [s] SQLite waits this long for another connection's lock before it gives up
CHUNK = 10_000  # ids per SELECT ... IN (...): SQLite allows 32,766 variables
SETUP_CHECKSUM = "checksum"  # the setup row that holds a SHA-256 of the others
VERSION = 2  # PRAGMA user_version of the stores this neubot writes: JSON setup and populations
LEARNING_VERSION = 3  # ... and of those that hold a learning_trials table (the newest this neubot reads)

_SCHEMA = """
CREATE TABLE IF NOT EXISTS setup (key TEXT PRIMARY KEY, value TEXT NOT NULL);  -- JSON values
CREATE TABLE IF NOT EXISTS generations (
    generation INTEGER PRIMARY KEY,
    best REAL, mean REAL,
    rng TEXT NOT NULL,          -- numpy bit generator state, JSON
    population TEXT NOT NULL,   -- JSON {"ids": [...], "fitness": [...]}, best first (the rest is in individuals)
    checksum TEXT               -- SHA-256 of this row and of the generation's individuals
);
CREATE TABLE IF NOT EXISTS individuals (
    id INTEGER PRIMARY KEY,
    generation INTEGER NOT NULL,
    genes TEXT NOT NULL,        -- JSON
    fitness REAL,               -- NULL for -inf (failed) and NaN
    status TEXT,
    speed REAL,                 -- net 3-D speed of the centre of mass over the scored part [m/min]
    modules INTEGER,
    parents TEXT NOT NULL,      -- JSON list of ids
    ops TEXT NOT NULL,          -- JSON list of operator names
    speed_xy REAL,              -- net horizontal speed of the centre of mass [m/min]
    path_speed REAL,            -- path length of the centre of mass per minute [m/min]
    head_speed REAL,            -- path length of module 0 per minute [m/min]
    broken INTEGER              -- 1: a joint broke in the evaluation
);
CREATE INDEX IF NOT EXISTS individuals_generation ON individuals (generation);
"""
_LEARNING_SCHEMA = """
CREATE TABLE IF NOT EXISTS learning_trials (
    individual INTEGER NOT NULL,  -- its id in individuals
    k INTEGER NOT NULL,           -- 0: the inherited brain, then CMA-ES's samples in order
    brain TEXT NOT NULL,          -- JSON list of the brain genes (the genome's brain() order)
    fitness REAL,                 -- NULL for -inf (failed) and NaN
    status TEXT,
    speed REAL, speed_xy REAL, path_speed REAL, head_speed REAL,  -- as in individuals [m/min]
    broken INTEGER,
    best INTEGER NOT NULL,        -- 1: the trial whose outcome is the individual's
    PRIMARY KEY (individual, k)
);
"""
_TRIAL_COLUMNS = "individual, k, brain, fitness, status, speed, speed_xy, path_speed, head_speed, broken, best"


_COLUMNS = (
    "id, generation, genes, fitness, status, speed, modules, parents, ops, speed_xy, path_speed, head_speed, broken"
)


def _real(x) -> float | None:
    # + 0.0 turns -0.0 into 0.0, as SQLite stores it: the checksum must see what verify() reads back
    return float(x) + 0.0 if x is not None and math.isfinite(x) else None


def _kept(x: float) -> float | None:
    """x as a REAL column gives it back: NaN as NULL, -0.0 as 0.0 (the checksum must see that)."""
    return None if math.isnan(x) else x + 0.0


def _individual(row, fitness: float, genes_from_json) -> dict:
    """The fields of an Individual from its row in `individuals` (fitness: the exact value kept with the
    population, since the column holds NULL for the non-finite ones)."""
    _, generation, genes, _, status, speed, modules, parents, ops, speed_xy, path_speed, head_speed, broken = row

    def real(x):
        return math.nan if x is None else x

    outcome = Outcome(
        fitness, status, real(speed), modules or 0, real(speed_xy), real(path_speed), real(head_speed), bool(broken)
    )
    return {
        "genes": genes_from_json(genes),
        "fitness": fitness,
        "id": row[0],
        "generation": generation,
        "parents": tuple(json.loads(parents)),
        "ops": tuple(json.loads(ops)),
        "outcome": outcome,
    }


def _checksum(generation, best, mean, rng: str, population: str | bytes, individuals, trials=None) -> str:
    """trials: the learning trials of the generation's individuals, in stores that learn (None otherwise,
    so that the checksums of other stores are as they were)."""
    h = hashlib.sha256()
    h.update(json.dumps([generation, best, mean, rng], default=_foreign).encode())
    h.update(population.encode() if isinstance(population, str) else population)
    h.update(json.dumps([list(r) for r in individuals], default=_foreign).encode())
    if trials is not None:
        h.update(json.dumps([list(r) for r in trials], default=_foreign).encode())
    return h.hexdigest()


def _trial_rows(ind) -> list[tuple]:
    """The learning_trials rows of an Individual's learning loop (none without one)."""
    if ind.learning is None:
        return []
    rows = []
    for k, t in enumerate(ind.learning.trials):
        o = t.outcome
        rows.append(
            (
                ind.id,
                k,
                json.dumps(list(t.brain)),
                _real(o.fitness),
                o.status,
                _real(o.speed),
                _real(o.speed_xy),
                _real(o.path_speed),
                _real(o.head_speed),
                int(o.broken),
                int(k == ind.learning.best),
            )
        )
    return rows


def _foreign(value) -> str:
    """A value no writer stores (a BLOB where a number or text was written): hashed by its type and bytes,
    so that the checksum differs instead of the hashing failing."""
    return f"<{type(value).__name__} {value!r}>"


def _one_line(error) -> str:
    """SQLite's message on one line, at most 300 characters: some quote the schema or list several pages."""
    text = " ".join(str(error).split())
    return text if len(text) <= 300 else text[:297] + "..."


def _lock_file(path: Path) -> Path:
    return path.with_name(path.name + ".lock")


def _take_lock(path: Path) -> int:
    """An exclusive lock on PATH.lock, which then holds our pid; StoreError if another process has it.
    A writer removes the file when it closes (nothing is left beside a finished run): a lock taken on a
    file that was removed meanwhile is no lock, so it is taken again on the file that is there."""
    lock = _lock_file(path)
    while True:
        fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            other = os.pread(fd, 32, 0).decode(errors="replace").strip() or "unknown"
            os.close(fd)
            raise StoreError(
                f"{path}: another process (pid {other}) is writing this run store; wait for it to end, or use "
                "another file"
            ) from None
        try:
            if os.stat(lock).st_ino == os.fstat(fd).st_ino:
                break
        except FileNotFoundError:
            pass
        os.close(fd)
    os.ftruncate(fd, 0)
    os.pwrite(fd, str(os.getpid()).encode(), 0)
    return fd


def setup_checksum(db: sqlite3.Connection) -> str:
    """SHA-256 of the setup rows other than the checksum's own. Read from the table itself, as load_setup
    reads them: through the key's index, a key damaged in the table would hash as it was written."""
    rows = db.execute("SELECT key, value FROM setup NOT INDEXED").fetchall()
    rows = sorted((r for r in rows if r[0] != SETUP_CHECKSUM), key=lambda r: str(r[0]))
    return hashlib.sha256(json.dumps(rows, default=_foreign).encode()).hexdigest()


class StoreError(ValueError):
    """A file that is not a usable run store: foreign, empty, damaged, or held by another writer."""


class RunStore:
    """RunStore(path, writer=True): the run store at `path`, created if need be. A writer holds the
    store's lock; writer=False opens an existing store to read it, even while a run writes it."""

    def __init__(self, path, writer: bool = True):
        self.path = Path(path)
        self.writer = bool(writer)
        self._lock: int | None = None
        self._db: sqlite3.Connection | None = None
        if writer:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            key = os.path.realpath(self.path)
            earlier = _WRITERS.get(key)
            earlier = earlier() if earlier is not None else None
            if earlier is not None and earlier._lock is not None:
                self._lock, earlier._lock = earlier._lock, None  # this process's newest writer takes over
                earlier.close()
            else:  # the lock of the file itself: another path to it (a symlink, ../) finds the same lock
                self._lock = _take_lock(Path(key))
            _WRITERS[key] = weakref.ref(self)
        elif not self.path.exists():
            raise FileNotFoundError(f"{self.path}: no such run store")
        try:
            # Readers connect read-write too, though they never write: after a writer was killed mid-way,
            # SQLite must roll its hot journal back before anyone can read, which a read-only connection
            # cannot do. SQLite's own locks keep a live writer's transaction safe from them.
            # A writer waits up to a minute for readers (sqlite3 CLI, pandas) to finish their transaction.
            # check_same_thread off: the garbage collector may close a store from any thread (its owner uses
            # it from one thread only).
            db = self._db = sqlite3.connect(self.path, timeout=BUSY_TIMEOUT, check_same_thread=False)
            app = db.execute("PRAGMA application_id").fetchone()[0]
            tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
            # A store of neubot 0.1's first format had no application id: it is migrated, or refused, below.
            upgrade = app == 0 and "setup" in tables and tables <= {"setup", "generations", "individuals"}
            if app != APPLICATION_ID and (app != 0 or tables) and not upgrade:
                raise StoreError(f"{self.path}: not a neubot run store (a foreign SQLite database)")
            version = db.execute("PRAGMA user_version").fetchone()[0]
            if version > LEARNING_VERSION:
                raise StoreError(
                    f"{self.path}: a run store of version {version}, newer than this neubot's "
                    f"({LEARNING_VERSION}): "
                    "upgrade neubot (pip install -U neubot) to read it"
                )
            if tables and version < VERSION:
                from neubot.evolution.store_migration import migrate  # it imports this module

                migrate(self.path, db, version)
            if writer:
                with db:
                    db.execute(f"PRAGMA application_id = {APPLICATION_ID}")
                    db.execute(f"PRAGMA user_version = {max(version, VERSION)}")  # a learning store stays 3
                    db.executescript(_SCHEMA)
            elif not tables:
                raise StoreError(f"{self.path}: holds no run (an empty file)")
            self.learns = "learning_trials" in tables  # a run that learns (neubot.Learning)
        except (sqlite3.DatabaseError, UnicodeDecodeError) as e:  # text that is not UTF-8: damage too
            self.close()
            raise StoreError(f"{self.path}: not a readable run store ({_one_line(e)})") from None
        except BaseException:
            self.close()
            raise

    def add_learning(self) -> None:
        """Make this store one of a run that learns: the learning_trials table, store version 3."""
        db = self._writable()
        with self._writing(), db:
            db.execute(f"PRAGMA user_version = {LEARNING_VERSION}")
            db.executescript(_LEARNING_SCHEMA)
        self.learns = True

    def close(self) -> None:
        db, lock = getattr(self, "_db", None), getattr(self, "_lock", None)
        self._db = self._lock = None
        if db is not None:
            db.close()
        if lock is not None:
            with contextlib.suppress(OSError):
                _lock_file(Path(os.path.realpath(self.path))).unlink()  # while it is still held: see _take_lock
            os.close(lock)  # releases the flock

    __del__ = close

    def _open(self) -> sqlite3.Connection:
        if self._db is None:
            raise StoreError(f"{self.path}: this store was closed (another GA of this process took it over)")
        return self._db

    @contextlib.contextmanager
    def _writing(self):
        """SQLite's errors while writing (a full disk, a lock held too long) as StoreError naming the file;
        the transaction is rolled back, so the store keeps its last generation whole."""
        try:
            yield
        except sqlite3.OperationalError as e:
            raise StoreError(f"{self.path}: cannot write the run store ({e}); it keeps its last generation") from e

    def _writable(self) -> sqlite3.Connection:
        if not self.writer:
            raise StoreError(f"{self.path}: opened to read only")
        return self._open()

    def verify(self) -> None:
        """Raise StoreError naming the generation when a stored generation is not what was written."""
        try:
            problems = self._open().execute("PRAGMA quick_check").fetchall()
            if problems != [("ok",)]:
                what = _one_line(str(problems[0][0]).replace("*** in database main ***", ""))
                raise StoreError(f"{self.path}: damaged SQLite file ({what})")
            rows = (
                self._open()
                .execute(
                    "SELECT generation, best, mean, rng, population, checksum FROM generations ORDER BY generation"
                )
                .fetchall()
            )
            for generation, best, mean, rng, population, checksum in rows:
                individuals = (
                    self._open()
                    .execute(f"SELECT {_COLUMNS} FROM individuals WHERE generation = ? ORDER BY id", (generation,))
                    .fetchall()
                )
                trials = None
                if self.learns:
                    trials = (
                        self._open()
                        .execute(
                            f"SELECT {_TRIAL_COLUMNS} FROM learning_trials WHERE individual IN "
                            "(SELECT id FROM individuals WHERE generation = ?) ORDER BY individual, k",
                            (generation,),
                        )
                        .fetchall()
                    )
                if checksum != _checksum(generation, best, mean, rng, population, individuals, trials):
                    raise StoreError(
                        f"{self.path}: generation {generation} does not match its checksum "
                        "(the file was changed after it was written)"
                    )
            self._check_generations([r[0] for r in rows])
            self._check_populations(rows)
            self.load_setup()  # checks the setup's checksum
        except (sqlite3.DatabaseError, UnicodeDecodeError) as e:  # text that is not UTF-8: damage too
            raise StoreError(f"{self.path}: damaged SQLite file ({_one_line(e)})") from None

    def _check_generations(self, generations: list[int]) -> None:
        """Generations 0..N-1, each with its individuals (they commit together, so individuals of a missing
        generation mean that its row was deleted)."""
        if generations != list(range(len(generations))):
            missing = next(k for k, g in enumerate(generations) if g != k)
            raise StoreError(f"{self.path}: generation {missing} is missing")
        orphan = self._scalar(
            "SELECT MIN(generation) FROM individuals WHERE generation NOT IN (SELECT generation FROM generations)"
        )
        if orphan is not None:
            raise StoreError(f"{self.path}: generation {orphan} is missing (its individuals are stored)")
        if self.learns:
            stray = self._scalar(
                "SELECT MIN(individual) FROM learning_trials WHERE individual NOT IN (SELECT id FROM individuals)"
            )
            if stray is not None:
                raise StoreError(f"{self.path}: learning trials of individual {stray}, which is not stored")

    def _scalar(self, sql: str):
        """The one value a query gives."""
        return self._open().execute(sql).fetchone()[0]

    def _check_populations(self, rows) -> None:
        """Every generation's population names individuals that exist, with the fitness they were given
        (two writers that spliced one store make them disagree)."""
        fitness = dict(self._open().execute("SELECT id, fitness FROM individuals"))
        for generation, *_, population, _ in rows:
            saved = json.loads(population)
            for i, f in zip(saved["ids"], saved["fitness"]):
                if i not in fitness or fitness[i] != _real(f):
                    raise StoreError(
                        f"{self.path}: generation {generation}'s population disagrees with individual {i} "
                        "(two runs wrote this store, or it was changed)"
                    )

    def generations(self) -> int:
        """How many generations are stored (0: none, not even the initial population)."""
        return self._open().execute("SELECT COUNT(*) FROM generations").fetchone()[0]

    def holds(self, generation: int) -> bool:
        """Whether `generation` was committed here (False once the store is closed: nothing more commits)."""
        return (
            self._db is not None
            and self._db.execute("SELECT 1 FROM generations WHERE generation = ?", (generation,)).fetchone() is not None
        )

    def evaluations(self) -> int:
        """How many individuals were evaluated (the next id)."""
        last = self._open().execute("SELECT MAX(id) FROM individuals").fetchone()[0]
        return 0 if last is None else last + 1

    def simulations(self) -> int:
        """How many episodes the run's evaluations took: one an individual, or in a store that learns the
        learning trials (one for a body that did not learn: Learning.share)."""
        if not self.learns:
            return self.evaluations()
        return self._open().execute("SELECT COUNT(*) FROM learning_trials").fetchone()[0]

    def save_setup(self, setup: dict) -> None:
        """Keys and plain-data (JSON) values describing the run; with them, a checksum of the whole setup."""
        rows = []
        for k, v in setup.items():
            if k == SETUP_CHECKSUM:
                raise ValueError(f"{SETUP_CHECKSUM!r} is the store's own key")
            try:
                rows.append((k, json.dumps(v)))
            except (TypeError, ValueError) as e:
                raise TypeError(f"{self.path}: the run's {k} is not plain data ({e})") from None
        db = self._writable()
        with self._writing(), db:
            db.executemany("INSERT OR REPLACE INTO setup VALUES (?, ?)", rows)
            db.execute("INSERT OR REPLACE INTO setup VALUES (?, ?)", (SETUP_CHECKSUM, json.dumps(self._setup_sum())))

    def _setup_sum(self) -> str:
        return setup_checksum(self._open())

    def load_setup(self) -> dict:
        setup = {}
        for k, v in self._open().execute("SELECT key, value FROM setup NOT INDEXED"):
            try:
                setup[k] = json.loads(v)
            except (TypeError, ValueError) as e:
                raise StoreError(f"{self.path}: the run's {k} is damaged ({e})") from None
        if setup and setup.pop(SETUP_CHECKSUM, None) != self._setup_sum():
            raise StoreError(f"{self.path}: the run's setup does not match its checksum (the file was changed)")
        if "genome" not in setup:
            raise StoreError(f"{self.path}: holds no run (no GA was started in it)")
        return setup

    def save_generation(
        self, generation: int, best: float, mean: float, rng_state: Mapping, population, individuals=(), extra=None
    ) -> None:
        """One transaction: the generation, its population as (id, fitness) pairs (best first), and the
        individuals (Individual, genes as JSON) it evaluated, with their learning trials in a store that
        learns. extra: more plain data (JSON) kept in the population's column beside "ids" and "fitness",
        under the generation's checksum (a MAP-Elites batch's descriptors and statistics:
        neubot.evolution.qd_store)."""
        rows, trials = [], []
        for ind, genes_json in individuals:
            o = ind.outcome
            rows.append(
                (
                    ind.id,
                    ind.generation,
                    genes_json,
                    _real(ind.fitness),
                    o.status if o else None,
                    _real(o.speed) if o else None,
                    o.modules if o else None,
                    json.dumps(list(ind.parents)),
                    json.dumps(list(ind.ops)),
                    _real(o.speed_xy) if o else None,
                    _real(o.path_speed) if o else None,
                    _real(o.head_speed) if o else None,
                    int(o.broken) if o else None,
                )
            )
            trials += _trial_rows(ind)
        if trials and not self.learns:
            raise StoreError(f"{self.path}: learning trials for a store of a run that does not learn")
        kept_best, kept_mean = _kept(best), _kept(mean)  # as SQLite gives them back
        ids, fitness = zip(*population) if population else ((), ())
        rng, blob = json.dumps(rng_state), json.dumps({"ids": list(ids), "fitness": list(fitness), **(extra or {})})
        checksum = _checksum(
            generation, kept_best, kept_mean, rng, blob, sorted(rows), sorted(trials) if self.learns else None
        )
        db = self._writable()
        with self._writing(), db:
            db.execute(
                "INSERT OR REPLACE INTO generations VALUES (?, ?, ?, ?, ?, ?)",
                (generation, kept_best, kept_mean, rng, blob, checksum),
            )
            db.executemany(f"INSERT OR REPLACE INTO individuals VALUES ({', '.join('?' * 13)})", rows)
            if trials:
                db.executemany(f"INSERT OR REPLACE INTO learning_trials VALUES ({', '.join('?' * 11)})", trials)

    def history(self) -> tuple[list[float], list[float]]:
        rows = self._open().execute("SELECT best, mean FROM generations ORDER BY generation").fetchall()
        return [r[0] for r in rows], [r[1] for r in rows]

    def last_generation(self, genes_from_json=json.loads) -> tuple[int, dict, list[dict]]:
        """(generation, random state, population as dicts of Individual fields), the genes read back
        with genes_from_json (the genome's from_json)."""
        row = (
            self._open()
            .execute("SELECT generation, rng, population FROM generations ORDER BY generation DESC LIMIT 1")
            .fetchone()
        )
        if row is None:
            raise ValueError(f"{self.path}: the store holds no generation yet")
        try:
            saved = json.loads(row[2])
        except (TypeError, ValueError) as e:
            raise StoreError(f"{self.path}: generation {row[0]}'s population is damaged ({e})") from None
        if not (isinstance(saved, dict) and len(saved.get("ids", ())) == len(saved.get("fitness", ()))):
            raise StoreError(f"{self.path}: generation {row[0]}'s population is damaged")
        rows: dict[int, tuple] = {}
        for k in range(0, len(saved["ids"]), CHUNK):
            ids = saved["ids"][k : k + CHUNK]
            query = f"SELECT {_COLUMNS} FROM individuals WHERE id IN ({','.join('?' * len(ids))})"
            rows.update((r[0], r) for r in self._open().execute(query, ids))
        missing = [i for i in saved["ids"] if i not in rows]
        if missing:
            raise StoreError(f"{self.path}: generation {row[0]} names individuals {missing[:5]} that are not stored")
        population = [_individual(rows[i], f, genes_from_json) for i, f in zip(saved["ids"], saved["fitness"])]
        return row[0], json.loads(row[1]), population

    def learned(self, ids) -> dict:
        """{id: neubot.evolution.learning.Learned} of the individuals `ids`: their learning loops as stored
        (the trials' brains and what they gave; an outcome's modules are not kept, 0)."""

        def real(x):
            return math.nan if x is None else x

        trials: dict[int, list] = {}
        best: dict[int, int] = {}
        ids = list(ids)
        for c in range(0, len(ids), CHUNK):
            chunk = ids[c : c + CHUNK]
            query = (
                f"SELECT {_TRIAL_COLUMNS} FROM learning_trials WHERE individual IN ({','.join('?' * len(chunk))}) "
                "ORDER BY individual, k"
            )
            for (
                i,
                k,
                brain,
                fitness,
                status,
                speed,
                speed_xy,
                path_speed,
                head_speed,
                broken,
                chosen,
            ) in self._open().execute(query, chunk):
                outcome = Outcome(
                    -math.inf if fitness is None else fitness,
                    status,
                    real(speed),
                    0,
                    real(speed_xy),
                    real(path_speed),
                    real(head_speed),
                    bool(broken),
                )
                trials.setdefault(i, []).append(Trial(tuple(json.loads(brain)), outcome))
                if chosen:
                    best[i] = k
        missing = [i for i in ids if i not in best]
        if missing:
            raise StoreError(f"{self.path}: individuals {missing[:5]} have no learning trials stored")
        return {i: Learned(tuple(trials[i]), best[i]) for i in ids}

    def trials(self) -> list[dict]:
        """Every learning trial (stores of runs that learn; none otherwise), brains decoded from JSON."""
        if not self.learns:
            return []
        keys = tuple(k.strip() for k in _TRIAL_COLUMNS.split(","))
        out = []
        for row in self._open().execute(f"SELECT {_TRIAL_COLUMNS} FROM learning_trials ORDER BY individual, k"):
            d = dict(zip(keys, row))
            d["brain"] = json.loads(d["brain"])
            out.append(d)
        return out

    def individuals(self, generation: int | None = None) -> list[dict]:
        """The recorded evaluations (of one generation, or all), genes decoded from JSON."""
        if generation is None:
            return self._rows("ORDER BY id")
        return self._rows("WHERE generation = ? ORDER BY id", (generation,))

    def best_recorded(self) -> dict | None:
        """The fittest individual ever recorded (the first of equals), or None."""
        rows = self._rows("WHERE fitness IS NOT NULL ORDER BY fitness DESC, id LIMIT 1")
        return rows[0] if rows else None

    def _rows(self, where: str, args=()) -> list[dict]:
        keys = tuple(k.strip() for k in _COLUMNS.split(","))
        out = []
        for row in self._open().execute(f"SELECT {_COLUMNS} FROM individuals {where}", args):
            d = dict(zip(keys, row))
            for k in ("genes", "parents", "ops"):
                d[k] = json.loads(d[k])
            out.append(d)
        return out
