"""Benchmark figures as CSV beside the printed prose: benchmarks/results/<bench>.csv holds the latest run
of a benchmark, one row per figure with its unit, the date and the machine, so that docs quote measured
values (git keeps the earlier runs). Speeds compare only within one file: one run on one machine."""

from __future__ import annotations

import csv
import datetime
import io
import os
import platform
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results"


def machine() -> str:
    """The CPU model and the number of cores, e.g. 'Intel(R) Xeon(R) CPU @ 2.20GHz, 2 cores'."""
    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores"


def write(bench: str, rows: list[tuple[str, float, str]]) -> Path:
    """Write (figure, value, unit) rows as benchmarks/results/<bench>.csv, atomically; returns the path."""
    stamp, where = datetime.date.today().isoformat(), machine()
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["date", "machine", "figure", "value", "unit"])
    for figure, value, unit in rows:
        w.writerow([stamp, where, figure, f"{value:.6g}", unit])
    RESULTS.mkdir(exist_ok=True)
    path = RESULTS / f"{bench}.csv"
    tmp = path.with_suffix(".csv.tmp")
    tmp.write_text(out.getvalue())
    os.replace(tmp, path)
    print(f"figures written to {path}")
    return path
