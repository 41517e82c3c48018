"""The interactive 3D view (plotly): orbit, zoom, play, pause and scrub through a trajectory.

A View is one self-contained HTML page: plotly.js is embedded from the plotly package (no network at
run time), and the animation plays on its own when the page opens. Cubes are one Mesh3d, face 0 coloured;
the other traces hold face numbers, joints (actuated ones are the oscillators, numbered), oscillator links,
the centre of mass's path and the seabed; for runs with magnets, joints docked during the run, the
water of jets that fire and the polarity of free faces (red attract, blue repel); and the episode's lights
(glowing points, with their paths) and obstacles (grey boxes).

Framing: one box holds the whole path, the seabed (when it is near) and the episode's lights and
obstacles, so the path and the seabed are in view from the first frame. For a robot that swims far compared
with its size (the box over FOLLOW_BEYOND robot sizes), the box instead follows the robot from frame to
frame, so that it does not shrink to a dot; `follow` chooses either. The play buttons, the time slider and
the legend sit below the 3D area.

Size: plotly.js itself (about 4.6 MB) is in the page, so that it works offline; the frames carry only
what changes between them (module corners, not the triangles, colours and hover texts of every face).
"""

from __future__ import annotations

import os
import sys
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from neubot._io import write_text_atomic
from neubot.model.robot import Robot
from neubot.sim.trajectory import Trajectory
from neubot.viz import style
from neubot.viz._deps import require
from neubot.viz.scene import CUBE_EDGES, FACE_CORNERS, Scene

MAX_FRAMES = 200  # more frames make the page heavy without looking smoother
FOLLOW_BEYOND = 8.0  # robot sizes: a scene box larger than this follows the robot (see Framing above)


def _faces_triangles(n_modules: int):
    """Triangle indices (i, j, k) of n cubes of 8 vertices each, two per face, and each triangle's face."""
    quads = FACE_CORNERS[None] + 8 * np.arange(n_modules)[:, None, None]  # (M, 6, 4)
    tri = np.concatenate([quads[..., [0, 1, 2]], quads[..., [0, 2, 3]]], axis=-1)  # (M, 6, 6)
    tri = tri.reshape(n_modules, 6, 2, 3).reshape(-1, 3)
    face = np.tile(np.repeat(np.arange(6), 2), n_modules)
    module = np.repeat(np.arange(n_modules), 12)
    return tri, face, module


def _trace(kind: str, **spec) -> dict:
    """A plotly trace as a plain dict, its arrays rounded to 0.1 mm: plotly's validation of hundreds of
    frames takes seconds, and full float precision doubles the page for nothing."""
    for key in ("x", "y", "z"):
        if key in spec:
            spec[key] = [None if v is None else round(float(v), 4) for v in spec[key]]
    for key, value in spec.items():
        if isinstance(value, np.ndarray):
            spec[key] = value.tolist()
    return dict(type=kind, **spec)


def _scatter3d(points, **spec) -> dict:
    """A scatter3d trace through (N, 3) points, or through the x, y, z lists of _lines."""
    x, y, z = (points[:, 0], points[:, 1], points[:, 2]) if isinstance(points, np.ndarray) else points
    return _trace("scatter3d", x=x, y=y, z=z, **spec)


def _lines(segments: np.ndarray):
    """x, y, z lists for a Scatter3d drawing (N, 2, 3) segments, separated by None."""
    out: list[list] = [[], [], []]
    for a, b in segments:
        for d in range(3):
            out[d] += [a[d], b[d], None]
    return out


