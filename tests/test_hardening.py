"""Issue 9's reproducers: each once killed the interpreter or gave silent nonsense. Each runs in a forked
child (fuzz/isolate.py), so that an abort fails the test instead of ending pytest."""

import json
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import isolate
import numpy as np
import pytest

import neubot as nb
from neubot import _core
from neubot.evolution.runfile import load_runs
from neubot.sim.episode_spec import episode_spec

INF, NAN = float("inf"), float("nan")


def snake():
    return nb.structures.snake(6).with_controller(nb.SineController())


def lone(**module):
    r = nb.Robot()
    r.add_module(**module)
    return r


def outcome(fn):
    out = isolate.run(fn, timeout=120)
    assert not out.crashed, f"the child died: {out}"
    return out


def raises_value_error(fn, pattern):
    out = outcome(fn)
    assert out.kind == "raised" and out.value[0] == "ValueError", out
    assert pattern in out.value[1], out.value[1]


REPRODUCERS = {  # each: (code that once crashed or said "ok" for nothing, what the message must say)
    "kp=inf": (lambda: nb.simulate(snake(), settings=nb.Settings(kp=INF), duration=2), "Settings.kp must be in"),
    "kp=1e308": (lambda: nb.Settings(kp=1e308), "Settings.kp must be in [0, 1e+06]"),
    "force*kp": (lambda: nb.Settings(kp=1e6, force=5), "force * kp = 5e+06 must be at most 1e+06"),
    "seabed_z=nan": (lambda: nb.Settings(seabed_z=NAN), "Settings.seabed_z"),
    "rho=1e300": (lambda: nb.Settings(rho=1e300), "Settings.rho"),
    "world_erp=inf": (lambda: nb.Settings(world_erp=INF), "Settings.world_erp must be in [0, 1]"),
    "module_mass=1e300": (lambda: nb.Settings(module_mass=1e300), "Settings.module_mass"),
    "add_module(mass=1e300)": (lambda: lone(mass=1e300), "module 0: mass must be None or in"),
    "side=1e-300": (lambda: lone(side=1e-300), "module 0: side must be in [0.001, 1000] m"),
    "angular_velocity": (
        lambda: nb.simulate(lone(angular_velocity=(1e150,) * 3), duration=2),
        "module 0: angular_velocity must be at most 1000 rad/s",
    ),
    "external_torque": (
        lambda: nb.simulate(lone(external_torque=(1e308, 0, 0)), duration=2),
        "module 0: external_torque must be at most 1e+09 N m",
    ),
    "duration=1e20": (lambda: nb.simulate(snake(), duration=1e20), "at most 1e+08 steps"),
    "duration=1e9": (lambda: nb.simulate(snake(), duration=1e9), "at most 1e+08 steps"),
    "dt=1e-300": (lambda: nb.Settings(dt=1e-300), "Settings.dt must be in [1e-06, 0.1]"),
    "dt=1e-9": (lambda: nb.Settings(dt=1e-9), "Settings.dt must be in [1e-06, 0.1]"),
    "dt=10": (lambda: nb.Settings(dt=10), "Settings.dt must be in [1e-06, 0.1]"),
    "duration<dt": (lambda: nb.simulate(snake(), duration=0.001), "shorter than half a step"),
    "sample_every<dt": (
        lambda: nb.simulate(snake(), duration=2, sample_every=0.001),
        "sample_every must be finite and at least dt",
    ),
    "bounce>1": (lambda: nb.Settings(module_bounce=1.5), "Settings.module_bounce must be in [0, 1]"),
    # integers beyond C's int: the binding's TypeError named no field
    "dense_joints=1e12": (lambda: nb.Settings(dense_joints=10**12), "Settings.dense_joints must be in [0, 1e+09]"),
    "dense_contacts=-1": (lambda: nb.Settings(dense_contacts=-1), "Settings.dense_contacts must be in [0, 1e+09]"),
    "module_contacts=1e12": (
        lambda: nb.Settings(module_contacts=10**12),
        "Settings.module_contacts must be in [0, 1e+06]",
    ),
    "quick_iterations=1e30": (
        lambda: nb.Settings(quick_iterations=10**30),
        "Settings.quick_iterations must be in [1, 100000]",
    ),
    # Table A.4's GA variables: the tree genome's options since issue 18 (type_osc is its controller)
    "type_osc=7": (lambda: nb.TreeGenome(controller=7), "TreeGenome: controller must be one of"),
    "max_modules=-3": (
        lambda: nb.TreeGenome(max_modules=-3),
        "TreeGenome: max_modules must be an integer in [1, 10000]",
    ),
    "shape=1": (lambda: nb.Settings(shape=1), "Settings.shape must be a string"),
    "max_depth=1.5": (lambda: nb.TreeGenome(max_depth=1.5), "TreeGenome: max_depth must be an integer in [0, 200]"),
}


