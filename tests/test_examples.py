"""Every example runs, at a tiny budget (as Revolve2's tests/examples do): an example that no longer runs
against the package is a defect the suite must see. The real budgets are the examples' defaults."""

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
TINY_GA = ["--generations", "1", "--population", "4", "--children", "2"]

# script -> (arguments, a line its output must hold); {tmp} is the test's folder
RUNS = {
    "evolve_arrow.py": (TINY_GA + ["--threads", "1"], "arrow"),
    "evolve_snake.py": (TINY_GA + ["--threads", "1"], "snake"),
    "evolve_spiral.py": (TINY_GA + ["--threads", "1"], "spiral"),
    "evolve_tetrapod.py": (TINY_GA + ["--threads", "1"], "tetrapod"),
    "evolve_predefined.py": (["snake", "--controller", "sine", *TINY_GA, "--threads", "1"], "the best's evaluation: "),
    "evolve_oscillator.py": (TINY_GA + ["--out", "{tmp}/osc.json"], "generations"),
    "nonlinear_oscillator_ga.py": (["--generations", "1"], "1 generations"),
    "sine_vs_cpg.py": (TINY_GA, "sine"),
    "sine_snake.py": ([], "27 episodes"),
    "thesis_oscillator.py": ([], "Table 9.3"),
    "make_pictures.py": (["{tmp}/pictures"], "done in"),
    "reconfiguration.py": ([], "into a 6-module snake"),
    "phototaxis.py": (
        TINY_GA + ["--duration", "2", "--tests", "2", "--threads", "1", "--gait-generations", "1"],
        "reached",
    ),
    "obstacle_course.py": (TINY_GA + ["--duration", "2", "--tests", "2", "--threads", "1"], "success"),
    "follow_light.py": (TINY_GA + ["--duration", "2", "--threads", "1", "--out", "{tmp}/follow"], "mean"),
}


def test_every_example_is_listed_here():
    scripts = {p.name for p in EXAMPLES.glob("*.py")}
    assert scripts == set(RUNS) | {"coevolution_pictures.py"}  # that one runs on a stored run, below


def run(script, args, cwd):
    args = [a.replace("{tmp}", str(cwd)) for a in args]
    done = subprocess.run(
        [sys.executable, str(EXAMPLES / script), *args], cwd=cwd, capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, f"{script} failed:\n{done.stdout[-2000:]}\n{done.stderr[-3000:]}"
    return done.stdout


@pytest.mark.slow
@pytest.mark.parametrize("script", sorted(RUNS))
def test_example_runs_at_a_tiny_budget(script, tmp_path):
    args, expected = RUNS[script]
    assert expected in run(script, args, tmp_path)


@pytest.mark.slow
def test_coevolution_pictures_of_a_tiny_run(tmp_path):
    from neubot import cli

    config = tmp_path / "tiny.toml"
    config.write_text(
        'name = "tiny"\nseeds = [1]\ngenerations = 1\n'
        '[genome]\nkind = "tree"\ninit_modules = 3\n'
        "[task]\nduration = 2.0\nsettle = 0.5\n"
        "[ga]\npopulation = 4\nchildren = 2\nworkers = 1\n"
    )
    assert cli.main(["evolve", str(config), "--out", str(tmp_path / "runs"), "--no-views"]) == 0
    out = run("coevolution_pictures.py", [str(tmp_path / "runs"), "--out", str(tmp_path / "png")], tmp_path)
    assert sorted(p.name for p in (tmp_path / "png").glob("*.png")), out


def test_every_run_file_loads_and_builds_its_runs():
    """The run files are part of the repo (a stray .gitignore pattern once kept them out of it)."""
    from neubot.evolution import runfile

    files = sorted((EXAMPLES / "runs").glob("*.toml"))
    assert {f.stem for f in files} >= {"main", "set1", "set2", "set3", "set4", "rotation", "mixed"}
    # issue 18: the predefined-robot (ch. 8, 10) and oscillator (ch. 9) experiments are run files too
    assert {f.stem for f in files} >= {
        "snake_cpg",
        "tetrapod_cpg",
        "arrow_cpg",
        "spiral_cpg",
        "sine_snake",
        "oscillator",
    }
    kinds = set()
    for f in files:
        runs = runfile.load_runs(f)
        assert runs, f
        for run in runs:  # every run of every file builds its genome, task and fitness
            genome = run.make_genome()
            assert (run.make_task(genome) is None) == (run.kind == "oscillator"), f
            assert callable(run.fitness_function()), f
            kinds.add(run.kind)
    assert kinds == set(runfile.KINDS)


@pytest.mark.slow
def test_the_main_job_runs_one_generation(tmp_path):
    from neubot import cli

    main = EXAMPLES / "runs" / "main.toml"
    out = tmp_path / "main-job"
    assert cli.main(["evolve", str(main), "--generations", "1", "--out", str(out), "--no-views"]) == 0
    assert (out / "seed1" / "best_robot.json").exists()