class _Builder:
    def __init__(self, scene: Scene, labels: bool):
        self.s, self.labels = scene, labels
        self.osc_joints = scene.oscillators
        self.rigid = [k for k, j in enumerate(scene.robot.joints) if not j.actuated]
        self.free_faces = scene.free_faces()
        m = len(scene.sides)
        self.tri, face, module = _faces_triangles(m)
        self.facecolor = np.where(face == 0, style.FACE0, np.where(module == 0, style.ROOT, style.MODULE))

    def dynamic(self, i: int) -> list:
        """Traces that move: cubes, edges, face numbers, joints, links, the current centre of mass."""
        s = self.s
        c = s.corners(i)
        m = len(c)
        v = c.reshape(-1, 3)
        traces = [
            _trace(
                "mesh3d",
                x=v[:, 0],
                y=v[:, 1],
                z=v[:, 2],
                i=self.tri[:, 0],
                j=self.tri[:, 1],
                k=self.tri[:, 2],
                facecolor=self.facecolor,
                flatshading=True,
                name="modules",
                showlegend=True,
                hovertext=np.repeat([f"module {k}" for k in range(m)], 8),
                hoverinfo="text",
                lighting=dict(ambient=0.55, diffuse=0.7, specular=0.1),
                opacity=1.0,
            )
        ]
        traces.append(
            _scatter3d(
                _lines(c[:, CUBE_EDGES].reshape(-1, 2, 3)),
                mode="lines",
                line=dict(color=style.EDGE, width=2),
                name="edges",
                hoverinfo="skip",
                showlegend=False,
            )
        )
        free = self.free_faces
        f = s.face_points(i, push=1.4)[free[:, 0], free[:, 1]].reshape(-1, 3)
        traces.append(
            _scatter3d(
                f,
                mode="text",
                text=[str(face) for _, face in free],
                textfont=dict(size=11, color="#111"),
                name="face numbers",
                visible=True if self.labels else "legendonly",
                hovertext=[f"module {m}, face {face}" for m, face in free],
                hoverinfo="text",
            )
        )
        rings, tags = s.joint_rings(i)
        intact = s.intact(i)
        # A broken joint loses its ring (its label says so): the two parts now drift apart.
        osc_on = np.array([k for k in self.osc_joints if intact[k]], dtype=int)
        rigid_on = np.array([k for k in self.rigid if intact[k]], dtype=int)
        traces += self._rings(rings[osc_on], style.ACTUATED, "oscillators (actuated joints)", 5)
        traces += self._rings(rings[rigid_on], style.RIGID, "rigid joints", 3)
        osc = tags[self.osc_joints].reshape(-1, 3)
        traces.append(
            _scatter3d(
                osc,
                mode="text",
                name="oscillator numbers",
                showlegend=False,
                text=[f"o{o}" if intact[k] else f"o{o} (broken)" for o, k in enumerate(self.osc_joints)],
                textfont=dict(color=style.ACTUATED, size=13),
                hovertext=[f"oscillator {k}: joint {j}" for k, j in enumerate(self.osc_joints)],
                hoverinfo="text",
            )
        )
        links = [(osc[a], osc[b]) for a, b in s.robot.links if max(a, b) < len(osc)]
        traces.append(
            _scatter3d(
                _lines(np.array(links).reshape(-1, 2, 3)),
                mode="lines",
                name="oscillator links",
                line=dict(color=style.LINK, width=4, dash="dash"),
                hoverinfo="skip",
            )
        )
        traces.append(
            _scatter3d(
                s.com[i : i + 1],
                mode="markers",
                name="centre of mass",
                marker=dict(size=4, color=style.PATH),
                hovertext=[f"t = {s.t[i]:.2f} s"],
                hoverinfo="text",
            )
        )
        # Reconfiguration (issue 11), after the traces above so that their order stays put.
        docked_on = np.array([k for k in s.docked if intact[k]], dtype=int)
        traces += self._rings(rings[docked_on], style.DOCKED, "docked during the run", 5)
        traces.append(
            _scatter3d(
                _lines(s.jet_streams(i)),
                mode="lines",
                name="jets firing",
                line=dict(color=style.JET, width=6),
                hoverinfo="skip",
            )
        )
        pts, net, text = s.magnet_faces(i)
        traces.append(
            _scatter3d(
                pts,
                mode="markers",
                name="magnets (red attract, blue repel)",
                marker=dict(size=4, color=[style.ATTRACT if v > 0 else style.REPEL if v < 0 else "#999" for v in net]),
                hovertext=text,
                hoverinfo="text",
            )
        )
        if s.lights:  # a glow: a wide faint halo around a small bright core
            p = s.light_points(i)
            for size, opacity, name in ((22, 0.25, "light (glow)"), (7, 1.0, "lights")):
                traces.append(
                    _scatter3d(
                        p,
                        mode="markers",
                        name=name,
                        showlegend=opacity == 1.0,
                        marker=dict(size=size, color=style.LIGHT, opacity=opacity, line=dict(width=0)),
                        hovertext=[f"light {k}, intensity {x.intensity:g}" for k, x in enumerate(s.lights)],
                        hoverinfo="text",
                    )
                )
        return traces

    def _rings(self, rings: np.ndarray, color: str, name: str, width: int) -> list:
        """One Scatter3d of closed rings (N, P, 3), each one polyline; kept when empty, so that every frame
        has the same traces."""
        closed = np.concatenate([rings, rings[:, :1]], axis=1)
        out: list[list] = [[], [], []]
        for ring in closed:
            for d in range(3):
                out[d] += [*ring[:, d], None]
        return [
            _scatter3d(
                out,
                mode="lines",
                name=name,
                line=dict(color=color, width=width),
                hoverinfo="skip",
            )
        ]

    def static(self, box: np.ndarray) -> list:
        s = self.s
        traces = [
            _scatter3d(
                s.com,
                mode="lines",
                line=dict(color=style.PATH, width=4),
                name="trajectory (centre of mass)",
                hoverinfo="skip",
                showlegend=s.n_frames > 1,
            )
        ]
        for k, path in enumerate(s.light_paths()):
            if s.lights[k].path is not None:
                traces.append(
                    _scatter3d(
                        path,
                        mode="lines",
                        line=dict(color=style.LIGHT, width=3, dash="dot"),
                        name="light path",
                        showlegend=k == 0,
                        hoverinfo="skip",
                    )
                )
        if s.obstacles:
            corners = s.obstacle_corners()
            v = corners.reshape(-1, 3)
            tri, _, _ = _faces_triangles(len(corners))
            traces.append(
                _trace(
                    "mesh3d",
                    x=v[:, 0],
                    y=v[:, 1],
                    z=v[:, 2],
                    i=tri[:, 0],
                    j=tri[:, 1],
                    k=tri[:, 2],
                    color=style.OBSTACLE,
                    opacity=0.45,
                    flatshading=True,
                    name="obstacles",
                    showlegend=True,
                    hoverinfo="name",
                )
            )
        if s.seabed_z is not None and box[0, 2] <= s.seabed_z:  # in view: the legend names only what it shows
            (x0, y0, _), (x1, y1, _) = box
            traces.append(
                _trace(
                    "mesh3d",
                    x=[x0, x1, x1, x0],
                    y=[y0, y0, y1, y1],
                    z=[s.seabed_z] * 4,
                    i=[0, 0],
                    j=[1, 2],
                    k=[2, 3],
                    color=style.SEABED,
                    opacity=0.7,
                    name="seabed",
                    showlegend=True,
                    hoverinfo="name",
                    flatshading=True,
                )
            )
        return traces