@pytest.mark.parametrize("name", REPRODUCERS)
def test_reproducer_is_a_clean_error(name):
    fn, pattern = REPRODUCERS[name]
    raises_value_error(fn, pattern)


def test_the_lowest_level_checks_too():
    # A spec built by hand, past Settings and Robot, is checked by the C++ World itself.
    spec = episode_spec(nb.structures.snake(3), nb.Settings(), 1.0)
    ps = spec.settings
    ps.kp = INF
    spec.settings = ps
    with pytest.raises(ValueError, match="Settings.kp"):
        _core.run_episode(spec)
    mesh = _core.MeshSpec()
    mesh.vertices, mesh.triangles = [0, 0, 0, 1, 0, 0, 0, 1, 0], [0, 1, 2]
    spec = episode_spec(nb.structures.snake(3), nb.Settings(), 1.0)
    robot = spec.robot
    robot.mesh = mesh
    spec.robot = robot
    with pytest.raises(ValueError, match="mesh: 1 triangle"):
        _core.run_episode(spec)


def test_huge_but_bounded_inputs_end_with_a_status():
    # Within the bounds, physical failure is data: a status, never a crash.
    cases = [
        lone(external_force=(1e9, 0, 0)),
        lone(external_torque=(0, 0, 1e9), mass=1e-6),
        lone(angular_velocity=(1000, 0, 0), mass=1e-6, side=1e-3, position=(0, 0, 5)),
    ]
    for robot in cases:
        out = outcome(lambda robot=robot: nb.simulate(robot, duration=2).status)
        assert out.kind == "returned" and out.value in ("unstable", "nan"), out
    out = outcome(
        lambda: (
            nb.simulate(nb.structures.snake(6).with_controller(nb.SineController(amplitude=1e300)), duration=1).status
        )
    )
    assert out.value == "unstable"


def cube_obj(path, far=None):
    v = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
    if far:
        v[7] = far
    faces = [(1, 3, 4, 2), (5, 6, 8, 7), (1, 2, 6, 5), (3, 7, 8, 4), (1, 5, 7, 3), (2, 4, 8, 6)]
    path.write_text(
        "".join(f"v {x} {y} {z}\n" for x, y, z in v) + "".join(f"f {a} {b} {c} {d}\n" for a, b, c, d in faces)
    )
    return str(path)


def test_meshes_are_validated_when_read(tmp_path):
    one = tmp_path / "one.obj"
    one.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    raises_value_error(
        lambda: nb.simulate(lone(), settings=nb.Settings(shape=str(one)), duration=1),
        "one.obj: 1 triangle(s): a closed collision mesh needs at least 4",
    )
    far = cube_obj(tmp_path / "far.obj", far=(0.5, 0.5, 1e6))
    raises_value_error(
        lambda: nb.simulate(lone(), settings=nb.Settings(shape=far), duration=1),
        "far.obj: a vertex lies outside [-1, 1]",
    )
    open_box = tmp_path / "open.obj"
    cube_obj(open_box)
    open_box.write_text("\n".join(open_box.read_text().splitlines()[:-1]))  # one face less
    raises_value_error(
        lambda: nb.simulate(lone(), settings=nb.Settings(shape=str(open_box)), duration=1), "the mesh is not closed"
    )


