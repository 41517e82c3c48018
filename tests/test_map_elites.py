"""MAP-Elites over the tree genome (issue 22, part 2): descriptors, forbid rules, the same run whatever the
executor, resuming after kill -9, run files, `neubot runs` and `neubot best`, and errors naming the key."""

import csv
import io
import json
import math
import signal
import sqlite3
import subprocess
import sys
import textwrap
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from killing import kill_once_stored

import neubot as nb
from neubot.evolution import descriptors as d
from neubot.evolution.genome.tree import shape
from neubot.evolution.map_elites import MapElites, parse_rule
from neubot.sim.trajectory import Trajectory

pytest.importorskip("ribs")

TASK = nb.Task(settle=0.5, duration=1.5, sample_every=0.5)  # tiny episodes


def tiny(**options):
    defaults = dict(
        genome=nb.TreeGenome(init_modules=3, max_modules=5),
        task=TASK,
        fitness=nb.fitness.generic,
        descriptors=("modules", "straightness"),
        batch=4,
        initial=8,
        seed=7,
        progress=False,
    )
    return MapElites(**{**defaults, **options})


def elites(me):
    return [(e.id, e.fitness, e.descriptors, e.genes) for e in me.elites()]


def store_rows(path):
    with sqlite3.connect(path) as db:
        return db.execute("SELECT * FROM individuals ORDER BY id").fetchall(), db.execute(
            "SELECT * FROM generations ORDER BY generation"
        ).fetchall()


# --- descriptors ------------------------------------------------------------------------------------
def test_body_descriptors_of_hand_built_robots():
    chain = nb.Robot()
    chain.add_module()
    chain.grow(chain.grow(0, 1), 1, actuated=False)  # three modules in a line behind the head
    assert [d.DESCRIPTORS[n].value(chain) for n in ("modules", "actuated", "rotating", "branching")] == [3, 1, 0, 0]
    assert d.symmetry(chain) == 1.0 and d.extent(chain) == pytest.approx(2.0)

    tee = nb.Robot()
    tee.add_module()
    for face in (1, 2, 3):
        tee.grow(0, face)
    assert d.branching(tee) == 1.0 and d.symmetry(tee) == 1.0  # faces 2 and 3 mirror each other
    assert d.extent(tee) == pytest.approx(2.0)  # from +y to -y

    ell = nb.Robot()
    ell.add_module()
    ell.grow(ell.grow(0, 2), 1)  # a limb on the head's +y side only
    assert d.symmetry(ell) == pytest.approx(1 / 3) and d.branching(ell) == 0.0
    spun = ell.with_controller(nb.RotationController(directions=(1, -1)))
    assert d.rotating(spun) == 2.0 and d.actuated(spun) == 2.0 and d.rotating(ell) == 0.0


def trajectory(com, yaw):
    """A hand-made episode of one module: its centre of mass and heading each second."""
    s = len(com)
    com = np.asarray(com, float)
    quat = np.array([[math.cos(a / 2), 0.0, 0.0, math.sin(a / 2)] for a in yaw])[:, None, :]
    zeros = np.zeros((s, 0))
    return Trajectory(
        t=np.arange(s, dtype=float),
        com=com,
        positions=com[:, None, :],
        quaternions=quat,
        joint_angles=zeros,
        setpoints=zeros,
        sensors={},
        neural=zeros,
        thrust=np.zeros((s, 1, 8)),
        polarity=np.ones((s, 1, 12)),
        events=(),
        status="ok",
    )


def test_behaviour_descriptors_of_hand_made_trajectories():
    straight = trajectory([[0, 0, 0], [1, 0, -0.1], [2, 0, -0.2], [3, 0, -0.3]], [0.0, 0.5, 1.0, 1.5])
    assert d.straightness(straight) == pytest.approx(1.0)
    assert d.depth(straight) == pytest.approx(-0.3 / 3 * 60)  # m/min, sinking
    assert d.turning(straight) == pytest.approx(1.5 / 3 * 60)  # rad/min
    # headings 0, 3, -3, 0 rad: the short way from 3 to -3 passes pi, so this is one whole turn
    square = trajectory([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], [0.0, 3.0, -3.0, 0.0])
    assert d.straightness(square) == pytest.approx(1 / 3)
    assert d.turning(square) == pytest.approx(2 * math.pi / 3 * 60) and d.depth(square) == 0.0
    still = trajectory([[0, 0, 0]] * 3, [0.0] * 3)
    assert d.straightness(still) == 0.0
    assert d.describe(("modules", "straightness"), nb.structures.snake(2), []) == (
        2.0,
        pytest.approx(math.nan, nan_ok=True),
    )