def _robot_size(scene: Scene) -> float:
    return float(np.ptp(scene.corners(0).reshape(-1, 3), axis=0).max())


def _scene_box(scene: Scene) -> np.ndarray:
    """The box holding every frame, the lights and obstacles, and the seabed when the robot comes within
    its own size of it (a seabed far below would squash the robot to the top of the view)."""
    lo, hi = scene.bounds(seabed=False)
    if scene.seabed_z is not None and lo[2] - scene.seabed_z < _robot_size(scene):
        lo[2] = min(lo[2], scene.seabed_z)
    pad = 0.6 * scene.sides.max()
    return np.array([lo - pad, hi + pad])


def _follow_half(scene: Scene) -> float:
    """Half the side of the cube that follows the robot: its largest extent from its centre of mass over
    the episode, plus a module and a half."""
    reach = max(float(np.abs(scene.corners(i).reshape(-1, 3) - scene.com[i]).max()) for i in range(scene.n_frames))
    return reach + 1.5 * float(scene.sides.max())


def _follow_box(scene: Scene, i: int, half: float) -> np.ndarray:
    return np.array([scene.com[i] - half, scene.com[i] + half])


def _ranges(box: np.ndarray) -> dict:
    return {
        f"{a}axis": dict(range=[round(float(box[0, k]), 4), round(float(box[1, k]), 4)]) for k, a in enumerate("xyz")
    }


def _caption(scene: Scene, i: int, title: str) -> str:
    """The title, with the latest dock, undock or break under it in runs that had one."""
    event = scene.last_event(i) if scene.events else ""
    return f"{title}<br><sub>{event}</sub>" if event else title


def _frame_layout(scene: Scene, i: int, follow: bool, half, title: str) -> dict:
    """What a frame changes in the layout: the box that follows the robot, the caption of the last event."""
    layout: dict[str, Any] = {}
    if follow:
        layout["scene"] = _ranges(_follow_box(scene, i, half))
    if scene.events:
        layout["title"] = dict(text=_caption(scene, i, title), x=0.02, font=dict(size=14))
    return {"layout": layout} if layout else {}


CONTROLS = 0.18  # below the 3D box: the slider and the buttons
LEGEND = 0.8  # right of the 3D box: the legend


