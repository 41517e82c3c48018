"""A trajectory as a video file: GIF (Pillow) or MP4 (ffmpeg: imageio-ffmpeg's binary, or the system's)."""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

import numpy as np

from neubot.viz._deps import require
from neubot.viz.scene import Scene

FORMATS = (".gif", ".mp4")


def _ffmpeg() -> str:
    try:
        import imageio_ffmpeg

        return imageio_ffmpeg.get_ffmpeg_exe()
    except (ImportError, RuntimeError):
        path = shutil.which("ffmpeg")
        if path is None:
            raise RuntimeError(
                "MP4 needs ffmpeg: pip install 'neubot[viz]' (imageio-ffmpeg) or install ffmpeg"
            ) from None
        return path


def _writer(suffix: str, fps: int):
    animation = require("matplotlib.animation", "matplotlib")
    if suffix == ".gif":
        return animation.PillowWriter(fps=fps)
    import matplotlib

    matplotlib.rcParams["animation.ffmpeg_path"] = _ffmpeg()
    # yuv420p and even frame sizes: what browsers and phone players accept.
    return animation.FFMpegWriter(
        fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"]
    )


def frame_indices(t: np.ndarray, fps: int, speed: float) -> np.ndarray:
    """The sample shown in each video frame: the nearest to each frame's time, at `speed` x real time."""
    times = np.arange(t[0], t[-1] + 1e-9, speed / fps)
    idx = np.clip(np.searchsorted(t, times), 1, len(t) - 1)
    nearer_left = times - t[idx - 1] < t[idx] - times
    return np.where(nearer_left, idx - 1, idx)


def save_video(trajectory, path, fps: int = 20, speed: float = 1.0, size=(6.4, 4.8), dpi: int = 100):
    """Write `trajectory` as a video, the format chosen by the extension of `path` (.gif or .mp4).

    speed: x real time; each frame shows the sample nearest its time, so simulate with sample_every at most
    speed / fps for smooth motion (a GA's 1 s samples make a jerky film). The file appears whole or not at
    all.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise ValueError(f"{path}: unknown video format {suffix or '(no extension)'!r}; use one of {FORMATS}")
    if not (isinstance(fps, (int, np.integer)) and fps > 0):
        raise ValueError(f"fps must be a positive integer, got {fps!r}")
    if not speed > 0:
        raise ValueError(f"speed must be positive, got {speed!r}")
    scene = Scene.from_trajectory(trajectory)
    require("matplotlib", "matplotlib")
    from matplotlib.figure import Figure

    from neubot.viz.render3d import Drawing

    fig = Figure(figsize=size, dpi=dpi)
    fig.subplots_adjust(left=0, right=0.92, bottom=0.03, top=0.94)
    drawing = Drawing(fig.add_subplot(projection="3d"), scene)
    writer = _writer(suffix, int(fps))
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=suffix, dir=path.parent)
    os.close(fd)
    try:
        with writer.saving(fig, tmp, dpi):
            for i in frame_indices(scene.t, int(fps), speed) if scene.n_frames > 1 else [0]:
                drawing.update(int(i))
                writer.grab_frame()
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path
