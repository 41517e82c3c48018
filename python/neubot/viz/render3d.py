"""A Scene frame drawn with matplotlib's 3D axes: for videos and still pictures (no browser needed)."""

from __future__ import annotations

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
    """The artists of one 3D axes showing a Scene; `update(i)` moves them to frame i."""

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
        ax.set(xlim=box[:, 0], ylim=box[:, 1], zlim=box[:, 2], xlabel="x [m]", ylabel="y [m]", zlabel="z [m]")
        ax.set_box_aspect(box[1] - box[0], zoom=1.15)  # mplot3d's default leaves wide margins
        ax.view_init(elev=25, azim=-60)
        self.update(0)

    def _faces(self, i: int) -> np.ndarray:
        return self.scene.corners(i)[:, FACE_CORNERS].reshape(-1, 4, 3)

    def update(self, i: int) -> None:
        self.polys.set_verts(self._faces(i))
        self.dot.set_data_3d(*self.scene.com[i : i + 1].T)
        if self.title:
            self.ax.set_title(f"t = {self.scene.t[i]:.2f} s", loc="left", fontsize=10)