# --- forbid -----------------------------------------------------------------------------------------
def test_a_forbidden_form_stays_out_of_the_archive(tmp_path):
    me = tiny(forbid=["modules >= 3"], store=tmp_path / "f.sqlite")
    me.run(16)
    assert me.forbidden > 0 and me.elites()
    assert all(e.descriptors["modules"] < 3 for e in me.elites())
    fates = [f for b in me.store.batches() for f in b["fates"]]
    assert fates.count("forbidden") == me.forbidden and me.stats()["forbidden"] == me.forbidden
    assert parse_rule("modules == 4 and rotating >= 2") == (("modules", "==", 4.0), ("rotating", ">=", 2.0))
    # a rule may name a descriptor that is not an axis: it is measured too
    assert tiny(forbid=["symmetry < 0.5"]).measured == ("modules", "straightness", "symmetry")


@pytest.mark.parametrize(
    "options, message",
    [
        ({"forbid": ["legs > 2"]}, "unknown descriptor 'legs'"),
        ({"forbid": ["modules >> 2"]}, "is not 'descriptor op number'"),
        ({"forbid": "modules > 2"}, "a list of rules"),
        ({"descriptors": ("modules", "wings")}, "unknown descriptor 'wings'"),
        ({"bins": (3,)}, "bins must be one whole number"),
        ({"ranges": ((0, 1), (1, 0))}, "ranges must be one"),
        ({"batch": 0}, "batch must be a whole number >= 1"),
        ({"selection": "roulette"}, "selection must be one of 'uniform', 'curiosity', got 'roulette'"),
        ({"brain_share": 1.5}, r"brain_share must be a number in \[0, 1\], got 1.5"),
        ({"brain_step": 0.0}, r"brain_step must be a number in \(0, 1\], got 0.0"),
    ],
)
def test_bad_options_are_refused_by_name(options, message):
    with pytest.raises(ValueError, match=message):
        tiny(**options)


# --- determinism ------------------------------------------------------------------------------------
def test_two_threads_give_the_serial_run(tmp_path):
    serial = tiny(store=tmp_path / "serial.sqlite")
    serial.run(20)
    with ThreadPoolExecutor(2) as pool:
        threaded = tiny(store=tmp_path / "threads.sqlite", executor=pool)
        threaded.run(20)
    assert serial.evaluations == threaded.evaluations == 20 and len(serial.elites()) >= 2
    assert elites(threaded) == elites(serial) and threaded.curves == serial.curves
    assert store_rows(tmp_path / "threads.sqlite") == store_rows(tmp_path / "serial.sqlite")
    # the curves: one value a batch, coverage and QD-score never fall (elites are only replaced by fitter ones)
    assert len(serial.curves["coverage"]) == serial.generation == 5
    assert np.all(np.diff(serial.curves["coverage"]) >= 0) and np.all(np.diff(serial.curves["qd_score"]) >= 0)
    assert serial.curves["elites"][-1] == len(serial.archive) == len(serial.elites())


def test_resume_rebuilds_the_archive_and_continues_the_run(tmp_path):
    whole = tiny()
    whole.run(24)
    part = tiny(store=tmp_path / "p.sqlite")
    part.run(12)
    part.store.close()
    resumed = MapElites.resume(tmp_path / "p.sqlite", progress=False)
    assert elites(resumed) == elites(part) and resumed.curves == part.curves
    resumed.run(12)
    assert elites(resumed) == elites(whole) and resumed.curves == whole.curves
    assert resumed.rng.bit_generator.state == whole.rng.bit_generator.state


