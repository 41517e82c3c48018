"""The command line: the README's main job (`neubot evolve`) and the demo, with small budgets."""

import json
import sqlite3
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import neubot as nb
from neubot import cli
from neubot.evolution import runs


def run(*args, cwd=None):
    out = subprocess.run(
        [sys.executable, "-m", "neubot.cli", *args], capture_output=True, text=True, timeout=300, cwd=cwd
    )
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_demo_runs():
    out = run("demo", "--duration", "3")
    assert "net 3-D (centre of mass, the whole episode)" in out and "status            ok" in out


RUNS = Path(__file__).resolve().parent.parent / "examples" / "runs"
ONE_GENERATION = ["--generations", "1", "--population", "4", "--children", "2", "--workers", "1", "--no-views"]


def blob_test(db, table) -> str:
    """SQL that is true for a row with a BLOB, or a text that starts with the pickle header, in any column."""
    columns = [r[1] for r in db.execute(f"PRAGMA table_info({table})")]
    return " OR ".join(f"typeof({c}) = 'blob' OR substr(CAST({c} AS TEXT), 1, 1) = char(128)" for c in columns)


def generations(store) -> list[int]:
    with sqlite3.connect(store) as db:
        return [g for (g,) in db.execute("SELECT generation FROM generations ORDER BY generation")]


@pytest.mark.slow
def test_evolve_writes_what_it_found(tmp_path):
    """A predefined robot's run file (ch. 10): the snake with coupled oscillators."""
    args = ["evolve", str(RUNS / "snake_cpg.toml"), "--population", "4", "--children", "2", "--seed", "3"]
    out = run(*args, "--generations", "1", "--workers", "1", "--no-views", "--out", str(tmp_path))
    folder = tmp_path / "seed3"
    assert "snake-cpg seed 3: generation 1, best fitness" in out and f"-> {folder}" in out
    meta = json.loads((folder / "best_genes.json").read_text())
    robot = nb.Robot.load(folder / "best_robot.json")
    traj = nb.Trajectory.load(folder / "best_trajectory.npz")
    assert len(meta["genes"]) == 2 + 9 * 5 and isinstance(robot.controller, nb.CpgController)
    assert traj.robot == robot
    # best_genes.json says what the run's evaluation of the best saw, as the store does
    with sqlite3.connect(folder / "ga.sqlite") as db:
        status, speed = db.execute("SELECT status, speed FROM individuals WHERE id = ?", (meta["id"],)).fetchone()
    assert meta["status"] == status and (meta["speed_m_per_min"] == speed or speed is None)
    history = (folder / "history.csv").read_text().splitlines()
    assert history[0] == "generation,best,mean" and len(history) == 3
    # the same command with more generations continues the stored run
    out = run(*args, "--generations", "2", "--workers", "1", "--no-views", "--out", str(tmp_path))
    assert "snake-cpg seed 3: generation 2" in out and "; 1 generation in " in out
    assert len((folder / "history.csv").read_text().splitlines()) == 4
    assert nb.GA.resume(folder / "ga.sqlite", progress=False, read_only=True).generation == 2


KINDS = {  # run file: (kind, the header's run and genome, its selection and fitness, files beside the store)
    "main.toml": (
        "tree",
        "main-job, seed 1: genome tree (controller cpg, init_modules 5, max_modules 15, max_range 4)",
        "roulette selection, fitness 1",
        "best_genes.json, best_robot.json, best_robot.txt, best_trajectory.npz, history.csv",
    ),
    "snake_cpg.toml": (
        "cpg",
        "snake-cpg, seed 1: genome cpg (structure snake)",
        "tournament selection, fitness 1",
        "best_genes.json, best_robot.json, best_robot.txt, best_trajectory.npz, history.csv",
    ),
    "sine_snake.toml": (
        "sine",
        "sine-snake, seed 1: genome sine (structure snake, amplitude_max 5.0)",
        "tournament selection, fitness 1",
        "best_genes.json, best_robot.json, best_robot.txt, best_trajectory.npz, history.csv",
    ),
    "oscillator.toml": (
        "oscillator",
        "oscillator, seed 1: genome oscillator",
        "tournament selection, fitness neubot.brains.oscillators:fitness",
        "best_genes.json, history.csv",
    ),
}


