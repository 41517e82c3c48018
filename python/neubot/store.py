"""A GA run kept in one SQLite file, so that a long evolution survives a crash and can be continued
(the thesis restarted its week-long GA runs "retrieving the same population, seed, etc.", 11.3), and can
be studied afterwards with sqlite3 or pandas.

After every generation one transaction writes the population, the fitness history, the random
generator's state and every individual evaluated in that generation: a crash loses at most the generation
being computed, and a resumed run continues bit for bit as if it had never stopped. The genome and the
fitness function are stored pickled: open only stores you trust, as with any pickle.

Tables:
  setup        key -> pickled value (genome, fitness, GA parameters, the experiment's description)
  generations  generation, best, mean, rng (JSON), population (pickled, best first)
  individuals  one row per evaluation: id, generation, genes (JSON), fitness, status, speed [m/min],
               modules, parents (JSON list of ids), ops (JSON list of operator names)
e.g. pandas.read_sql("SELECT generation, MAX(speed) FROM individuals GROUP BY generation", sqlite3.connect(p)).
"""
from __future__ import annotations

import json
import math
import pickle
import sqlite3
from pathlib import Path

_SCHEMA = """
CREATE TABLE IF NOT EXISTS setup (key TEXT PRIMARY KEY, value BLOB NOT NULL);
CREATE TABLE IF NOT EXISTS generations (
    generation INTEGER PRIMARY KEY,
    best REAL, mean REAL,
    rng TEXT NOT NULL,          -- numpy bit generator state, JSON
    population BLOB NOT NULL    -- pickled [{genes, fitness, id, ...}, ...], best first
);
CREATE TABLE IF NOT EXISTS individuals (
    id INTEGER PRIMARY KEY,
    generation INTEGER NOT NULL,
    genes TEXT NOT NULL,        -- JSON
    fitness REAL,               -- NULL for -inf (failed) and NaN
    status TEXT,
    speed REAL,                 -- net speed of the centre of mass over the evaluation [m/min]
    modules INTEGER,
    parents TEXT NOT NULL,      -- JSON list of ids
    ops TEXT NOT NULL           -- JSON list of operator names
);
CREATE INDEX IF NOT EXISTS individuals_generation ON individuals (generation);
"""


def _real(x) -> float | None:
    return float(x) if x is not None and math.isfinite(x) else None


class RunStore:
    def __init__(self, path):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._db = sqlite3.connect(self.path)
        self._db.executescript(_SCHEMA)

    def close(self) -> None:
        self._db.close()

    def generations(self) -> int:
        """How many generations are stored (0: none, not even the initial population)."""
        return self._db.execute("SELECT COUNT(*) FROM generations").fetchone()[0]

    def evaluations(self) -> int:
        """How many individuals were evaluated (the next id)."""
        last = self._db.execute("SELECT MAX(id) FROM individuals").fetchone()[0]
        return 0 if last is None else last + 1

    def save_setup(self, setup: dict) -> None:
        rows = []
        for k, v in setup.items():
            try:
                rows.append((k, pickle.dumps(v)))
            except (pickle.PicklingError, AttributeError, TypeError) as e:
                raise TypeError(f"{self.path}: the run's {k} cannot be stored ({e}); define it at module level "
                                "(not as a lambda or a local function), or run the GA without a store") from None
        with self._db:
            self._db.executemany("INSERT OR REPLACE INTO setup VALUES (?, ?)", rows)

    def load_setup(self) -> dict:
        return {k: pickle.loads(v) for k, v in self._db.execute("SELECT key, value FROM setup")}

    def save_generation(self, generation: int, best: float, mean: float, rng_state: dict, population,
                        individuals=()) -> None:
        """One transaction: the generation and the individuals (Individual, genes as JSON) it evaluated."""
        rows = []
        for ind, genes_json in individuals:
            o = ind.outcome
            rows.append((ind.id, ind.generation, genes_json, _real(ind.fitness), o.status if o else None,
                         _real(o.speed) if o else None, o.modules if o else None, json.dumps(list(ind.parents)),
                         json.dumps(list(ind.ops))))
        with self._db:
            self._db.execute("INSERT OR REPLACE INTO generations VALUES (?, ?, ?, ?, ?)",
                             (generation, best, mean, json.dumps(rng_state), pickle.dumps(population)))
            self._db.executemany("INSERT OR REPLACE INTO individuals VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)", rows)

    def history(self) -> tuple[list[float], list[float]]:
        rows = self._db.execute("SELECT best, mean FROM generations ORDER BY generation").fetchall()
        return [r[0] for r in rows], [r[1] for r in rows]

    def last_generation(self) -> tuple[int, dict, list[dict]]:
        """(generation, random state, population as dicts of Individual fields)."""
        row = self._db.execute("SELECT generation, rng, population FROM generations "
                               "ORDER BY generation DESC LIMIT 1").fetchone()
        if row is None:
            raise ValueError(f"{self.path}: the store holds no generation yet")
        population = pickle.loads(row[2])
        # stores written before individuals were recorded hold (genes, fitness) pairs
        population = [p if isinstance(p, dict) else {"genes": p[0], "fitness": p[1]} for p in population]
        return row[0], json.loads(row[1]), population

    def individuals(self, generation: int | None = None) -> list[dict]:
        """The recorded evaluations (of one generation, or all), genes decoded from JSON."""
        query = "SELECT id, generation, genes, fitness, status, speed, modules, parents, ops FROM individuals"
        args = ()
        if generation is not None:
            query, args = query + " WHERE generation = ?", (generation,)
        keys = ("id", "generation", "genes", "fitness", "status", "speed", "modules", "parents", "ops")
        out = []
        for row in self._db.execute(query + " ORDER BY id", args):
            d = dict(zip(keys, row))
            for k in ("genes", "parents", "ops"):
                d[k] = json.loads(d[k])
            out.append(d)
        return out
