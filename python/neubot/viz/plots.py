"""The thesis's plots, one function each. Every function takes arrays (or objects holding them), returns a
matplotlib Figure and never calls plt.show(): the caller shows, saves (fig.savefig) or embeds it.

Figures are made without pyplot (matplotlib.figure.Figure), so no global state is kept and nothing opens a
window; in Jupyter, run `%matplotlib inline` once so that a returned Figure is drawn.
"""

from __future__ import annotations

import numpy as np

from neubot.viz import style
from neubot.viz._deps import require

# The 8-neuron oscillator's order (neubot.brains.oscillators): left side M A B C, then the right side.
NEURONS = ("M_l", "A_l", "B_l", "C_l", "M_r", "A_r", "B_r", "C_r")
OUTPUT = "output"  # x(M_l) - x(M_r), what an oscillator sends to its joint (ch. 10.1)


def _figure(**kw):
    require("matplotlib", "matplotlib")
    from matplotlib.figure import Figure

    return Figure(layout="constrained", **kw)


def _time(n: int, t=None, dt=None):
    """Time axis and its label for n samples: given times, a step from t = 0, or sample numbers."""
    if t is not None:
        t = np.asarray(t, float).ravel()
        if len(t) != n:
            raise ValueError(f"t has {len(t)} values for {n} samples")
        return t, "time [s]"
    if dt is not None:
        if not dt > 0:
            raise ValueError(f"dt must be positive, got {dt!r}")
        return np.arange(n) * float(dt), "time [s]"
    return np.arange(n), "sample"


def _activity(activity) -> np.ndarray:
    a = np.asarray(activity, float)
    if a.ndim != 2 or a.shape[1] != 8 or len(a) == 0:
        raise ValueError(f"expected the activity of the 8-neuron oscillator, shape (samples, 8), got {a.shape}")
    return a


def _signal(a: np.ndarray, name: str) -> np.ndarray:
    if name == OUTPUT:
        return a[:, 0] - a[:, 4]
    if name not in NEURONS:
        raise ValueError(f"unknown neuron {name!r}; use one of {NEURONS} or {OUTPUT!r}")
    return a[:, NEURONS.index(name)]


def oscillator_activity(activity, dt=None, t=None, title: str | None = None):
    """Fig. 9.2: firing rates of one oscillator, the left side, the right side, and the output
    x(M_l) - x(M_r). activity: (samples, 8) as LeakyNetwork.simulate returns it (sampled every dt)."""
    a = _activity(activity)
    time, xlabel = _time(len(a), t, dt)
    fig = _figure(figsize=(8, 6))
    axes = fig.subplots(3, 1, sharex=True)
    for ax, side, offset in ((axes[0], "left", 0), (axes[1], "right", 4)):
        for k in range(4):
            ax.plot(time, a[:, offset + k], lw=1.2, label=NEURONS[offset + k])
        ax.set_ylabel(f"{side} side x")
        ax.legend(loc="upper right", ncols=4, fontsize=8)
    axes[2].plot(time, _signal(a, OUTPUT), color="k", lw=1.2)
    axes[2].axhline(0, color="0.7", lw=0.8)
    axes[2].set(ylabel="x(M_l) - x(M_r)", xlabel=xlabel)
    if title:
        fig.suptitle(title)
    return fig


