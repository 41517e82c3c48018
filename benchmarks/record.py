"""Benchmark figures as CSV beside the printed prose: benchmarks/results/<bench>.csv holds the latest run
of a benchmark, one row per figure with its unit, the date, the machine and the versions it ran (an
anchor such as MuJoCo moves between releases), so that docs quote measured values (git keeps the earlier
runs). Speeds compare only within one file: one run on one machine."""

from __future__ import annotations

import csv
import datetime
import io
import os
import platform
import subprocess
from importlib.metadata import PackageNotFoundError, version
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


def versions(packages: tuple[str, ...] = ()) -> str:
    """neubot's, ODE's (pkg-config) and `packages`' versions, e.g. 'neubot 0.3.0, ODE 0.16.2, mujoco 3.3.0'."""
    ode = subprocess.run(["pkg-config", "--modversion", "ode"], capture_output=True, text=True).stdout.strip()
    found = [f"neubot {version('neubot')}", f"ODE {ode or '(no pkg-config)'}"]
    for name in packages:
        try:
            found.append(f"{name} {version(name)}")
        except PackageNotFoundError:
            found.append(f"{name} (not installed)")
    return ", ".join(found)


def write(bench: str, rows: list[tuple[str, float, str]], packages: tuple[str, ...] = ()) -> Path:
    """Write (figure, value, unit) rows as benchmarks/results/<bench>.csv, atomically, with the versions
    of neubot, ODE and `packages` (see versions()); returns the path."""
    stamp, where, ran = datetime.date.today().isoformat(), machine(), versions(packages)
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["date", "machine", "versions", "figure", "value", "unit"])
    for figure, value, unit in rows:
        w.writerow([stamp, where, ran, figure, f"{value:.6g}", unit])
    RESULTS.mkdir(exist_ok=True)
    path = RESULTS / f"{bench}.csv"
    tmp = path.with_suffix(".csv.tmp")
    tmp.write_text(out.getvalue())
    os.replace(tmp, path)
    print(f"figures written to {path}")
    return path
