"""A short round of the fuzzers (fuzz/): no input may crash or hang a child, and every error that an input
provokes must be a clean one (ValueError or OSError naming the file). The long run is fuzz/long_run.sh."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

FUZZ = Path(__file__).resolve().parent.parent / "fuzz"
pytestmark = pytest.mark.slow  # 30-50 s per fuzzer


@pytest.mark.parametrize("reader", ["settings", "structure", "json", "obj", "run", "tree"])
def test_reader_fuzzing_finds_no_crash_and_no_unclear_error(reader, tmp_path):
    stats = tmp_path / "stats.json"
    run = subprocess.run(
        [
            sys.executable,
            str(FUZZ / "fuzz_readers.py"),
            reader,
            "-n",
            "400",
            "--stats",
            str(stats),
            "--crashes",
            str(tmp_path / "crashes"),
            "-seed=1",
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert stats.exists(), run.stderr[-2000:]
    report = json.loads(stats.read_text())
    counts = report["counts"]
    assert report["inputs"] == 400
    assert counts.get("crash", 0) == 0 and counts.get("hang", 0) == 0, report
    assert not [k for k in counts if k.startswith("unclear")], report
    assert sum(v for k, v in counts.items() if k.startswith("status:")) > 0, report  # simulate was reached
    assert counts.get("clean", 0) > 0, report  # and so were the checks
    assert run.returncode == 0


def test_api_fuzzing_finds_no_crash(tmp_path):
    stats = tmp_path / "api.json"
    run = subprocess.run(
        [sys.executable, str(FUZZ / "fuzz_api.py"), "-n", "600", "--seed", "7", "--stats", str(stats)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    report = json.loads(stats.read_text())
    assert run.returncode == 0 and not report["examples"], report
    assert report["counts"].get("status:ok", 0) > 0


@pytest.mark.parametrize("reader", ["best", "resume"])
def test_damaged_stores_give_the_intact_result_or_a_clean_error(reader, tmp_path):
    stats = tmp_path / "stats.json"
    run = subprocess.run(
        [sys.executable, str(FUZZ / "fuzz_stores.py"), reader, "-n", "150", "--seed", "3", "--stats", str(stats),
         "--crashes", str(tmp_path / "crashes")],
        capture_output=True,
        text=True,
        timeout=600,
    )  # fmt: skip
    assert stats.exists(), run.stderr[-2000:]
    report = json.loads(stats.read_text())
    assert report["inputs"] == 150 and sum(report["counts"].values()) == 150, report
    assert set(report["counts"]) == {"clean", "same"}, report  # no unclear error, silent wrong, crash or hang
    assert min(report["counts"].values()) > 5, report  # both happened: damage that matters and damage that does not
    assert run.returncode == 0
