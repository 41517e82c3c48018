"""A GA run kept in one SQLite file, so that a long evolution survives a crash and can be continued
(the thesis restarted its week-long GA runs "retrieving the same population, seed, etc.", 11.3).

After every generation one transaction writes the population, the fitness history and the random
generator's state: a crash loses at most the generation being computed, and a resumed run continues
bit for bit as if it had never stopped. The genome and the fitness function are stored pickled: open
only stores you trust, as with any pickle.
"""
from __future__ import annotations

import json
import pickle
import sqlite3
from pathlib import Path

_SCHEMA = """
CREATE TABLE IF NOT EXISTS setup (key TEXT PRIMARY KEY, value BLOB NOT NULL);
CREATE TABLE IF NOT EXISTS generations (
    generation INTEGER PRIMARY KEY,
    best REAL, mean REAL,
    rng TEXT NOT NULL,          -- numpy bit generator state, JSON
    population BLOB NOT NULL    -- pickled [(genes, fitness), ...], best first
);
"""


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

    def save_generation(self, generation: int, best: float, mean: float, rng_state: dict, population) -> None:
        with self._db:
            self._db.execute("INSERT OR REPLACE INTO generations VALUES (?, ?, ?, ?, ?)",
                             (generation, best, mean, json.dumps(rng_state), pickle.dumps(population)))

    def history(self) -> tuple[list[float], list[float]]:
        rows = self._db.execute("SELECT best, mean FROM generations ORDER BY generation").fetchall()
        return [r[0] for r in rows], [r[1] for r in rows]

    def last_generation(self) -> tuple[int, dict, list]:
        row = self._db.execute("SELECT generation, rng, population FROM generations "
                               "ORDER BY generation DESC LIMIT 1").fetchone()
        if row is None:
            raise ValueError(f"{self.path}: the store holds no generation yet")
        return row[0], json.loads(row[1]), pickle.loads(row[2])
