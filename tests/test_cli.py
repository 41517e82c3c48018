"""The command line: the README's main job (`neubot evolve`) and the demo, with small budgets."""

import json
import subprocess
import sys

import neubot as nb


def run(*args, cwd=None):
    out = subprocess.run(
        [sys.executable, "-m", "neubot.cli", *args], capture_output=True, text=True, timeout=300, cwd=cwd
    )
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_demo_runs():
    out = run("demo", "--duration", "3")
    assert "net speed" in out and "status            ok" in out


def test_evolve_writes_what_it_found(tmp_path):
    out = run(
        "evolve",
        "--structure",
        "snake",
        "--generations",
        "1",
        "--population",
        "4",
        "--children",
        "2",
        "--seed",
        "3",
        "--out",
        str(tmp_path / "run"),
    )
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
    run(
        "evolve",
        "--structure",
        "snake",
        "--generations",
        "2",
        "--population",
        "4",
        "--children",
        "2",
        "--seed",
        "3",
        "--out",
        str(tmp_path / "run"),
    )
    assert len((tmp_path / "run" / "history.csv").read_text().splitlines()) == 4
    assert nb.GA.resume(tmp_path / "run" / "ga.sqlite", progress=False, read_only=True).generation == 2


def test_bad_file_is_an_error_message_not_a_traceback(tmp_path):
    bad = tmp_path / "robot.json"
    bad.write_text("{")
    out = subprocess.run(
        [sys.executable, "-m", "neubot.cli", "simulate", str(bad)], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 2 and "robot.json:1: invalid JSON" in out.stderr and "Traceback" not in out.stderr


def small_run_file(tmp_path, **extra):
    lines = [
        'name = "tiny"',
        "generations = 2",
        "population = 6",
        "children = 3",
        "seeds = [4, 5]",
        "workers = 2",
        "[genome]",
        "init_modules = [3, 4]",
        "max_modules = 6",
        "duration = 3.0",
        "settle = 1.0",
    ] + [f"{k} = {v}" for k, v in extra.items()]
    path = tmp_path / "tiny.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_evolve_a_run_file_then_resume_best_and_runs(tmp_path):
    cfg = small_run_file(tmp_path)
    out = run("evolve", str(cfg), "--out", str(tmp_path / "set"), "--no-views")
    assert "tiny seed 4: generation 2" in out and "tiny seed 5: generation 2" in out
    for seed, inm in ((4, 3), (5, 4)):
        folder = tmp_path / "set" / f"seed{seed}"
        ga = nb.GA.resume(folder / "ga.sqlite", progress=False, read_only=True)
        assert ga.generation == 2 and ga.genome.init_modules == inm
        robot = nb.Robot.load(folder / "best_robot.json")
        assert robot == ga.best.robot
        assert nb.Robot.load(folder / "best_robot.txt").n_modules == robot.n_modules
        meta = json.loads((folder / "best_genes.json").read_text())
        assert meta["genes"] == ga.best.genes and meta["modules"] == robot.n_modules
    # resume continues one run to more generations; runs lists both
    out = run("resume", str(tmp_path / "set" / "seed4"), "--generations", "3", "--no-views")
    assert "generation 3" in out and "1 generations in" in out
    table = run("runs", str(tmp_path / "set"))
    assert table.splitlines()[0].split()[:2] == ["run", "gens"]
    assert "seed4  3" in table and "seed5  2" in table and "H(" in table
    # best writes the views too
    out = run("best", str(tmp_path / "set" / "seed5"), "--out", str(tmp_path / "best"))
    assert (tmp_path / "best" / "best.html").stat().st_size > 10_000
    assert (tmp_path / "best" / "best.gif").read_bytes()[:3] == b"GIF"
    assert "m/min" in out


def test_run_file_errors_name_the_file_and_key(tmp_path):
    cfg = small_run_file(tmp_path, bogus=1)
    out = subprocess.run(
        [sys.executable, "-m", "neubot.cli", "evolve", str(cfg)], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 2 and "Traceback" not in out.stderr
    assert "tiny.toml: [genome] 'bogus' is not a TreeGenome option; known: build," in out.stderr
    cfg.write_text("seeds = [1]\ngenerashuns = 3\n")
    out = subprocess.run(
        [sys.executable, "-m", "neubot.cli", "evolve", str(cfg)], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 2 and "tiny.toml: unknown key(s) ['generashuns']" in out.stderr
    cfg.write_text('seeds = [1]\n[genome]\ninit_modules = "five"\n')
    out = subprocess.run(
        [sys.executable, "-m", "neubot.cli", "evolve", str(cfg)], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 2 and "tiny.toml: seed 1: TreeGenome: init_modules must be an integer" in out.stderr


def test_every_option_shows_its_default():
    text = " ".join(run("evolve", "--help").split())
    assert "(default: None)" in text and "(default: snake)" in text and "(default: 100)" in text
