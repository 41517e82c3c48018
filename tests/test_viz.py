"""neubot.viz without a browser: scene geometry, the plotly page, videos and the thesis's plots."""

import numpy as np
import pytest

import neubot as nb

pytest.importorskip("plotly")
pytest.importorskip("matplotlib")

from neubot.model import geometry
from neubot.viz import plots
from neubot.viz.scene import Scene


@pytest.fixture(scope="module")
def traj():
    robot = nb.structures.snake(4).with_controller(nb.SineController())
    return nb.simulate(robot, duration=2.0, sample_every=0.25)


def test_cube_corners_and_faces_follow_fig_11_2():
    r = nb.Robot()
    r.add_module(position=(1, 2, 3))
    s = Scene.from_robot(r)
    assert np.allclose(np.abs(s.corners(0) - [1, 2, 3]), 0.05)
    faces = s.face_points(0)[0] - [1, 2, 3]
    assert np.allclose(faces, 0.05 * geometry.FACE_NORMALS)


def test_robot_centre_of_mass_weighs_the_modules():
    r = nb.Robot()
    r.add_module(position=(0, 0, 0), mass=1.0)
    r.add_module(position=(1, 0, 0), mass=3.0)
    assert np.allclose(Scene.from_robot(r).com[0], [0.75, 0, 0])


def test_joints_sit_between_docked_modules():
    robot = nb.structures.snake(3)
    s = Scene.from_robot(robot)
    for k, j in enumerate(robot.joints):
        mid = (s.positions[0, j.parent] + s.positions[0, j.child]) / 2
        assert np.allclose(s.joint_points(0)[k], mid)
    rings, tags = s.joint_rings(0)
    radius = np.linalg.norm(rings - s.joint_points(0)[:, None], axis=-1)
    assert np.allclose(radius, 0.075)  # outside the cube's cross-section (half-diagonal 0.0707)
    assert np.all(tags[:, 2] > s.joint_points(0)[:, 2])  # labels above their joint
    assert len(s.free_faces()) == 3 * 6 - 2 * len(robot.joints)


def test_trajectory_view_has_one_frame_per_sample_and_embeds_plotly(traj, tmp_path):
    view = nb.viz.view(traj)
    assert len(view.figure["frames"]) == len(traj.t)
    path = nb.viz.save_html(traj, tmp_path / "snake.html")
    html = path.read_text()
    assert path.stat().st_size > 3_000_000  # plotly.js inside: no network needed
    assert "<script src=" not in html.replace('<script src="data:', "")  # nothing fetched
    assert "Plotly.newPlot" in html and "Plotly.animate" in html  # autoplay on load
    assert "play" in html and "pause" in html  # the buttons
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporary file left


def test_view_frames_are_capped_and_start_where_asked(traj):
    import plotly.graph_objects as go

    view = nb.viz.view(traj, max_frames=3, t=traj.t[-1])
    go.Figure(view.figure)  # a valid plotly figure
    assert len(view.figure["frames"]) == 3
    assert view.figure["layout"]["sliders"][0]["active"] == 2
    assert "<div" in view._repr_html_()


def test_robot_view_is_still(tmp_path):
    view = nb.viz.view(nb.structures.snake(3))
    assert not view.figure["frames"] and "sliders" not in view.figure["layout"]
    assert "oscillators (actuated joints)" in {t["name"] for t in view.figure["data"]}


def test_bad_input_is_refused(traj):
    with pytest.raises(ValueError, match="no sample"):
        nb.viz.view(traj.after(traj.t[-1] + 1))
    with pytest.raises(TypeError, match="Robot or Trajectory"):
        nb.viz.view(42)
    with pytest.raises(ValueError, match="unknown video format"):
        nb.viz.save_video(traj, "run.avi")
    with pytest.raises(ValueError, match="fps"):
        nb.viz.save_video(traj, "run.gif", fps=0)


def test_gif_and_mp4(traj, tmp_path):
    from PIL import Image

    gif = nb.viz.save_video(traj, tmp_path / "run.gif", fps=4)
    with Image.open(gif) as im:
        assert im.n_frames == 9  # 2 s at 4 frames per second, both ends included
    mp4 = nb.viz.save_video(traj, tmp_path / "run.mp4", fps=4, speed=2.0)
    assert mp4.read_bytes()[4:8] == b"ftyp"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.gif", "run.mp4"]