def neural_outputs(outputs, t=None, dt=None, labels=None, title: str | None = None):
    """Fig. 10.6, 11.6, 11.11, 11.14: each oscillator's output, one curve per panel, oscillator 0 at the top.

    outputs: (samples, oscillators), or a Trajectory (its `neural` array and times)."""
    if hasattr(outputs, "neural") and hasattr(outputs, "t"):
        if np.size(outputs.neural) == 0:
            raise ValueError(
                "the trajectory has no neural outputs: its controller has no oscillators (a CpgController has)"
            )
        t, outputs = outputs.t, outputs.neural
    y = np.asarray(outputs, float)
    if y.ndim == 1:
        y = y[:, None]
    if y.ndim != 2 or y.size == 0:
        raise ValueError(f"expected outputs of shape (samples, oscillators), got {np.shape(outputs)}")
    time, xlabel = _time(len(y), t, dt)
    n = y.shape[1]
    labels = list(labels) if labels is not None else [str(k) for k in range(n)]
    if len(labels) != n:
        raise ValueError(f"{len(labels)} labels for {n} oscillators")
    fig = _figure(figsize=(8, 1.0 + 0.9 * n))
    axes = np.atleast_1d(fig.subplots(n, 1, sharex=True, sharey=True))
    for k, ax in enumerate(axes):
        ax.plot(time, y[:, k], color=f"C{k % 10}", lw=1.1)
        ax.axhline(0, color="0.8", lw=0.6)
        ax.set_ylabel(labels[k], rotation=0, ha="right", va="center")
        ax.tick_params(labelsize=8)
    axes[-1].set_xlabel(xlabel)
    fig.suptitle(title or "oscillator outputs x(M_l) - x(M_r)", fontsize=11)
    return fig


def limit_cycle(runs, x: str = "M_l", y: str = "A_l", transient: float = 0.0, dt=None, title=None):
    """Fig. 9.3: the trajectories of several runs of one oscillator in the plane of two neurons (or the
    output), converging to the same closed curve. runs: activities (samples, 8), e.g. from different
    initial states; transient: seconds (with dt) or samples (without) left out at the start."""
    runs = [_activity(r) for r in (runs if isinstance(runs, (list, tuple)) else [runs])]
    if not runs:
        raise ValueError("no run to draw")
    skip = round(transient / dt) if dt else int(transient)
    fig = _figure(figsize=(5.5, 5))
    ax = fig.subplots()
    for k, a in enumerate(runs):
        a = a[skip:]
        ax.plot(_signal(a, x), _signal(a, y), lw=1.0, color=f"C{k % 10}", label=f"run {k}", alpha=0.85)
        ax.plot(_signal(a, x)[:1], _signal(a, y)[:1], "o", color=f"C{k % 10}", ms=4)
    ax.set(
        xlabel=f"x({x})" if x != OUTPUT else "x(M_l) - x(M_r)",
        ylabel=f"x({y})" if y != OUTPUT else "x(M_l) - x(M_r)",
        title=title or "limit cycle",
    )
    if len(runs) > 1:
        ax.legend(fontsize=8)
    return fig


def _sweep_arrays(sweep):
    if hasattr(sweep, "drive") and hasattr(sweep, "frequency"):
        return np.asarray(sweep.drive, float), np.asarray(sweep.frequency, float)
    drive, freq = sweep
    return np.asarray(drive, float), np.asarray(freq, float)


def frequency_vs_drive(*sweeps, titles=None):
    """Fig. 9.4: oscillation frequency against the tonic drive BS, one panel per sweep. A sweep is a
    neubot.brains.oscillators.Sweep or a (drive, frequency) pair; frequency 0 marks a quiet network."""
    if not sweeps:
        raise ValueError("no sweep to draw")
    titles = list(titles) if titles is not None else [None] * len(sweeps)
    fig = _figure(figsize=(4.5 * len(sweeps), 3.8))
    axes = np.atleast_1d(fig.subplots(1, len(sweeps), sharey=True))
    for ax, sweep, title in zip(axes, sweeps, titles):
        drive, freq = _sweep_arrays(sweep)
        on = freq > 0
        ax.plot(drive[on], freq[on], "o-", color="C0", ms=4, label="oscillating")
        ax.plot(drive[~on], freq[~on], "x", color="0.5", label="quiet")
        ax.set(xlabel="tonic drive BS", title=title)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("frequency [Hz]")
    axes[0].legend(fontsize=8)
    return fig


