"""A Scene frame drawn with matplotlib's 3D axes: for videos and still pictures (no browser needed)."""

from __future__ import annotations

import textwrap

import numpy as np

from neubot.viz import style
from neubot.viz.scene import FACE_CORNERS, Scene


def view_box(scene: Scene) -> np.ndarray:
    """(2, 3) limits framing the robot over the whole scene, with the seabed if it is close enough to matter
    (a seabed far below would shrink the robot to a dot)."""
    lo, hi = scene.bounds(seabed=False)
    size = float(np.ptp(scene.corners(0).reshape(-1, 3), axis=0).max())  # the robot's, not its path's
    if scene.seabed_z is not None and lo[2] - scene.seabed_z < size:
        lo[2] = scene.seabed_z
    mid, half = (lo + hi) / 2, (hi - lo) / 2 + 0.3 * scene.sides.max()
    half = np.maximum(half, 0.25 * half.max())  # keep a flat motion readable in 3D
    return np.array([mid - half, mid + half])


class Drawing:
    """The artists of one 3D axes showing a Scene; `update(i)` moves them to frame i.

    The modules, the joints, the centre-of-mass dot and the time caption are the `moving` artists; the
    axes, the seabed and the path never change, which is what lets a film draw them once (Film)."""

    def __init__(self, ax, scene: Scene, path: bool = True, title: bool = True):
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        self.ax, self.scene, self.title = ax, scene, title
        m = len(scene.sides)
        colors = np.full((m, 6), style.MODULE, dtype=object)
        colors[0] = style.ROOT
        colors[:, 0] = style.FACE0
        self.polys = Poly3DCollection(self._faces(0), facecolors=colors.ravel(), edgecolors=style.EDGE, linewidths=0.6)
        ax.add_collection3d(self.polys)
        box = view_box(scene)
        if scene.seabed_z is not None and box[0, 2] <= scene.seabed_z:
            (x0, y0, _), (x1, y1, _) = box
            z = scene.seabed_z
            ax.add_collection3d(
                Poly3DCollection(
                    [[(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)]], facecolors=style.SEABED, alpha=0.5
                )
            )
        if path and scene.n_frames > 1:
            ax.plot(*scene.com.T, color=style.PATH, lw=1.5, label="centre of mass")
        (self.dot,) = ax.plot(*scene.com[0], "o", color=style.PATH, ms=3)
        # Red dots: the actuated joints, each carrying an oscillator (as the 2D diagrams' red discs).
        self.actuated = np.array(scene.oscillators, dtype=int)
        (self.joints,) = ax.plot([], [], [], "o", color=style.ACTUATED, ms=4, mec="white", mew=0.5)
        self.caption = ax.text2D(0.0, 1.0, "", transform=ax.transAxes, fontsize=10, va="top")
        ax.set(xlim=box[:, 0], ylim=box[:, 1], zlim=box[:, 2], xlabel="x [m]", ylabel="y [m]", zlabel="z [m]")
        ax.set_box_aspect(box[1] - box[0], zoom=0.95)  # below 1: room for the tick labels and axis names
        ax.view_init(elev=25, azim=-60)
        self.moving = (self.polys, self.joints, self.dot, self.caption)
        self.update(0)

    def _faces(self, i: int) -> np.ndarray:
        return self.scene.corners(i)[:, FACE_CORNERS].reshape(-1, 4, 3)

    def update(self, i: int) -> None:
        self.polys.set_verts(self._faces(i))
        self.dot.set_data_3d(*self.scene.com[i : i + 1].T)
        self.joints.set_data_3d(*self.scene.joint_points(i)[self.actuated].reshape(-1, 3).T)
        if self.title:
            self.caption.set_text(f"t = {self.scene.t[i]:.2f} s")


class Film:
    """The frames of a Scene as RGB arrays, fast: the still part of the picture (axes, seabed, path, the
    title) is drawn once and each frame draws only the moving artists over a copy of it. Rebuilding the
    whole 3D figure per frame spent two thirds of its time on tick labels that never change."""

    def __init__(self, scene: Scene, size=(6.4, 4.8), dpi: int = 100, title: str | None = None):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.figure = Figure(figsize=size, dpi=dpi)
        self.canvas = FigureCanvasAgg(self.figure)
        self.figure.subplots_adjust(left=0.02, right=0.9, bottom=0.04, top=0.9 if title else 0.95)
        if title:  # wrapped: a run's name, speeds and fitness can be wider than the frame
            self.figure.suptitle(textwrap.fill(title, width=int(11 * size[0])), fontsize=10)
        self.drawing = Drawing(self.figure.add_subplot(projection="3d"), scene)
        for artist in self.drawing.moving:
            artist.set_animated(True)  # left out of the full draw below
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(self.figure.bbox)

    def frame(self, i: int) -> np.ndarray:
        """(height, width, 3) uint8 picture of frame i."""
        self.drawing.update(i)
        self.canvas.restore_region(self.background)
        renderer = self.canvas.get_renderer()
        self.drawing.polys.do_3d_projection()  # what the axes' own draw does for its collections
        for artist in self.drawing.moving:
            artist.draw(renderer)
        return np.asarray(self.canvas.buffer_rgba())[..., :3].copy()