def test_mesh_overlap_agrees_with_the_boxes(tmp_path):
    cube = cube_obj(tmp_path / "cube.obj")
    pairs = {"coincident": (0, 0, 0), "half": (0.05, 0, 0), "touching": (0.1, 0, 0), "diagonal": (0.1, 0.1, 0)}
    for shape in ("", cube):
        settings = nb.Settings(shape=shape)
        verdicts = {}
        for name, offset in pairs.items():
            r = lone()
            r.add_module(position=offset)
            verdicts[name] = nb.simulate(r, settings=settings, duration=0.1).status
        assert verdicts == {"coincident": "stacked", "half": "stacked", "touching": "ok", "diagonal": "ok"}, shape
        for robot in (nb.structures.snake(4), nb.structures.tetrapod(), nb.structures.arrow()):
            assert robot.overlaps(settings) == [], shape


def test_mesh_episodes_from_python_threads_match_serial_ones(tmp_path):
    settings = nb.Settings(shape=cube_obj(tmp_path / "cube.obj"))
    robots = [nb.structures.snake(4).with_controller(nb.SineController(amplitude=a)) for a in (1.0, 2.0, 3.0)]
    robots.append(lone(position=(0, 0, -0.9), mass=1.5))  # lands on the seabed: trimesh-plane contacts

    def run(r):
        return nb.simulate(r, settings=settings, duration=2.0)

    serial = [run(r) for r in robots]
    with ThreadPoolExecutor(4) as pool:
        for _ in range(3):
            threaded = list(pool.map(run, robots * 2))
            for a, b in zip(serial * 2, threaded):
                assert a.status == b.status == "ok" and np.array_equal(a.positions, b.positions)
    many = nb.simulate_many(robots, settings=settings, duration=2.0, threads=2)
    assert all(np.array_equal(a.positions, b.positions) for a, b in zip(serial, many))