def trajectory_views(traj, modules: bool = False, title: str | None = None):
    """Fig. 10.3: the centre of mass's path seen from above (x-y) and from the side (x-z), with the robot's
    outline at the start (grey) and the end (blue); modules=True also draws each module's path. The
    episode's lights are drawn where they were (a star at the end, their path dotted), its obstacles as
    grey outlines."""
    from neubot.viz.scene import Scene

    scene = Scene.from_trajectory(traj)  # the samples before any non-finite one
    com = scene.com
    lo, hi = scene.bounds(seabed=False)
    extent = np.maximum(hi - lo, 0.3 * (hi - lo).max())
    fig = _figure(figsize=(8, 1.2 + 6.5 * (extent[1] + extent[2]) / (extent[0] + extent[1] + extent[2])))
    axes = fig.subplots(2, 1, sharex=True, height_ratios=[extent[1], extent[2]])
    for ax, (a, b), name in ((axes[0], (0, 1), "from above"), (axes[1], (0, 2), "from the side")):
        for i, color in ((0, "0.6"), (scene.n_frames - 1, style.ROOT)):
            for c in scene.corners(i)[:, :, [a, b]]:
                hull = _hull(c)
                ax.fill(hull[:, 0], hull[:, 1], facecolor=color, alpha=0.25, edgecolor=color, lw=0.8)
        if modules:
            for m in range(scene.positions.shape[1]):
                ax.plot(scene.positions[:, m, a], scene.positions[:, m, b], lw=0.6, color="0.5", alpha=0.6)
        for c in scene.obstacle_corners()[:, :, [a, b]]:
            hull = _hull(c)
            ax.fill(hull[:, 0], hull[:, 1], facecolor=style.OBSTACLE, alpha=0.35, edgecolor=style.OBSTACLE, lw=0.8)
        for k, path in enumerate(scene.light_paths()):
            ax.plot(path[:, a], path[:, b], ":", color=style.LIGHT, lw=1.6, label="light" if k == 0 else None)
            ax.plot(path[-1, a], path[-1, b], "*", color=style.LIGHT, ms=12, mec="0.3", mew=0.5)
        ax.plot(com[:, a], com[:, b], color=style.PATH, lw=1.6, label="centre of mass")
        ax.plot(com[0, a], com[0, b], "o", color=style.PATH, ms=5, mfc="white", label="start")
        ax.plot(com[-1, a], com[-1, b], "o", color=style.PATH, ms=5, label="end")
        if b == 2 and scene.seabed_z is not None and com[:, 2].min() - scene.seabed_z < 0.5:
            ax.axhline(scene.seabed_z, color=style.SEABED, lw=3, label="seabed")
        ax.set(ylabel="xyz"[b] + " [m]", aspect="equal")
        ax.set_title(name, loc="left", fontsize=10)
        ax.grid(alpha=0.3)
    axes[1].set_xlabel("x [m]")
    axes[0].legend(fontsize=8, loc="best")
    fig.suptitle(
        title
        or f"{traj.duration:.1f} s, {traj.horizontal_speed_m_per_min:.2f} m/min horizontal, "
        f"{traj.speed_m_per_min:.2f} net 3-D",
        fontsize=11,
    )
    return fig


def fitness_history(history, title: str | None = None):
    """Best and mean fitness of the population per generation, from a GA, its `history`, or arrays
    (best, mean); generation 0 is the initial population."""
    best, mean = _best_mean(history)
    if len(best) == 0:
        raise ValueError("the history is empty: run the GA first")
    fig = _figure(figsize=(6, 3.8))
    ax = fig.subplots()
    gen = np.arange(len(best))
    ax.plot(gen, best, "-", color="C3", lw=1.6, label="best", marker="o" if len(gen) < 30 else None, ms=3)
    ax.plot(gen, mean, "-", color="C0", lw=1.2, label="mean", marker="o" if len(gen) < 30 else None, ms=3)
    ax.set(xlabel="generation", ylabel="fitness", title=title or "fitness over generations")
    _integer_ticks(ax)
    ax.grid(alpha=0.3)
    ax.legend()
    return fig


