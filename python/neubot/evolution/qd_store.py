"""A MAP-Elites run kept in a run store (neubot.evolution.store), so that it survives kill -9 and can be
read by `neubot runs`, `neubot best` and sqlite3 as a GA run is.

It is a RunStore in the same format: the `individuals` table holds every evaluation (genes, fitness,
status, speeds, parents, operators; `generation` is the batch), and each batch is one row of
`generations`, written in one transaction with its individuals, under its checksum:
  rng          the numpy generator's state after the batch
  best, mean   the best and mean objective of the archive's elites after it
  population   JSON {"ids": [], "fitness": [], "descriptors": [[...] per evaluation, in id order, null for
               NaN], "fates": [...], "stats": {...}}: each evaluation's fate is "new" (it filled an empty
               cell), "improved" (it replaced the cell's elite), "rejected" (its cell holds a better one),
               "forbidden" (a forbid rule kept it out) or "failed" (its episode failed, or a descriptor or
               the objective was not finite); stats: MapElites.stats() after the batch (evaluations,
               elites, coverage, qd_score, best_fitness, mean_fitness, best_id, best_speed, forbidden,
               failed).
The archive itself is not stored: MapElites.resume rebuilds it by adding the stored evaluations again,
batch by batch, and checks that each gets the fate it was stored with.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping

from neubot.evolution.store import _COLUMNS, RunStore, StoreError, _individual


def _plain(values) -> list:
    return [None if v is None or math.isnan(v) else float(v) for v in values]


class MapElitesStore(RunStore):
    """MapElitesStore(path, writer=True): a run store holding a MAP-Elites run (see the module's docs)."""

    def save_batch(
        self, batch: int, stats: dict, rng_state: Mapping, individuals, descriptors: list, fates: list
    ) -> None:
        """One transaction: batch `batch`'s evaluations (Individual, genes as JSON), their descriptors
        and fates, the archive's statistics after it and the generator's state."""
        extra = {"descriptors": [_plain(d) for d in descriptors], "fates": list(fates), "stats": stats}
        best, mean = (math.nan if stats[k] is None else stats[k] for k in ("best_fitness", "mean_fitness"))
        self.save_generation(batch, best, mean, rng_state, [], individuals, extra=extra)

    def evaluated(self, genes_from_json):
        """Every evaluation in id order, as the fields of an Individual (fitness -inf where the column
        holds NULL: a failed episode, or NaN)."""
        for row in self._open().execute(f"SELECT {_COLUMNS} FROM individuals ORDER BY id"):
            yield _individual(row, -math.inf if row[3] is None else row[3], genes_from_json)

    def summary(self) -> tuple[dict, dict | None]:
        """The statistics after the last batch, and the record of the best elite then (None: none yet)."""
        row = self._open().execute("SELECT population FROM generations ORDER BY generation DESC LIMIT 1").fetchone()
        if row is None:
            return {}, None
        stats = json.loads(row[0])["stats"]
        best = self._rows("WHERE id = ?", (stats["best_id"],)) if stats["best_id"] is not None else []
        return stats, best[0] if best else None

    def batches(self) -> list[dict]:
        """Every stored batch in order: {"batch", "rng", "descriptors", "fates", "stats"} (descriptors as
        floats, NaN for null)."""
        out = []
        for batch, rng, blob in self._open().execute(
            "SELECT generation, rng, population FROM generations ORDER BY generation"
        ):
            try:
                saved = json.loads(blob)
                descriptors = [tuple(math.nan if v is None else v for v in d) for d in saved["descriptors"]]
                out.append(
                    {
                        "batch": batch,
                        "rng": json.loads(rng),
                        "descriptors": descriptors,
                        "fates": saved["fates"],
                        "stats": saved["stats"],
                    }
                )
            except (TypeError, ValueError, KeyError) as e:
                raise StoreError(f"{self.path}: batch {batch} is damaged or not a MAP-Elites batch ({e})") from None
        return out