def test_a_film_frame_is_the_figure_drawn_whole(traj):
    # Film draws the still part once and the moving artists over it (issue 20, item 14): each frame must
    # show what drawing the whole figure at that frame shows.
    from neubot.viz.render3d import Film

    film = Film(Scene.from_trajectory(traj), title="a 4-module snake")
    fast = [film.frame(i) for i in (0, 4, 8)]
    for artist in film.drawing.moving:
        artist.set_animated(False)
    for i, picture in zip((0, 4, 8), fast):
        film.drawing.update(i)
        film.canvas.draw()
        whole = np.asarray(film.canvas.buffer_rgba())[..., :3]
        differ = np.any(np.abs(whole.astype(int) - picture) > 40, axis=-1).mean()
        assert differ < 0.005, (i, differ)  # only where the path passes in front of a module
    assert not np.array_equal(fast[0], fast[2])  # the robot moved


def test_the_gif_is_titled_and_its_axes_fit(traj, tmp_path):
    from PIL import Image

    from neubot.viz.render3d import Film

    film = Film(Scene.from_trajectory(traj), title="run 3: 1.00 m/min")
    picture = film.frame(0)
    edge = np.concatenate([picture[:3].reshape(-1, 3), picture[-3:].reshape(-1, 3)])
    edge = np.concatenate([edge, picture[:, :3].reshape(-1, 3), picture[:, -3:].reshape(-1, 3)])
    assert np.all(edge == 255)  # nothing touches the border: no label is cut off (the old x axis was)
    ink = np.flatnonzero(np.any(picture < 200, axis=(1, 2)))
    assert ink[-1] > 0.85 * len(picture)  # the x-axis name and tick labels are drawn, near the bottom
    assert film.figure._suptitle.get_text() == "run 3: 1.00 m/min"
    gif = nb.viz.save_video(traj, tmp_path / "run.gif", fps=4, title="run 3")
    with Image.open(gif) as im:
        assert im.n_frames == 9


def test_video_frames_follow_real_time():
    from neubot.viz.video import frame_indices

    t = np.arange(0, 2.01, 0.5)
    assert list(frame_indices(t, fps=2, speed=1.0)) == [0, 1, 2, 3, 4]
    assert list(frame_indices(t, fps=1, speed=2.0)) == [0, 4]


def test_oscillator_plots():
    act = nb.oscillators.thesis_best().simulate(1.0, 3.0, every=4)
    assert len(plots.oscillator_activity(act, dt=0.01).axes) == 3
    assert len(plots.limit_cycle([act, act[::-1]], transient=100).axes) == 1
    sweep = nb.oscillators.drive_sweep(nb.oscillators.thesis_best(), levels=[0.5, 1.0], duration=4.0)
    assert len(plots.frequency_vs_drive(sweep, ([0, 1], [0, 2])).axes) == 2
    assert len(plots.neural_outputs(act[:, :3], dt=0.01).axes) == 3
    with pytest.raises(ValueError, match="8-neuron"):
        plots.oscillator_activity(act[:, :3])
    with pytest.raises(ValueError, match="unknown neuron"):
        plots.limit_cycle(act, x="Q")


def test_robot_and_trajectory_plots(traj):
    assert len(plots.trajectory_views(traj, modules=True).axes) == 2
    with pytest.raises(ValueError, match="no neural outputs"):
        plots.neural_outputs(traj)  # a sine controller has no oscillators
    snake = nb.structures.snake(4)
    genome = nb.CpgRobotGenome(snake)
    cpg = nb.Task(duration=1.0, sample_every=0.1).simulate(genome.decode(genome.random(np.random.default_rng(0))))
    assert len(plots.neural_outputs(cpg).axes) == len(snake.actuated_joints)  # Fig. 10.6
    assert len(plots.morphology(nb.structures.snake(4)).axes) == 1
    with pytest.raises(ValueError, match="plane"):
        plots.morphology(nb.structures.snake(4), plane="xx")
    assert plots.face_numbering().axes
    assert plots.robot_3d(traj, t=1.0).axes


def test_fitness_history_from_a_ga():
    ga = nb.GA(
        nb.oscillators.genome(),
        fitness=lambda net: float(net.bias.sum()),
        population=6,
        children=2,
        seed=1,
        progress=False,
    )
    ga.run(3)
    fig = plots.fitness_history(ga)
    best = fig.axes[0].lines[0].get_ydata()
    assert len(best) == 4 and np.all(np.diff(best) >= 0)
    with pytest.raises(ValueError, match="empty"):
        plots.fitness_history(([], []))