@pytest.mark.parametrize("name", KINDS)
def test_evolve_runs_one_generation_of_each_kind_of_run_file(tmp_path, capsys, name):
    kind, genome, selection, files = KINDS[name]
    assert tomllib.loads((RUNS / name).read_text())["genome"]["kind"] == kind
    args = ["evolve", str(RUNS / name), *ONE_GENERATION, "--out", str(tmp_path)]
    if kind == "oscillator":  # a process pool: forked from a fresh process, not from pytest and its threads
        out = run(*args)
    else:
        assert cli.main(args) == 0
        out = capsys.readouterr().out
    (header, summary, *rest) = out.splitlines()
    executor = "processes" if kind == "oscillator" else "threads"
    folder = tmp_path / "seed1"
    assert header == f"neubot evolve: {genome}, N 4, C 2, 1 generation in all, {selection}, 1 {executor} -> {folder}"
    assert summary.startswith(f"{genome.split(',')[0]} seed 1: generation 1, best fitness ")
    assert summary.endswith(" s/generation)") and "; 1 generation in " in summary
    assert rest[-2] == f"wrote {folder}: ga.sqlite (every individual), {files}"
    assert (
        rest[-1]
        == f"next: `neubot runs {tmp_path}` tabulates the runs; the same command with --generations N continues"
    )
    assert generations(folder / "ga.sqlite") == [0, 1]
    with sqlite3.connect(folder / "ga.sqlite") as db:  # no pickle: the setup is JSON, the run file's run in it
        setup = {k: json.loads(v) for k, v in db.execute("SELECT key, value FROM setup")}
        for table in ("setup", "generations", "individuals"):
            assert not db.execute(f"SELECT * FROM {table} WHERE {blob_test(db, table)}").fetchall(), table
    assert setup["run_config"]["genome"]["kind"] == kind and setup["run_config"]["population"] == 4
    for file in files.split(", "):
        assert (folder / file).stat().st_size > 0, file
    ga = nb.GA.resume(folder / "ga.sqlite", progress=False, read_only=True)
    assert ga.generation == 1 and ga.evaluations == 4 + 2 and len(ga.population) == 4
    assert ga.genome.to_config()["kind"] == {"oscillator": "real"}.get(kind, kind)
    assert f"best fitness {ga.best.fitness:.3f}" in summary
    if kind == "oscillator":
        assert ga.task is None and isinstance(ga.best.phenotype, nb.LeakyNetwork)
    else:
        assert ga.task.settle == (5.0 if kind == "tree" else 0.0) and ga.task.duration == 30.0
        assert rest[0] == "status            ok" and rest[3].startswith("speed (m/min)     ")
        window = "the whole episode" if kind != "tree" else "from t = 5"
        assert window in rest[2] and window in rest[3], rest[2:4]  # the part the task scored
        assert f"{ga.best.robot.n_modules} modules" in summary


def test_bare_evolve_prints_its_usage_and_exits():
    done = subprocess.run([sys.executable, "-m", "neubot.cli", "evolve"], capture_output=True, text=True, timeout=5)
    assert done.returncode == 2 and done.stderr == ""
    assert done.stdout.startswith("usage: neubot evolve [-h] [--generations GENERATIONS]")
    assert "[--evaluations EVALUATIONS] [--seed SEED]" in done.stdout
    assert "run_file" in done.stdout and "--no-views" in done.stdout


