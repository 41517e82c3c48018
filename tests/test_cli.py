"""The command line: the README's main job (`neubot evolve`) and the demo, with small budgets."""
import json
import subprocess
import sys

import neubot as nb


def run(*args, cwd=None):
    out = subprocess.run([sys.executable, "-m", "neubot.cli", *args], capture_output=True, text=True,
                         timeout=300, cwd=cwd)
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_demo_runs():
    out = run("demo", "--duration", "3")
    assert "net speed" in out and "status            ok" in out


def test_evolve_writes_what_it_found(tmp_path):
    out = run("evolve", "--structure", "snake", "--generations", "1", "--population", "4", "--children", "2",
              "--seed", "3", "--out", str(tmp_path / "run"))
    assert "best fitness" in out and str(tmp_path / "run") in out
    meta = json.loads((tmp_path / "run" / "best_genes.json").read_text())
    robot = nb.Robot.load(tmp_path / "run" / "best_robot.json")
    traj = nb.Trajectory.load(tmp_path / "run" / "best_trajectory.npz")
    assert len(meta["genes"]) == 2 + 9 * 5 and isinstance(robot.controller, nb.CpgController)
    assert traj.robot == robot and traj.status == meta["status"]
    assert abs(traj.speed_m_per_min - meta["speed_m_per_min"]) < 1e-12
    history = (tmp_path / "run" / "history.csv").read_text().splitlines()
    assert history[0] == "generation,best,mean" and len(history) == 3
    # the same command with more generations continues the stored run
    run("evolve", "--structure", "snake", "--generations", "2", "--population", "4", "--children", "2",
        "--seed", "3", "--out", str(tmp_path / "run"))
    assert len((tmp_path / "run" / "history.csv").read_text().splitlines()) == 4
    assert nb.GA.resume(tmp_path / "run" / "ga.sqlite", progress=False).generation == 2


def test_bad_file_is_an_error_message_not_a_traceback(tmp_path):
    bad = tmp_path / "robot.json"
    bad.write_text("{")
    out = subprocess.run([sys.executable, "-m", "neubot.cli", "simulate", str(bad)], capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 2 and "robot.json:1: invalid JSON" in out.stderr and "Traceback" not in out.stderr