def figure(
    scene: Scene,
    start: int = 0,
    labels: bool | None = None,
    speed: float = 1.0,
    follow: bool = False,
    title: str | None = None,
) -> dict:
    """The plotly figure of a Scene as a dict (plotly.graph_objects.Figure(it) to edit it), showing frame
    `start` first; its frames play at `speed` x real time. labels: face numbers shown at first (None: for
    robots of up to 3 modules; they crowd larger ones); follow: the box follows the robot; title: the line
    over the view (default: modules and oscillators)."""
    if not 0 <= start < scene.n_frames:
        raise ValueError(f"start frame {start} is outside 0..{scene.n_frames - 1}")
    if not speed > 0:
        raise ValueError(f"speed must be positive, got {speed!r}")
    b = _Builder(scene, len(scene.sides) <= 3 if labels is None else labels)
    whole = _scene_box(scene)
    static = b.static(whole)
    moving = list(range(len(static), len(static) + len(b.dynamic(0))))
    fig: dict[str, Any] = dict(data=static + b.dynamic(start), layout={}, frames=[])
    half = _follow_half(scene) if follow else None
    box = _follow_box(scene, start, half) if half is not None else whole
    span = box[1] - box[0]
    robot = scene.robot
    title = (title or f"{len(robot.modules)} modules, {len(b.osc_joints)} oscillators") + (
        f" (status {scene.status})" if scene.status != "ok" else ""
    )
    axes = _ranges(box)
    for a in "xyz":
        axes[f"{a}axis"]["title"] = f"{a} [m]"
    # The box fills the view from the same corner whether it follows the robot or holds the whole scene.
    camera = dict(center=dict(x=0, y=0, z=0), eye=dict(x=1.1, y=-1.4, z=0.9) if follow else dict(x=0.95, y=-1.2, z=0.8))
    fig["layout"].update(
        title=dict(text=_caption(scene, start, title), x=0.02, font=dict(size=14)),
        margin=dict(l=0, r=0, t=40, b=0),
        paper_bgcolor="white",
        legend=dict(x=LEGEND + 0.01, y=0.95, xanchor="left", yanchor="top", font=dict(size=11)),
        scene=dict(
            aspectmode="manual",
            aspectratio=dict(zip("xyz", span / span.max())),
            domain=dict(x=[0, LEGEND], y=[CONTROLS, 1]),
            camera=camera,
            **axes,
        ),
    )
    if scene.n_frames > 1:
        ms = _frame_ms(scene, speed)
        names = [f"{t:.2f}" for t in scene.t]
        data = _changing_only([b.dynamic(i) for i in range(scene.n_frames)])
        fig["frames"] = [
            dict(data=data[i], traces=moving, name=names[i], **_frame_layout(scene, i, follow, half, title))
            for i in range(scene.n_frames)
        ]
        play = dict(
            frame=dict(duration=ms, redraw=True), transition=dict(duration=0), fromcurrent=True, mode="immediate"
        )
        fig["layout"].update(
            updatemenus=[
                dict(
                    type="buttons",
                    direction="left",
                    x=0.02,
                    y=0.02,
                    xanchor="left",
                    yanchor="bottom",
                    pad=dict(r=10, t=10),
                    showactive=False,
                    buttons=[
                        dict(label="▶ play", method="animate", args=[None, play]),
                        dict(
                            label="❚❚ pause",
                            method="animate",
                            args=[
                                [None],
                                dict(
                                    frame=dict(duration=0, redraw=False), mode="immediate", transition=dict(duration=0)
                                ),
                            ],
                        ),
                    ],
                )
            ],
            sliders=[
                dict(
                    active=start,
                    x=0.2,
                    y=0.02,
                    len=0.75,
                    yanchor="bottom",
                    currentvalue=dict(prefix="t = ", suffix=" s", font=dict(color="#333")),
                    pad=dict(t=10),
                    font=dict(color="rgba(0,0,0,0)"),  # one tick label per frame is unreadable
                    steps=[
                        dict(
                            method="animate",
                            label=n,
                            args=[
                                [n],
                                dict(
                                    mode="immediate", frame=dict(duration=0, redraw=True), transition=dict(duration=0)
                                ),
                            ],
                        )
                        for n in names
                    ],
                )
            ],
        )
    return fig


def _changing_only(frames: list[list[dict]]) -> list[list[dict]]:
    """The frames' traces without the attributes that are the same in every frame: the figure's own traces
    hold those, and plotly merges a frame's data into them."""
    first = frames[0]
    same = [
        {key for key, value in trace.items() if key != "type" and all(f[t].get(key) == value for f in frames[1:])}
        for t, trace in enumerate(first)
    ]
    return [[{k: v for k, v in trace.items() if k not in same[t]} for t, trace in enumerate(f)] for f in frames]


def _frame_ms(scene: Scene, speed: float) -> int:
    """Milliseconds per frame for `speed` x real time (browsers redraw no faster than about 50 per s)."""
    if scene.n_frames < 2:
        return 100
    return max(20, int(1000 * float(np.median(np.diff(scene.t))) / speed))


