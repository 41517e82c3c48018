"""A trajectory as a video file: GIF (Pillow) or MP4 (ffmpeg: imageio-ffmpeg's binary, or the system's)."""

from __future__ import annotations

import itertools
import os
import shutil
import subprocess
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


def frame_indices(t: np.ndarray, fps: int, speed: float) -> np.ndarray:
    """The sample shown in each video frame: the nearest to each frame's time, at `speed` x real time."""
    times = np.arange(t[0], t[-1] + 1e-9, speed / fps)
    idx = np.clip(np.searchsorted(t, times), 1, len(t) - 1)
    nearer_left = times - t[idx - 1] < t[idx] - times
    return np.where(nearer_left, idx - 1, idx)


def save_video(
    trajectory, path, fps: int = 20, speed: float = 1.0, size=(6.4, 4.8), dpi: int = 100, title: str | None = None
):
    """Write `trajectory` as a video, the format chosen by the extension of `path` (.gif or .mp4).

    speed: x real time; each frame shows the sample nearest its time, so simulate with sample_every at most
    speed / fps for smooth motion (a GA's 1 s samples make a jerky film). title: a line over every frame
    (e.g. the run, its speed and modules); each frame also gives its time. Red dots are the actuated joints.
    The file appears whole or not at all.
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
    from neubot.viz.render3d import Film

    film = Film(scene, size, dpi, title)
    indices = frame_indices(scene.t, int(fps), speed) if scene.n_frames > 1 else [0]
    frames = (film.frame(int(i)) for i in indices)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=suffix, dir=path.parent)
    os.close(fd)
    try:
        (_write_gif if suffix == ".gif" else _write_mp4)(frames, tmp, int(fps))
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path


def _write_gif(frames, path: str, fps: int) -> None:
    """One palette for the whole film, the first frame's (median cut, 256 colours), every frame mapped to it
    without dithering: quantizing each frame on its own cost a third of the time and made the colours
    flicker between frames."""
    from PIL import Image

    first = Image.fromarray(next(frames))
    palette = first.quantize(colors=256, method=Image.Quantize.MEDIANCUT)
    images = [first.quantize(palette=palette, dither=Image.Dither.NONE)]
    images += [Image.fromarray(f).quantize(palette=palette, dither=Image.Dither.NONE) for f in frames]
    images[0].save(path, format="GIF", save_all=True, append_images=images[1:], duration=1000 / fps, loop=0)


def _write_mp4(frames, path: str, fps: int) -> None:
    """Raw RGB frames piped to ffmpeg; yuv420p and even frame sizes are what browsers and phones play."""
    first = next(frames)
    height, width, _ = first.shape
    command = [
        _ffmpeg(), "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{width}x{height}",
        "-r", str(fps), "-i", "-", "-c:v", "libx264", "-pix_fmt", "yuv420p",
        "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-f", "mp4", path,
    ]  # fmt: skip
    with tempfile.TemporaryFile() as errors:
        process = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=errors)
        pipe = process.stdin
        assert pipe is not None  # stdin=PIPE
        try:
            for frame in itertools.chain([first], frames):
                pipe.write(frame.tobytes())
        except BrokenPipeError:
            pass  # ffmpeg stopped: its message is read below
        finally:
            pipe.close()
            code = process.wait()
        if code != 0:
            errors.seek(0)
            raise RuntimeError(f"ffmpeg failed (exit {code}): {errors.read().decode(errors='replace').strip()}")