def test_a_broken_joint_loses_its_ring(traj):
    from dataclasses import replace

    angles = traj.joint_angles.copy()
    angles[4:, 1] = np.nan  # joint 1 breaks at the fifth sample
    view = nb.viz.view(replace(traj, joint_angles=angles))
    first, last = view.figure["frames"][0]["data"], view.figure["frames"][-1]["data"]

    def rings(data):  # trace 3 holds the oscillators' rings, one polyline each, ended by None
        return sum(v is None for v in data[3]["x"])

    assert (rings(first), rings(last)) == (3, 2)
    assert "o1 (broken)" in last[5]["text"] and "o1" in first[5]["text"]


def test_import_neubot_loads_no_plotting_library():
    import subprocess
    import sys

    code = "import sys, neubot, neubot.viz; print(sorted(m for m in ('plotly', 'matplotlib') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
    # the model and the simulation know nothing of viz (issue 18): views are nb.viz.view(data)
    code = "import sys, neubot; print(sorted(m for m in sys.modules if m.startswith('neubot.viz')))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
    assert not [m for m in ("show", "save_html", "save_video") if hasattr(nb.Robot, m) or hasattr(nb.Trajectory, m)]


def test_coevolution_plots(tmp_path):
    from neubot.evolution import runfile, runs

    ga = nb.GA(
        genome=nb.TreeGenome(init_modules=4),
        task=nb.Task(settle=1.0, duration=2.0),
        fitness=nb.fitness.generic,
        population=6,
        children=3,
        seed=2,
        progress=False,
        store=tmp_path / "run.sqlite",
    )
    ga.run(2)
    fig = plots.runs_fitness([ga, ga.history], ["a", "b"])
    assert len(fig.axes[0].lines) == 4
    fig = plots.gallery([ind.robot for ind in ga.population[:3]])
    assert len([ax for ax in fig.axes if ax.get_visible() and ax.axison]) == 3
    fig = plots.run_statistics(ga.store.individuals())
    assert len(fig.axes) == 2
    with pytest.raises(ValueError):
        plots.gallery([])
    # the example writes every picture of a set from its stores
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location(
        "coevolution_pictures", Path(__file__).parents[1] / "examples" / "coevolution_pictures.py"
    )
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    run = runfile.Run(
        name="t",
        seed=2,
        generations=2,
        population=6,
        children=3,
        genome={"kind": "tree", "init_modules": 4},
        task={"settle": 1.0, "duration": 2.0},
    )
    runfile.check_run(run)
    runs.evolve(run, tmp_path / "set" / "seed2", progress=False)
    example.main([str(tmp_path / "set"), "--out", str(tmp_path / "pictures")])
    names = {p.name for p in (tmp_path / "pictures").iterdir()}
    assert {"fitness.png", "gallery.png", "t-seed2_morphology.png", "t-seed2_trajectory.png"} <= names


def test_the_view_follows_the_robot(traj):
    from neubot.viz.scene import Scene

    view = nb.viz.view(traj, follow=True)
    scene = Scene.from_trajectory(traj, max_frames=200)
    layout = view.figure["layout"]["scene"]
    assert layout["domain"]["y"][0] > 0.1 and layout["domain"]["x"][1] < 1  # controls and legend outside
    sides = set()
    for i, frame in enumerate(view.figure["frames"]):
        ranges = [frame["layout"]["scene"][f"{a}axis"]["range"] for a in "xyz"]
        centre = [(lo + hi) / 2 for lo, hi in ranges]
        assert np.allclose(centre, scene.com[i], atol=1e-3)  # centred on the centre of mass
        sides.add(ranges[0][1] - ranges[0][0])
    reach = np.ptp(scene.corners(0).reshape(-1, 3), axis=0).max()
    assert max(sides) - min(sides) < 1e-3 and max(sides) < 3 * reach  # one cube, about the robot's size
    whole = nb.viz.view(traj, follow=False).figure
    assert "layout" not in whole["frames"][0]


