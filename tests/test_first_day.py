"""Issue 20 (first day, round 2): what the CLI prints says what it measured, and does what a newcomer types."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from neubot.cli import main

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    args = ["evolve", str(ROOT / "examples/runs/main.toml"), "--generations", "1", "--population", "4"]
    assert main([*args, "--children", "2", "--workers", "1", "--no-views", "--out", str(out)]) == 0
    return out / "seed1"


def test_simulating_a_runs_best_robot_from_its_files_gives_the_runs_speed(run_folder, capsys):
    capsys.readouterr()
    assert main(["simulate", str(run_folder / "best_robot.json")]) == 0
    printed = capsys.readouterr().out
    stored = json.loads((run_folder / "best_genes.json").read_text())["speed_m_per_min"]
    assert "5 s of settling, then 30 s scored (the run's" in printed and "joints do not break" in printed
    line = next(x for x in printed.splitlines() if x.startswith("speed (m/min)"))
    assert f"{stored:.2f} net 3-D" in line and "from t = 5.0025 s to 35.0025 s" in line


def test_a_structure_file_without_a_controller_is_said_to_hold_still(run_folder, capsys):
    capsys.readouterr()
    main(["simulate", str(run_folder / "best_robot.txt")])
    err = capsys.readouterr().err
    assert "best_robot.txt has no controller" in err and "joints hold still" in err


@pytest.mark.slow
def test_ctrl_c_of_evolve_prints_one_line_and_no_traceback(tmp_path):
    cmd = [sys.executable, "-m", "neubot.cli", "evolve", str(ROOT / "examples/runs/main.toml"), "--out", str(tmp_path)]
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=os.environ) as p:
        store = tmp_path / "seed1" / "ga.sqlite"
        deadline = time.monotonic() + 120
        while not store.exists() and time.monotonic() < deadline:  # the run has started
            time.sleep(0.2)
        assert store.exists(), "the evolution never started"
        time.sleep(1.0)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
    assert p.returncode == 130
    assert "neubot evolve: main-job, seed 1" in out  # the run had started
    assert "Traceback" not in err
    assert "neubot: stopped. Every finished generation is stored: the same command continues the run." in err


def test_a_finished_run_leaves_nothing_beside_its_store(run_folder):
    assert sorted(p.name for p in run_folder.iterdir() if "sqlite" in p.name) == ["ga.sqlite"]  # no .lock
    from neubot.evolution.store import RunStore

    store = RunStore(run_folder / "ga.sqlite")  # a writer takes the lock again, and leaves none when closed
    assert (run_folder / "ga.sqlite.lock").exists()
    store.close()
    assert not (run_folder / "ga.sqlite.lock").exists()


def test_the_notebook_tools_the_docs_use_are_in_the_environment():
    # issue 20, item 11: `jupyter nbconvert` was missing from the venv the README's commands make
    # (scripts/bootstrap.sh installs the extras test and notebooks).
    jupyter = Path(sys.executable).with_name("jupyter")
    for tool in ("lab", "nbconvert"):
        out = subprocess.run([str(jupyter), tool, "--version"], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0, out.stderr
        assert out.stdout.strip()[0].isdigit(), out.stdout  # it ran and printed its version