def _integer_ticks(ax) -> None:
    from matplotlib.ticker import MaxNLocator

    ax.xaxis.set_major_locator(MaxNLocator(integer=True))


def _best_mean(history):
    history = getattr(history, "history", history)
    if hasattr(history, "best"):
        return np.asarray(history.best, float), np.asarray(history.mean, float)
    best, mean = (np.asarray(h, float) for h in history)
    return best, mean


def runs_fitness(histories, labels=None, title: str | None = None):
    """Best (solid) and mean (dashed) fitness per generation of several runs, one colour each (ch. 11.4):
    histories are GAs, their `history`, or (best, mean) arrays."""
    histories = list(histories)
    if not histories:
        raise ValueError("no run to plot")
    labels = labels or [f"run {k + 1}" for k in range(len(histories))]
    fig = _figure(figsize=(7, 4.2))
    ax = fig.subplots()
    for k, (h, label) in enumerate(zip(histories, labels)):
        best, mean = _best_mean(h)
        gen = np.arange(len(best))
        ax.plot(gen, best, "-", color=f"C{k % 10}", lw=1.5, label=label)
        ax.plot(gen, mean, "--", color=f"C{k % 10}", lw=0.9, alpha=0.7)
    ax.set(
        xlabel="generation",
        ylabel="fitness (solid: best, dashed: mean)",
        title=title or "best and mean fitness per generation",
    )
    _integer_ticks(ax)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    return fig