class View:
    """A 3D view: shows itself inline in Jupyter, or saves as one HTML file that works offline."""

    def __init__(
        self,
        scene: Scene,
        start: int = 0,
        labels: bool | None = None,
        speed: float = 1.0,
        autoplay: bool = True,
        follow: bool = False,
        title: str | None = None,
    ):
        self.scene = scene
        self.frame_ms = _frame_ms(scene, speed)
        self.figure = figure(scene, start, labels, speed, follow, title)
        self.autoplay = bool(autoplay) and scene.n_frames > 1

    def to_html(self, full_html: bool = True) -> str:
        pio = require("plotly.io", "plotly")
        return pio.to_html(
            self.figure,
            validate=False,
            include_plotlyjs=True,
            full_html=full_html,
            auto_play=self.autoplay,
            animation_opts=dict(
                frame=dict(duration=self.frame_ms, redraw=True), transition=dict(duration=0), fromcurrent=True
            ),
            default_height="100vh" if full_html else "600px",
            default_width="100%",
            config=dict(displaylogo=False),
        )

    def save_html(self, path):
        """Write the page to `path` (atomically); returns the path."""
        path = write_text_atomic(path, self.to_html())
        os.chmod(path, 0o644)  # a page to share: readable by all, not the temp file's private mode
        return path

    def _repr_html_(self) -> str:
        return self.to_html(full_html=False)

    def __repr__(self) -> str:
        return f"View({len(self.scene.sides)} modules, {self.scene.n_frames} frames)"


def _frame_at(scene: Scene, t) -> int:
    if t is None:
        return 0
    return int(np.argmin(np.abs(scene.t - float(t))))


def _in_notebook() -> bool:
    """True under a Jupyter-like kernel, where a returned View is drawn; a script or the terminal IPython
    draws nothing."""
    ipython = sys.modules.get("IPython")
    shell = ipython.get_ipython() if ipython is not None else None
    return shell is not None and type(shell).__name__ != "TerminalInteractiveShell"


def show(obj, **options) -> View:
    """A View of a Robot (as placed) or a Trajectory (animated), drawn inline in Jupyter (options: see
    view). Outside a notebook nothing can draw it: a warning says to save the page with save_html."""
    if not _in_notebook():
        warnings.warn(
            "neubot.viz.show draws inline in Jupyter only; in a script or a terminal, write the view to a page "
            "and open it in a browser: neubot.viz.save_html(obj, 'view.html')",
            stacklevel=2,
        )
    return view(obj, **options)


def view(
    obj,
    t=None,
    labels: bool | None = None,
    speed: float = 1.0,
    autoplay: bool = True,
    max_frames: int = MAX_FRAMES,
    settings=None,
    follow: bool | None = None,
    title: str | None = None,
) -> View:
    """A View of a Robot (as placed) or a Trajectory (animated). t: the time shown first (default the start);
    labels: face numbers visible at first (a click on the legend toggles them; None: for robots of up to 3
    modules); speed: x real time; follow: the box follows the robot (False: it holds the whole path; None,
    the default: it follows only a robot that swims more than FOLLOW_BEYOND robot sizes, in an episode
    without lights or obstacles, which a box on the robot would leave out); title: the line over the view
    (default: modules and oscillators, and for a trajectory its speeds over the time shown)."""
    if isinstance(obj, Robot):
        scene = Scene.from_robot(obj, settings)
    elif isinstance(obj, Trajectory):
        scene = Scene.from_trajectory(obj, max_frames=max_frames)
        if title is None:
            title = (
                f"{len(scene.sides)} modules, {len(scene.oscillators)} oscillators: "
                f"{obj.horizontal_speed_m_per_min:.2f} m/min horizontal, {obj.speed_m_per_min:.2f} net 3-D "
                f"over the {obj.duration:.0f} s shown"
            )
    else:
        raise TypeError(f"can show a neubot Robot or Trajectory, not {type(obj).__name__}")
    if follow is None:
        box = _scene_box(scene)
        far = float((box[1] - box[0]).max()) > FOLLOW_BEYOND * _robot_size(scene)
        follow = far and not (scene.lights or scene.obstacles)
    return View(
        scene, start=_frame_at(scene, t), labels=labels, speed=speed, autoplay=autoplay, follow=follow, title=title
    )


def save_html(obj, path, **options) -> Path:
    """One HTML file that shows a Robot or plays a Trajectory in any browser, offline (options as view);
    returns its path."""
    return view(obj, **options).save_html(path)