def test_any_seed_of_a_run_file_is_accepted(tmp_path, capsys):
    """--seed 101 with set1.toml (seeds 1-8): the run of seed 101 with the first seed's options (INM 5)."""
    args = ["evolve", str(RUNS / "set1.toml"), "--generations", "0", "--population", "2", "--children", "1"]
    for seed, inm in ((101, 5), (4, 3)):  # a listed seed keeps its own options (the fourth run: INM 3)
        assert cli.main([*args, "--seed", str(seed), "--workers", "1", "--no-views", "--out", str(tmp_path)]) == 0
        out = capsys.readouterr().out
        assert out.splitlines()[0] == (
            f"neubot evolve: set1, seed {seed}: genome tree (controller cpg, init_modules {inm}, max_modules 15, "
            f"max_range 4), N 2, C 1, 0 generations in all, roulette selection, fitness 1, 1 threads -> "
            f"{tmp_path}/seed{seed}"
        )
        assert f"set1 seed {seed}: generation 0, best fitness" in out
        ga, stored = runs.load_result(tmp_path / f"seed{seed}")
        assert stored.seed == seed and ga.genome.init_modules == inm and generations(ga.store.path) == [0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["seed101", "seed4"]


def test_bad_file_is_an_error_message_not_a_traceback(tmp_path):
    bad = tmp_path / "robot.json"
    bad.write_text("{")
    out = subprocess.run(
        [sys.executable, "-m", "neubot.cli", "simulate", str(bad)], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 2 and "robot.json:1: invalid JSON" in out.stderr and "Traceback" not in out.stderr


def small_run_file(tmp_path, genome=(), top=()):
    lines = [
        'name = "tiny"',
        "generations = 2",
        "seeds = [4, 5]",
        *top,
        "[genome]",
        'kind = "tree"',
        "init_modules = [3, 4]",
        "max_modules = 6",
        *genome,
        "[task]",
        "duration = 3.0",
        "settle = 1.0",
        "[ga]",
        "population = 6",
        "children = 3",
        "workers = 2",
    ]
    path = tmp_path / "tiny.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


@pytest.mark.slow
def test_evolve_a_run_file_then_resume_best_and_runs(tmp_path):
    cfg = small_run_file(tmp_path)
    out = run("evolve", str(cfg), "--out", str(tmp_path / "set"), "--no-views")
    assert "tiny seed 4: generation 2" in out and "tiny seed 5: generation 2" in out
    for seed, inm in ((4, 3), (5, 4)):
        folder = tmp_path / "set" / f"seed{seed}"
        ga = nb.GA.resume(folder / "ga.sqlite", progress=False, read_only=True)
        assert ga.generation == 2 and ga.genome.init_modules == inm
        assert ga.task == nb.Task(duration=3.0, settle=1.0) and ga.selection == "tournament"  # the [ga] default
        robot = nb.Robot.load(folder / "best_robot.json")
        assert robot == ga.best.robot
        assert nb.Robot.load(folder / "best_robot.txt").n_modules == robot.n_modules
        meta = json.loads((folder / "best_genes.json").read_text())
        assert meta["genes"] == ga.best.genes and meta["modules"] == robot.n_modules
    # resume continues one run to more generations; runs lists both
    out = run("resume", str(tmp_path / "set" / "seed4"), "--generations", "3", "--no-views")
    assert "generation 3" in out and "; 1 generation in " in out
    table = run("runs", str(tmp_path / "set"))
    assert table.splitlines()[0].split()[:2] == ["run", "gens"]
    assert "seed4  3" in table and "seed5  2" in table and "H(" in table
    # best writes the views too
    out = run("best", str(tmp_path / "set" / "seed5"), "--out", str(tmp_path / "best"))
    assert (tmp_path / "best" / "best.html").stat().st_size > 10_000
    assert (tmp_path / "best" / "best.gif").read_bytes()[:3] == b"GIF"
    assert "m/min" in out


def refused(cfg, *args, capsys=None):
    """What `neubot evolve CFG ARGS` says on stderr; it exits 2, with no traceback, and runs nothing."""
    if capsys is not None:  # in this process: quicker, and the same code
        assert cli.main(["evolve", str(cfg), *args]) == 2
        out, err = capsys.readouterr()
        assert out == "" and err.startswith("neubot: error: ") and err.count("\n") == 1, err
        return err
    done = subprocess.run(
        [sys.executable, "-m", "neubot.cli", "evolve", str(cfg), *args], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 2 and "Traceback" not in done.stderr and done.stdout == "", done.stderr
    return done.stderr


def test_run_file_errors_name_the_file_and_key(tmp_path, capsys):
    cfg = small_run_file(tmp_path, genome=["bogus = 1"])
    assert "neubot: error: " + f"{cfg}: seed 4: [genome] TreeGenome: unknown option 'bogus'" in refused(cfg)
    cfg.write_text("seeds = [1]\ngenerashuns = 3\n")
    assert (
        f"{cfg}: unknown key 'generashuns'; known: description, evaluations, fitness, ga, generations, genome,"
        in refused(cfg, capsys=capsys)
    )
    cfg.write_text('seeds = [1]\n[genome]\ninit_modules = "five"\n')
    assert f"{cfg}: seed 1: [genome] TreeGenome: init_modules must be an integer in [1, 10000], got 'five'" in refused(
        cfg, capsys=capsys
    )
    # what moved in issue 18: the GA's keys into [ga], the episode's out of [genome], p_mut renamed
    cfg.write_text("seeds = [1]\npopulation = 10\n")
    assert f"{cfg}: unknown key 'population'" in refused(cfg, capsys=capsys)
    for line, message in (
        ("duration = 3.0", "[genome] TreeGenome: unknown option 'duration'"),
        ("p_mut = 0.5", "[genome] TreeGenome: unknown option 'p_mut'"),
    ):
        cfg.write_text(f"seeds = [1]\n[genome]\n{line}\n")
        assert f"{cfg}: seed 1: {message}" in refused(cfg, capsys=capsys)
    cfg.write_text("seeds = [1]\n[task]\nkeep_intact = true\n")
    assert (
        f"{cfg}: [task] 'keep_intact' is not known here; known: broken, duration, max_seconds, sample_every, settle"
        in refused(cfg, capsys=capsys)
    )
    # a run file's [settings] max_modules did nothing before issue 18: it is refused now
    cfg.write_text("seeds = [1]\n[settings]\nmax_modules = 10\n")
    assert f"{cfg}: [settings] 'max_modules' is not known here; known: ballast," in refused(cfg, capsys=capsys)
    # the command line's overrides are checked as the file's values are
    cfg = small_run_file(tmp_path)
    for option, message in (
        ("--population=-1", "[ga] population must be a whole number >= 1, got -1"),
        ("--population=0", "[ga] population must be a whole number >= 1, got 0"),  # 0 is not "the file's"
        ("--children=0", "[ga] children must be a whole number >= 1, got 0"),
        ("--workers=0", "[ga] workers must be a whole number >= 1, got 0"),
    ):
        assert f"{cfg}: seed 4: {message}" in refused(cfg, option, "--out", str(tmp_path / "out"), capsys=capsys)
    assert not (tmp_path / "out").exists()  # nothing ran


def test_every_option_shows_its_default():
    """Where an option has a default, its help shows it; where the run file gives it, the help says so."""
    demo = " ".join(run("demo", "--help").split())
    for default in ("modules of the snake (default: 6)", "(default: 3.0)", "[Hz] (default: 1.0)", "(default: 30.0)"):
        assert default in demo
    text = " ".join(run("evolve", "--help").split())
    assert "(default: None)" not in text and "(default: False)" not in text  # none to show
    for option in ("--generations", "--population", "--children", "--workers", "--executor"):
        assert option in text
    assert text.count("default: the file's") == 6 and "output folder; default: runs/NAME" in text
    assert "--structure" not in text and "--threads" not in text and "--settings" not in text  # gone (issue 18)