def run_statistics(individuals, title: str | None = None):
    """What ch. 11.5 discusses, per generation of one run: the modules of the robots evaluated (mean and
    range) and the share of them that stacked at placement. individuals: RunStore.individuals() rows."""
    rows = list(individuals)
    if not rows:
        raise ValueError("no individual recorded")
    gens = np.array([r["generation"] for r in rows])
    modules = np.array([r["modules"] or 0 for r in rows], float)
    stacked = np.array([r["status"] == "stacked" for r in rows])
    g = np.unique(gens)
    mean = np.array([modules[gens == k].mean() for k in g])
    lo = np.array([modules[gens == k].min() for k in g])
    hi = np.array([modules[gens == k].max() for k in g])
    share = np.array([stacked[gens == k].mean() for k in g])
    fig = _figure(figsize=(7, 3.6))
    ax = fig.subplots()
    ax.fill_between(g, lo, hi, color="C0", alpha=0.2, lw=0, label="range")
    ax.plot(g, mean, color="C0", lw=1.5, label="mean modules")
    ax.set(xlabel="generation", ylabel="modules of the robots evaluated", title=title or "robot size and stacking")
    _integer_ticks(ax)
    ax2 = ax.twinx()
    ax2.plot(g, 100 * share, color="C3", lw=1.0, label="stacked [%]")
    ax2.set(ylabel="stacked at placement [%]", ylim=(0, 100))
    lines = ax.get_legend_handles_labels(), ax2.get_legend_handles_labels()
    ax.legend(lines[0][0] + lines[1][0], lines[0][1] + lines[1][1], fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    return fig


def gallery(robots, titles=None, columns: int = 4, faces: bool = False):
    """The best robots of a set side by side (Fig. 11.5, 11.8, 11.12), each as its morphology diagram."""
    robots = list(robots)
    if not robots:
        raise ValueError("no robot to show")
    titles = titles or [f"{r.n_modules} modules" for r in robots]
    columns = max(1, min(columns, len(robots)))
    rows = -(-len(robots) // columns)
    fig = _figure(figsize=(3.2 * columns, 3.2 * rows))
    axes = np.atleast_1d(fig.subplots(rows, columns)).ravel()
    for ax, robot, label in zip(axes, robots, titles):
        morphology(robot, faces=faces, ax=ax)
        ax.set_title(label, fontsize=9)
    for ax in axes[len(robots) :]:
        ax.set_axis_off()
    return fig


def _hull(points: np.ndarray) -> np.ndarray:
    """Convex hull of 2D points, counter-clockwise (Andrew's monotone chain)."""
    p = np.unique(np.round(points, 12), axis=0)
    if len(p) < 3:
        return p

    def turn(o, a, b):  # z of the cross product (o->a) x (o->b): > 0 for a left turn
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def half(pts):
        out = []
        for q in pts:
            while len(out) >= 2 and turn(out[-2], out[-1], q) <= 0:
                out.pop()
            out.append(q)
        return out[:-1]

    return np.array(half(p) + half(p[::-1]))


def _plane(robot) -> tuple[int, int]:
    """The two world axes along which the module centres spread most (ties: x before y before z)."""
    pos = np.array([m.position for m in robot.modules], float)
    spread = np.ptp(pos, axis=0) + np.array([3e-6, 2e-6, 1e-6])
    a, b = sorted(np.argsort(-spread)[:2])
    return int(a), int(b)


def morphology(robot, plane: str | None = None, faces: bool = True, title: str | None = None, ax=None):
    """Fig. 10.2, 11.2 and 11.10: the robot as a 2D diagram. Each module is its outline seen along the
    remaining axis, the root module blue with 'F'; face numbers sit inside the modules next to their faces
    (faces towards or away from the viewer as ⊙ / ⊗ in a corner); each actuated joint holds an oscillator
    (red disc, numbered), rigid joints are grey bars, and oscillator links are purple arcs.

    plane: "xy", "xz" or "yz" (default: the two axes along which the robot spreads most). ax: draw into
    these matplotlib axes (e.g. to put several robots side by side, as Fig. 10.2 does) instead of a new
    figure; the axes' figure is returned.
    """
    from matplotlib.patches import Circle, FancyArrowPatch, Polygon

    from neubot.viz.scene import Scene

    if plane is None:
        a, b = _plane(robot)
    else:
        if sorted(plane) not in (list("xy"), list("xz"), list("yz")) or len(plane) != 2:
            raise ValueError(f"plane must be 'xy', 'xz' or 'yz', got {plane!r}")
        a, b = "xyz".index(plane[0]), "xyz".index(plane[1])
    depth = 3 - a - b
    scene = Scene.from_robot(robot)
    corners = scene.corners(0)
    if ax is None:
        ax = _figure(figsize=(6, 5)).subplots()
    side = float(scene.sides.max())
    flat, near = scene.positions[0][:, [a, b]], scene.positions[0][:, depth]
    # Farthest modules first, so that nearer ones cover them; a covered module gets no labels.
    for m in np.argsort(near):
        covered = np.any((np.linalg.norm(flat - flat[m], axis=1) < 0.5 * side) & (near > near[m] + 1e-9))
        hull = _hull(corners[m][:, [a, b]])
        root = m == 0
        ax.add_patch(
            Polygon(
                hull,
                closed=True,
                facecolor=style.ROOT if root else "white",
                edgecolor="k",
                lw=1.2,
                alpha=0.95,
                zorder=2,
            )
        )
        if covered:
            continue
        centre = flat[m]
        ax.text(
            *centre,
            "F" if root else str(m),
            ha="center",
            va="center",
            zorder=3,
            fontsize=12 if root else 9,
            color="white" if root else "0.4",
            weight="bold" if root else None,
        )
        if faces:
            _face_numbers(ax, scene, m, a, b, depth, root)
    joints = scene.joint_points(0)
    osc = scene.oscillators
    for k, j in enumerate(robot.joints):
        p = joints[k, [a, b]]
        if j.actuated:
            continue
        n = scene.rotations[0, j.parent][:, j.parent_face // 2][[a, b]]
        d = np.array([-n[1], n[0]]) * 0.3 * side
        ax.plot(*np.array([p - d, p + d]).T, color=style.RIGID, lw=4, zorder=4, solid_capstyle="round")
    for o, k in enumerate(osc):
        ax.add_patch(Circle(tuple(joints[k, [a, b]]), 0.16 * side, color=style.ACTUATED, zorder=5))
        ax.text(
            *joints[k, [a, b]], str(o), ha="center", va="center", color="white", fontsize=8, zorder=6, weight="bold"
        )
    for i, j in robot.links:
        if max(i, j) >= len(osc):
            continue
        ax.add_patch(
            FancyArrowPatch(
                tuple(joints[osc[i], [a, b]]),
                tuple(joints[osc[j], [a, b]]),
                arrowstyle="-",
                connectionstyle="arc3,rad=0.35",
                color=style.LINK,
                lw=1.5,
                zorder=4,
            )
        )
    lo, hi = corners[..., [a, b]].reshape(-1, 2).min(0), corners[..., [a, b]].reshape(-1, 2).max(0)
    ax.set(
        xlim=(lo[0] - side / 2, hi[0] + side / 2),
        ylim=(lo[1] - side / 2, hi[1] + side / 2),
        aspect="equal",
        xlabel="xyz"[a] + " [m]",
        ylabel="xyz"[b] + " [m]",
    )
    ax.set_title(
        title
        or f"{len(robot.modules)} modules, {len(osc)} oscillators, {len(robot.links)} links "
        f"(seen along {'xyz'[depth]})",
        fontsize=10,
    )
    return ax.figure


def _face_numbers(ax, scene, m, a, b, depth, root):
    """Face numbers of module m: in-plane faces next to their edge, the others in a corner as ⊙ (towards
    the viewer) or ⊗ (away)."""
    rot, side = scene.rotations[0, m], scene.sides[m]
    centre = scene.positions[0, m]
    color = "white" if root else "k"
    across = []
    for f in range(6):
        n = rot[:, f // 2] * (1 if f % 2 == 0 else -1)
        if abs(n[depth]) > 0.7:
            across.append(("⊙" if n[depth] > 0 else "⊗") + str(f))
            continue
        p = centre[[a, b]] + 0.3 * side * n[[a, b]] / np.linalg.norm(n[[a, b]])  # clear of the joint's disc
        ax.text(*p, str(f), ha="center", va="center", fontsize=7, color=color, zorder=3)
    if across:
        p = centre[[a, b]] + np.array([-0.45, 0.45]) * side
        ax.text(
            *p, " ".join(sorted(across, key=lambda s: s[1])), ha="left", va="top", fontsize=6, color=color, zorder=3
        )


def face_numbering():
    """Fig. 11.2: one module and the numbers of its faces (0 = +x, 1 = -x, 2 = +y, 3 = -y, 4 = +z, 5 = -z)."""
    from neubot.model.geometry import FACE_NAMES, FACE_NORMALS
    from neubot.model.robot import Robot
    from neubot.model.settings import Settings

    r = Robot()
    r.add_module(side=1.0)
    fig = robot_3d(r, path=False, title="face numbers of a module (Fig. 11.2)", settings=Settings(seabed=False))
    ax = fig.axes[0]
    ax.computed_zorder = False  # draw the numbers over the cube
    ax.collections[0].set_alpha(0.55)
    for f, n in enumerate(FACE_NORMALS):
        ax.quiver(*(0.5 * n), *(0.4 * n), color="0.3", lw=1, arrow_length_ratio=0.25)
        # At the arrow's tip, outside the cube: 3D text is not hidden by the faces in front of it.
        ax.text(*(1.05 * n), f"{f} ({FACE_NAMES[f]})", fontsize=12, weight="bold", ha="center", va="center", zorder=10)
    ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1))
    ax.set_box_aspect((1, 1, 1))
    ax.set_axis_off()
    return fig


def robot_3d(
    obj, t=None, path: bool = True, title: str | None = None, elev: float = 25, azim: float = -60, settings=None
):
    """A still 3D picture of a Robot (as placed) or of a Trajectory at time t (default: the last sample),
    with the centre of mass's path (as thesis Fig. 10.3)."""
    from neubot.viz.render3d import Drawing
    from neubot.viz.scene import Scene

    scene = Scene.from_trajectory(obj) if hasattr(obj, "positions") else Scene.from_robot(obj, settings)
    i = scene.n_frames - 1 if t is None else int(np.argmin(np.abs(scene.t - float(t))))
    fig = _figure(figsize=(6.4, 5))
    drawing = Drawing(fig.add_subplot(projection="3d"), scene, path=path, title=False)
    drawing.update(i)
    drawing.ax.view_init(elev=elev, azim=azim)
    drawing.ax.set_title(title or (f"t = {scene.t[i]:.2f} s" if scene.n_frames > 1 else ""), fontsize=10)
    return fig


def map_elites_curves(runs, labels=None, title: str | None = None):
    """Coverage, QD-score and best horizontal speed against evaluations, one colour per run: runs are
    MapElites (neubot.evolution.map_elites) or their `curves` dicts (one value a batch)."""
    runs = [getattr(r, "curves", r) for r in (runs if isinstance(runs, (list, tuple)) else [runs])]
    if not runs or not all(len(c["evaluations"]) for c in runs):
        raise ValueError("no batch to plot: run MAP-Elites first")
    labels = labels or [f"run {k + 1}" for k in range(len(runs))]
    fig = _figure(figsize=(10, 3.4))
    axes = fig.subplots(1, 3)
    for k, (c, label) in enumerate(zip(runs, labels)):
        x = np.asarray(c["evaluations"], float)
        for ax, key in zip(axes, ("coverage", "qd_score", "best_speed")):
            y = np.array([np.nan if v is None else v for v in c[key]], float)
            ax.plot(x, y, "-", color=f"C{k % 10}", lw=1.4, label=label)
    for ax, ylabel in zip(axes, ("coverage (elites / cells)", "QD-score", "best horizontal speed [m/min]")):
        ax.set(xlabel="evaluations", ylabel=ylabel)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(title or "MAP-Elites: coverage, QD-score and best speed")
    return fig


def best_speed_curves(runs, labels=None, colours=None, mark: float | None = None, title: str | None = None):
    """Best horizontal speed so far against simulations spent, one step line a run (issue 22's
    comparison of methods at one budget): runs are (simulations, speed_xy) pairs of arrays, one entry an
    individual in the order recorded (a learning body counts all its trials). colours groups runs (one
    colour a method, say: "C0" or any matplotlib colour); mark draws a vertical line at that many
    simulations (a target's budget)."""
    runs = list(runs)
    if not runs:
        raise ValueError("no run to plot")
    labels = labels or [f"run {k + 1}" for k in range(len(runs))]
    colours = colours or [f"C{k % 10}" for k in range(len(runs))]
    fig = _figure(figsize=(8.5, 4.2))
    ax = fig.subplots()
    for (sims, speed), label, colour in zip(runs, labels, colours):
        sims, speed = np.asarray(sims, float), np.asarray(speed, float)
        if sims.shape != speed.shape or sims.ndim != 1:
            raise ValueError(f"{label}: simulations and speeds must be two 1-D arrays of one length")
        if len(sims) == 0:
            continue
        order = np.argsort(sims, kind="stable")
        ax.step(sims[order], np.fmax.accumulate(speed[order]), where="post", color=colour, lw=1.3, label=label)
    if mark is not None:
        ax.axvline(mark, color="0.4", lw=0.8, ls=":")
    ax.set(
        xlabel="simulations",
        ylabel="best horizontal speed so far [m/min]",
        title=title or "best speed against simulations",
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)  # beside: off the curves
    return fig