def test_curiosity_scores_follow_the_fates_and_resume(tmp_path):
    whole = tiny(selection="curiosity", initial=4)
    whole.run(40)
    # Rebuilt by hand from the stored fates: +1 for a child that entered the archive, -0.5 otherwise.
    part = tiny(selection="curiosity", initial=4, store=tmp_path / "c.sqlite")
    part.run(40)
    with sqlite3.connect(tmp_path / "c.sqlite") as db:
        rows = db.execute("SELECT parents FROM individuals ORDER BY id").fetchall()
    fates = [f for batch in part.store.batches() for f in batch["fates"]]
    assert len(fates) == len(rows) == 40
    expected: dict = {}
    for (parents,), fate in zip(rows, fates):
        for p in set(json.loads(parents)):
            expected[p] = expected.get(p, 0.0) + (1.0 if fate in ("new", "improved") else -0.5)
    held = {e.id for e in part.elites()}
    assert part.curiosity == {i: c for i, c in expected.items() if i in held} and part.curiosity
    assert any(c > 0 for c in part.curiosity.values()) and any(c < 0 for c in part.curiosity.values())
    assert elites(part) == elites(whole)
    # resumed halfway, the scores and the run go on as if it had not stopped; and the draw is not uniform's
    half = tiny(selection="curiosity", initial=4, store=tmp_path / "h.sqlite")
    half.run(20)
    half.store.close()
    resumed = MapElites.resume(tmp_path / "h.sqlite", progress=False)
    resumed.run(20)
    assert resumed.curiosity == whole.curiosity and elites(resumed) == elites(whole)
    uniform = tiny(initial=4)
    uniform.run(40)
    assert elites(uniform) != elites(whole)


def test_a_changed_store_is_refused(tmp_path):
    me = tiny(store=tmp_path / "c.sqlite")
    me.run(8)
    me.store.close()
    with sqlite3.connect(tmp_path / "c.sqlite") as db:
        db.execute("UPDATE individuals SET fitness = fitness + 1 WHERE id = 3")
    with pytest.raises(ValueError, match="does not match its checksum"):
        MapElites.resume(tmp_path / "c.sqlite", progress=False)


RUNNER = textwrap.dedent("""
    import sys
    import neubot as nb
    from neubot.evolution.map_elites import MapElites
    store, total = sys.argv[1], int(sys.argv[2])
    try:
        me = MapElites.resume(store, progress=False)
    except FileNotFoundError:
        task = nb.Task(settle=0.5, duration=1.5, sample_every=0.5)
        me = MapElites(nb.TreeGenome(init_modules=3, max_modules=5), task, nb.fitness.generic,
                       descriptors=("modules", "straightness"), batch=4, initial=8, seed=7, progress=False,
                       store=store)
    print(f"from {me.evaluations} evaluations", flush=True)
    me.run(total - me.evaluations)
    print(f"done at {me.evaluations} evaluations", flush=True)
""")