def test_lights_glow_along_their_path_and_obstacles_are_boxes():
    light = nb.Light.circle((0, 0, 0), 1.0, period=4.0, duration=2.0)
    box = nb.Obstacle((0.5, -0.5, 0), (0.2, 0.3, 0.4))
    robot = nb.structures.snake(3).with_controller(nb.SineController())
    traj = nb.simulate(robot, duration=2.0, sample_every=0.5, lights=[light], obstacles=[box])
    view = nb.viz.view(traj)
    assert "layout" not in view.figure["frames"][0]  # the whole scene, not a box on the robot
    static = {t["name"]: t for t in view.figure["data"]}
    assert np.allclose(static["light path"]["x"][-1], light.at(2.0)[0], atol=1e-3)
    corners = np.column_stack([static["obstacles"]["x"], static["obstacles"]["y"], static["obstacles"]["z"]])
    assert np.allclose(corners.min(0), [0.4, -0.65, -0.2]) and np.allclose(corners.max(0), [0.6, -0.35, 0.2])
    names = [view.figure["data"][k]["name"] for k in view.figure["frames"][0]["traces"]]
    for i, frame in enumerate(view.figure["frames"]):  # the light moves from frame to frame
        lit = frame["data"][names.index("lights")]
        assert np.allclose([lit["x"][0], lit["y"][0]], light.at(traj.t[i])[:2], atol=1e-3)
    lo, hi = Scene.from_trajectory(traj).bounds(seabed=False)
    assert lo[0] < -0.99 and hi[1] > 0.99  # the view holds the half circle the light went round
    assert len(plots.trajectory_views(traj).axes) == 2


def test_a_view_holds_the_whole_path_and_the_seabed_and_says_how_fast():
    # issue 20, item 13: best.html followed the robot (about +-0.4 m), leaving most of the path and the
    # seabed out of view, and its title gave no speed.
    settings = nb.Settings(seabed_z=-0.3)  # within the robot's size of its path: in view
    robot = nb.structures.snake(4).with_controller(nb.SineController())
    sinking = nb.simulate(robot, settings, duration=6.0, sample_every=0.5)
    far_above = nb.viz.view(nb.simulate(robot, duration=2.0, sample_every=0.5)).figure  # seabed 1 m down
    assert far_above["layout"]["scene"]["zaxis"]["range"][0] > -0.5
    assert "seabed" not in [t.get("name") for t in far_above["data"]]  # the legend names what is in view
    view = nb.viz.view(sinking)
    assert "seabed" in [t.get("name") for t in view.figure["data"]]
    assert "layout" not in view.figure["frames"][0]  # one box for the whole episode
    axes = view.figure["layout"]["scene"]
    lo, hi = np.min(sinking.com, axis=0), np.max(sinking.com, axis=0)
    for k, a in enumerate("xyz"):
        low, high = axes[f"{a}axis"]["range"]
        assert low <= lo[k] and hi[k] <= high
    assert axes["zaxis"]["range"][0] <= settings.seabed_z  # the seabed is in the box
    title = view.figure["layout"]["title"]["text"]
    assert f"{sinking.horizontal_speed_m_per_min:.2f} m/min horizontal" in title
    assert f"{sinking.speed_m_per_min:.2f} net 3-D" in title
    assert nb.viz.view(sinking, title="run 7").figure["layout"]["title"]["text"] == "run 7"


def test_frames_carry_only_what_changes(traj):
    view = nb.viz.view(traj)
    frames, data = view.figure["frames"], view.figure["data"]
    mesh = frames[0]["data"][0]
    assert set(mesh) == {"type", "x", "y", "z"}  # the triangles, colours and hover texts are in data only
    assert data[frames[0]["traces"][0]]["i"] and data[frames[0]["traces"][0]]["facecolor"]


def test_show_in_a_script_says_to_save_the_page(tmp_path):
    import subprocess
    import sys

    script = "import neubot as nb\nv = nb.viz.show(nb.structures.snake(2))\nprint('returned', type(v).__name__)\n"
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "returned View"  # it ran, and show still returns the view
    assert "draws inline in Jupyter only" in out.stderr and "save_html" in out.stderr


def test_best_speed_curves_draw_the_best_so_far_in_simulation_order():
    # recorded out of order (a learning body's simulations are counted when it is recorded)
    fig = plots.best_speed_curves(
        [([50, 25, 75, 100], [2.0, 1.0, 1.5, 3.0]), ([], [])], labels=["ga", "empty"], colours=["C0", "C1"], mark=60
    )
    ax = fig.axes[0]
    best = ax.lines[0]
    assert list(best.get_xdata()) == [25, 50, 75, 100]
    assert list(best.get_ydata()) == [1.0, 2.0, 2.0, 3.0]
    assert best.get_drawstyle() == "steps-post"
    assert list(ax.lines[1].get_xdata()) == [60, 60]  # the mark; the empty run draws nothing
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["ga"]
    with pytest.raises(ValueError, match="ga: simulations and speeds"):
        plots.best_speed_curves([([1, 2], [1.0])], labels=["ga"])
    with pytest.raises(ValueError, match="no run"):
        plots.best_speed_curves([])