@pytest.mark.slow
def test_neubot_evolve_with_a_mesh_on_two_threads(tmp_path):
    """`neubot evolve` with a mesh crashed 4 times in 4 (issue 9): its thread pool calls simulate."""
    mesh = cube_obj(tmp_path / "cube.obj")
    run_file = tmp_path / "mesh.toml"
    run_file.write_text(
        'name = "mesh"\ngenerations = 2\nfitness = 1\nseeds = [1]\n'
        '[genome]\nkind = "cpg"\nstructure = "snake"\n[task]\nduration = 10.0\n'
        f"[settings]\nshape = {json.dumps(mesh)}\n"
        '[ga]\npopulation = 6\nchildren = 4\nexecutor = "threads"\nworkers = 2\n'
    )
    for k in (1, 2):  # the same seed twice: the same result, whatever the threads did
        out = tmp_path / f"run{k}"
        done = subprocess.run(
            [sys.executable, "-m", "neubot.cli", "evolve", str(run_file), "--no-views", "--out", str(out)],
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert done.returncode == 0, done.stderr[-3000:]
        assert "neubot evolve: mesh, seed 1: genome cpg (structure snake), N 6, C 4, 2 generations" in done.stdout
        assert "2 threads" in done.stdout and "status            ok" in done.stdout, done.stdout
        ga = nb.GA.resume(out / "seed1" / "ga.sqlite", progress=False, read_only=True)
        assert ga.generation == 2 and ga.task.settings.shape == mesh  # the episodes used the mesh
        ga.store.close()
    first, second = (json.loads((tmp_path / f"run{k}" / "seed1" / "best_genes.json").read_text()) for k in (1, 2))
    assert first["fitness"] == second["fitness"] and first["genes"] == second["genes"]


@pytest.mark.parametrize(
    "make, field",
    [
        (lambda net: nb.CpgController.from_network(net, 3, seed=2**70), "seed"),
        (lambda net: nb.CpgController.from_network(net, 3, seed=-1), "seed"),
        (lambda net: nb.CpgController.from_network(net, 3, couplings=[(0, 2**40, 1, 0, 1.0)]), "couplings"),
        (
            lambda net: nb.CpgController(**{**vars(nb.CpgController.from_network(net, 3)), "motoneurons": (0, 9)}),
            "motoneurons",
        ),
        (lambda net: nb.CpgController(**{**vars(nb.CpgController.from_network(net, 3)), "dt": "x"}), "dt"),
        (lambda net: nb.SineController(amplitude="big"), "amplitude"),
    ],
)
def test_controllers_built_in_python_name_the_bad_field(make, field):
    """Out-of-range integers once reached pybind11, whose TypeError lists C++ signatures."""
    with pytest.raises(ValueError, match=rf"Controller\.{field} must"):
        make(nb.oscillators.thesis_best())


NOT_UTF8 = b"\xff\xfe bad"


@pytest.mark.parametrize(
    "name, text, read",
    [
        ("s.txt", b"#dt=0.0075\n#KP=0.1 " + NOT_UTF8 + b"\n", nb.Settings.load),
        ("r.txt", b"#1\n" + NOT_UTF8 + b"\n", nb.Robot.load),
        ("r.json", b'{"format": "neubot-robot",\n"x": "' + NOT_UTF8 + b'"}', nb.Robot.load),
        ("m.obj", b"v 0 0 0\n" + NOT_UTF8 + b"\n", lambda p: nb.simulate(lone(), settings=nb.Settings(shape=str(p)))),
    ],
)
def test_bytes_that_are_not_utf8_name_file_and_line(tmp_path, name, text, read):
    path = tmp_path / name
    path.write_bytes(text)
    raises_value_error(lambda: read(path), f"{name}:2: not UTF-8 text")


def one_cpg_module(**controller):
    """A robot file of one module with a one-neuron CPG and `controller`'s extra fields."""
    cpg = {"kind": "cpg", "tau": [1], "bias": [0], "weights": [0], "drive_weights": [0, 0], **controller}
    return {"format": "neubot-robot", "modules": [{}], "joints": [], "controller": cpg}


@pytest.mark.parametrize(
    "robot, message",
    [
        ([], "the top level must be an object"),
        (
            {
                "format": "neubot-robot",
                "modules": [{}, {}],
                "joints": [{"parent": 0, "parent_face": 0, "child": 1, "actuated": "no"}],
            },
            "joints[0].actuated must be true or false, got 'no'",
        ),
        ({"format": "neubot-robot", "modules": [{"mass": "1"}], "joints": []}, "modules[0].mass must be null or a"),
        ({"format": "neubot-robot", "modules": [{"mass": -1}], "joints": []}, "module 0: mass must be None or in"),
        ({"format": "neubot-robot", "modules": [{"colour": 1}], "joints": []}, 'modules[0]: unknown field "colour"'),
        ({"format": "neubot-robot", "modules": [{}], "joints": [], "links": [[0.5, 1]]}, "links[0] must be a pair"),
        (
            one_cpg_module(couplings=[[0, 1.5, 1, 2, 0.3]]),
            "controller.couplings[0] must be [from_osc, source, to_osc, target, weight]",
        ),
        (
            {"format": "neubot-robot", "modules": [{}], "joints": [], "controller": {"kind": "sine", "amplitude": "3"}},
            "controller.amplitude must be a finite number",
        ),
        (
            # found by the fuzzer: no C++ int holds it
            one_cpg_module(couplings=[[1, 3, 0, 99999999999999999999, -10.0]]),
            "controller.couplings[0] must be [from_osc, source, to_osc, target, weight]",
        ),
        (
            one_cpg_module(seed=2**70),
            "controller.seed must be an integer in [0, 18446744073709551616)",
        ),
    ],
)
def test_json_fields_are_checked_with_the_file_name(tmp_path, robot, message):
    path = tmp_path / "robot.json"
    path.write_text(json.dumps(robot))
    raises_value_error(lambda: nb.Robot.load(path), f"robot.json: {message}")


@pytest.mark.parametrize(
    "line, message",
    [
        ("#shape=1", "s.txt:2: 'shape' is a string: write it as $shape=value"),
        ("#Neubot_EPSN=1.5", "s.txt:2: Settings.module_bounce must be in [0, 1]"),
        ("#KP=1e308", "s.txt:2: Settings.kp must be in"),
        ("#seabed=2", "s.txt:2: 'seabed' is a switch: 0 or 1"),
    ],
)
def test_settings_files_name_the_line_of_a_bad_value(tmp_path, line, message):
    path = tmp_path / "s.txt"
    path.write_text(f"#dt=0.0075\n{line}\n")
    raises_value_error(lambda: nb.Settings.load(path), message)


@pytest.mark.parametrize(
    "setting, line, message",
    [
        ("#max_depth=1e999", "max_depth = inf", "TreeGenome: max_depth must be an integer in [0, 200], got inf"),
        ("#max_modules=-3", "max_modules = -3", "TreeGenome: max_modules must be an integer in [1, 10000], got -3"),
        ("#type_osc=7", "controller = 7", "TreeGenome: controller must be one of ('cpg', 'rotation', 'mixed'), got 7"),
    ],
)
def test_ga_variables_are_checked_where_they_now_belong(tmp_path, setting, line, message):
    """Table A.4's GA variables left Settings (issue 18): a settings file naming them warns with its line
    and ignores them, and their bad values are refused in a run file's [genome], naming file and table."""
    settings_file = tmp_path / "s.txt"
    settings_file.write_text(f"#dt=0.0075\n{setting}\n")
    key = setting[1:].split("=")[0]
    with pytest.warns(UserWarning, match=rf"s\.txt:2: '{key}' is a genome option, not a setting"):
        assert nb.Settings.load(settings_file) == nb.Settings()
    run_file = tmp_path / "r.toml"
    run_file.write_text(f'[genome]\nkind = "tree"\n{line}\n')
    raises_value_error(lambda: load_runs(run_file), f"r.toml: seed 1: [genome] {message}")


@pytest.mark.parametrize(
    "call",
    [
        "nb.simulate(robot, duration=1e5)",
        "nb.simulate_many([robot] * 600, duration=35.0, threads=2)",
    ],
)
def test_ctrl_c_stops_episodes_and_raises_keyboard_interrupt(call):
    code = (
        "import neubot as nb\nrobot = nb.structures.snake(6).with_controller(nb.SineController())\n"
        f"print('running', flush=True)\ntry:\n    {call}\nexcept KeyboardInterrupt:\n"
        "    print('interrupted', flush=True)\n    raise\n"
    )
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "running"
    time.sleep(0.5)  # into the C++ call
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=60)  # a guard against a hang, not a speed test
    assert out.strip() == "interrupted" and err.strip().endswith("KeyboardInterrupt")
    assert child.returncode == -signal.SIGINT


def test_structure_file_motor_flags_are_switches(tmp_path):
    path = tmp_path / "snake.txt"
    nb.structures.snake(2).save(path)
    text = path.read_text().replace("#0 0 0 0 0 0 // enabled", "#0 0 0 0 0 7 // enabled", 1)
    assert "#0 0 0 0 0 7" in text
    path.write_text(text)
    raises_value_error(lambda: nb.Robot.load(path), "enabled motors: each is 0 or 1")
