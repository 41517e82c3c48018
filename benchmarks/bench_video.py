"""Time to write a film (issue 20, item 14): 100 frames of a 9-module snake as a GIF and as an MP4, and
the best robot's page (best.html): its size and build time. Also times the old way of drawing a frame,
the whole 3D figure each time, in the same run. Times are wall times on this machine (rendering runs in
this process). Run: python benchmarks/bench_video.py"""

import tempfile
import time
from importlib.metadata import version
from pathlib import Path

import numpy as np
import record

import neubot as nb
from neubot import viz
from neubot.viz.render3d import Film
from neubot.viz.scene import Scene

FRAMES = 100
FPS = 10


def whole_figure_frames(scene: Scene, indices) -> float:
    """Seconds to draw `indices` by redrawing the whole figure per frame (how save_video drew before)."""
    film = Film(scene, title="whole figure per frame")
    for artist in film.drawing.moving:
        artist.set_animated(False)
    t0 = time.perf_counter()
    for i in indices:
        film.drawing.update(int(i))
        film.canvas.draw()
        np.asarray(film.canvas.buffer_rgba())
    return time.perf_counter() - t0


def main():
    robot = nb.structures.snake(9).with_controller(nb.SineController())
    step = 0.25  # one sample per frame, at 2.5x real time: the films neubot evolve writes (FILM_SAMPLE)
    traj = nb.simulate(robot, duration=step * (FRAMES - 1), sample_every=step)
    print(
        f"neubot {nb.__version__}, matplotlib {version('matplotlib')}, Pillow {version('pillow')}, "
        f"plotly {version('plotly')}, imageio-ffmpeg {version('imageio-ffmpeg')}; {record.machine()}"
    )
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for suffix in (".gif", ".mp4"):
            path = Path(tmp) / f"film{suffix}"
            t0 = time.perf_counter()
            viz.save_video(traj, path, fps=FPS, speed=step * FPS, title="a 9-module sine snake")
            seconds = time.perf_counter() - t0
            print(f"{suffix[1:]}: {FRAMES} frames in {seconds:.2f} s ({path.stat().st_size / 1e6:.2f} MB)")
            rows += [
                (f"{suffix[1:]} seconds for {FRAMES} frames", seconds, "s"),
                (f"{suffix[1:]} size", path.stat().st_size / 1e6, "MB"),
            ]
        t0 = time.perf_counter()
        page = viz.save_html(traj, Path(tmp) / "best.html")
        seconds = time.perf_counter() - t0
        import plotly

        js = (Path(plotly.__file__).parent / "package_data" / "plotly.min.js").stat().st_size / 1e6
        size = page.stat().st_size / 1e6
        print(f"html: {FRAMES} frames in {seconds:.2f} s, {size:.2f} MB of which plotly.js {js:.2f} MB")
        rows += [("html seconds", seconds, "s"), ("html size", size, "MB"), ("html plotly.js", js, "MB")]
    old = whole_figure_frames(Scene.from_trajectory(traj), range(FRAMES))
    print(f"drawing the whole figure per frame (before): {FRAMES} frames in {old:.2f} s, without writing them")
    rows.append((f"whole-figure drawing of {FRAMES} frames", old, "s"))
    record.write("bench_video", rows)


if __name__ == "__main__":
    main()