@pytest.mark.slow
def test_kill_9_then_resume_gives_the_uninterrupted_run(tmp_path):
    script = tmp_path / "runner.py"
    script.write_text(RUNNER)
    store = tmp_path / "killed.sqlite"
    proc = subprocess.Popen([sys.executable, str(script), str(store), "60"], stdout=subprocess.PIPE, text=True)
    kill_once_stored(proc, store, 3)  # once a few batches are stored
    printed, _ = proc.communicate()
    assert proc.returncode == -signal.SIGKILL and printed == "from 0 evaluations\n"  # it ran, and was killed
    stopped_at = MapElites.resume(store, progress=False, read_only=True).evaluations
    assert 12 <= stopped_at < 60
    done = subprocess.run([sys.executable, str(script), str(store), "60"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    assert done.stdout.splitlines() == [f"from {stopped_at} evaluations", "done at 60 evaluations"]
    resumed = MapElites.resume(store, progress=False, read_only=True)
    reference = tiny(store=tmp_path / "reference.sqlite")
    reference.run(60)
    assert elites(resumed) == elites(reference) and resumed.curves == reference.curves
    assert store_rows(store) == store_rows(tmp_path / "reference.sqlite")


# --- run files and the command line ---------------------------------------------------------------------
RUN_FILE = """
name = "tiny_me"
seeds = [1, 2]
evaluations = 8
[genome]
kind = "tree"
init_modules = 3
max_modules = 5
[task]
duration = 1.5
settle = 0.5
[ga]
workers = 1
[map_elites]
descriptors = ["modules", "straightness"]
batch = 4
initial = 4
{extra}
"""


def run_cli(*args, code=0):
    import contextlib
    import io

    from neubot import cli

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        assert cli.main(list(args)) == code, err.getvalue()
    return out.getvalue() + err.getvalue()


def test_a_map_elites_run_file_runs_and_runs_and_best_show_it(tmp_path):
    cfg = tmp_path / "tiny.toml"
    cfg.write_text(RUN_FILE.format(extra='forbid = ["modules == 5"]'))
    out = run_cli("evolve", str(cfg), "--out", str(tmp_path / "set"), "--no-views")
    assert "MAP-Elites over modules, straightness, up to 8 evaluations" in out
    assert "tiny_me seed 1: 8 evaluations" in out and "elites.csv, curves.csv" in out
    me = MapElites.resume(tmp_path / "set" / "seed1" / "ga.sqlite", progress=False, read_only=True)
    assert me.evaluations == 8 and me.options.forbid == ("modules == 5",)
    meta = json.loads((tmp_path / "set" / "seed1" / "best_genes.json").read_text())
    assert meta["id"] == me.best.id and meta["genes"] == me.best.genes
    lines = (tmp_path / "set" / "seed1" / "elites.csv").read_text().splitlines()
    assert lines[0].startswith("rank,id,batch,fitness") and len(lines) == 1 + len(me.elites())
    rows = list(csv.DictReader(io.StringIO("\n".join(lines))))  # a shape holds commas: one field still
    assert [r["shape"] for r in rows] == [shape(e.genes) for e in me.elites()]
    assert all(None not in r for r in rows)  # no row has more fields than the header
    from neubot.evolution import gallery  # this run's shapes may have no comma: one that has stays one field

    assert list(csv.reader(io.StringIO(gallery._csv([["H(2(5),3(4))", 1]])))) == [["H(2(5),3(4))", "1"]]
    table = run_cli("runs", str(tmp_path / "set"))
    head, *rows = table.splitlines()
    assert head.split()[:4] == ["run", "gens", "evals", "coverage"]
    assert rows[0].split()[:3] == ["seed1", "2", "8"] and f"{me.stats()['coverage']:.3f}" in rows[0]
    # more evaluations continue the stored run; a GA option is refused by name
    out = run_cli(
        "evolve", str(cfg), "--out", str(tmp_path / "set"), "--no-views", "--seed", "1", "--evaluations", "12"
    )
    assert "tiny_me seed 1: 12 evaluations" in out
    out = run_cli("evolve", str(cfg), "--out", str(tmp_path / "set"), "--generations", "3", code=2)
    assert "give --evaluations" in out
    out = run_cli("resume", str(tmp_path / "set" / "seed1"), "--no-views", "--evaluations", "16")
    assert "up to 16 evaluations in all" in out and "tiny_me seed 1: 16 evaluations" in out and "1 batch in" in out
    with pytest.raises(ValueError, match="a map_elites run, not a GA's: neubot.MapElites.resume reads it"):
        nb.GA.resume(tmp_path / "set" / "seed1" / "ga.sqlite", read_only=True)
    # best writes the gallery, its top elites linked to their 3D pages
    out = run_cli("best", str(tmp_path / "set" / "seed2"), "--out", str(tmp_path / "best"), "--top", "1")
    page = (tmp_path / "best" / "elites.html").read_text()
    seed2 = MapElites.resume(tmp_path / "set" / "seed2" / "ga.sqlite", progress=False, read_only=True)
    assert page.count('class="card"') == len(seed2.elites()) and "m/min" in out
    (link,) = (tmp_path / "best" / "elites").glob("elite*.html")
    assert f'href="elites/{link.name}"' in page and link.stat().st_size > 10_000


@pytest.mark.parametrize(
    "extra, message",
    [
        ("bins = [3]", r"\[map_elites\] bins must be one whole number"),
        ("colour = 1", r"\[map_elites\] 'colour' is not known here"),
        ('forbid = ["wings > 1"]', r"\[map_elites\] forbid: unknown descriptor 'wings'"),
        ("qd_offset = nan", r"\[map_elites\] qd_offset must be a finite number"),
        ("brain_share = -0.1", r"\[map_elites\] brain_share must be a number in \[0, 1\], got -0.1"),
        ('forbid = ["modules > 2 or rotating > 1"]', r"\[map_elites\] forbid: 'modules > 2 or rotating > 1' is not"),
        ("[learning]\nbudget = 3", r"\[learning\] has no use in a MAP-Elites run"),
        ("bins = [100000, 100000]", r"\[map_elites\] bins \[100000, 100000\] make 10,000,000,000 cells; at most"),
    ],
)
def test_bad_run_files_name_the_key(tmp_path, extra, message):
    from neubot.evolution import runfile

    cfg = tmp_path / "bad.toml"
    cfg.write_text(RUN_FILE.format(extra=extra))
    with pytest.raises(ValueError, match=message):
        runfile.load_runs(cfg)


def test_a_ga_option_in_a_map_elites_run_is_refused(tmp_path):
    from neubot.evolution import runfile

    cfg = tmp_path / "bad.toml"
    cfg.write_text(RUN_FILE.format(extra="").replace("workers = 1", "workers = 1\npopulation = 10"))
    with pytest.raises(ValueError, match=r"\[ga\] 'population' has no use in a MAP-Elites run"):
        runfile.load_runs(cfg)


def test_the_example_run_file_loads():
    from pathlib import Path

    from neubot.evolution import runfile

    runs = runfile.load_runs(Path(__file__).resolve().parents[1] / "examples" / "runs" / "set1_map_elites.toml")
    assert [r.seed for r in runs] == [1, 2, 3, 4] and all(r.evaluations == 20_000 for r in runs)
    assert runs[0].map_elites["descriptors"] == ["modules", "extent", "symmetry", "straightness"]


def test_curves_plot():
    pytest.importorskip("matplotlib")
    from neubot.viz import plots

    me = tiny()
    me.run(8)
    fig = plots.map_elites_curves([me, me.curves], labels=["a", "b"])
    assert len(fig.axes) == 3 and len(fig.axes[0].lines) == 2
    assert list(fig.axes[0].lines[0].get_xdata()) == [4, 8]  # one point a batch, against evaluations


def test_brain_children_keep_their_parent_body_and_move_its_brain_only(tmp_path):
    me = tiny(brain_share=0.5, brain_step=0.1, initial=8, store=tmp_path / "b.sqlite")
    me.run(40)
    by_id = {ind["id"]: ind for ind in me.store.individuals()}
    tuned = [ind for ind in by_id.values() if ind["ops"] == ["brain"]]
    bred = [ind for ind in by_id.values() if ind["id"] >= 8 and ind["ops"] != ["brain"]]
    assert tuned and bred  # a binomial share of each batch, so both kinds
    genome = me.genome
    for child in tuned:
        (parent_id,) = child["parents"]
        parent = by_id[parent_id]["genes"]
        assert shape(child["genes"]) == shape(parent)  # the body is the parent's
        x_child, lower, upper = genome.brain(child["genes"])
        x_parent, _, _ = genome.brain(parent)
        assert np.all((lower <= x_child) & (x_child <= upper)) and not np.array_equal(x_child, x_parent)
        # nothing else than the brain genes moved
        assert genome.with_brain(child["genes"], x_parent) == genome.with_brain(parent, x_parent)
    # the option resumes like the rest, and 0 draws nothing more: the run of before
    me.store.close()
    resumed = MapElites.resume(tmp_path / "b.sqlite", progress=False)
    resumed.run(8)
    whole = tiny(brain_share=0.5, brain_step=0.1, initial=8)
    whole.run(48)
    assert elites(resumed) == elites(whole)
    off, before = tiny(brain_share=0.0, brain_step=0.3), tiny()
    off.run(24)
    before.run(24)
    assert elites(off) == elites(before) and elites(whole) != elites(before)


def test_brain_share_needs_brain_genes():
    class Bodies(nb.TreeGenome):
        brain = nb.evolution.genome.base.Genome.brain

    with pytest.raises(TypeError, match="brain_share needs brain genes to move; Bodies has none"):
        tiny(genome=Bodies(init_modules=3, max_modules=5), brain_share=0.5)
