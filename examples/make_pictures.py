"""Make the pictures of the README tour (docs/tour.md) with the package itself.

    python examples/make_pictures.py [out_dir]      # default: docs/images next to this repo's README

Each picture re-creates a figure of the thesis. The 3D viewer's pictures need Chromium (skipped without).
Takes about a minute on one core.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

import neubot as nb
from neubot.viz import browser, plots

DRIVE = 1.0    # tonic drive of the ch. 9 oscillator pictures
DT = 0.0025    # the network's default step
EVERY = 4      # keep one sample in 4: 100 samples per second


def save(fig, out: Path, name: str) -> None:
    fig.savefig(out / name, dpi=110)
    print(f"  {name}")


def oscillator_pictures(out: Path) -> None:
    net = nb.oscillators.thesis_best()
    act = net.simulate(DRIVE, 10.0, dt=DT, every=EVERY)
    t = np.arange(len(act)) * DT * EVERY
    late = t >= 8.0  # past the start-up transient
    save(plots.oscillator_activity(act[late], t=t[late], title="Table 9.3 oscillator, BS = 1"), out,
         "fig9_2_oscillator_activity.png")
    rng = np.random.default_rng(3)
    runs = [net.simulate(DRIVE, 6.0, dt=DT, every=EVERY, initial=rng.uniform(-1, 1, 8)) for _ in range(3)]
    save(plots.limit_cycle(runs, title="three starts, one limit cycle (BS = 1)"), out, "fig9_3_limit_cycle.png")
    sweep = nb.oscillators.drive_sweep(net, levels=np.round(np.arange(0.0, 2.41, 0.1), 2))
    save(plots.frequency_vs_drive(sweep, titles=["Table 9.3 oscillator"]), out, "fig9_4_frequency_vs_drive.png")


def robot_pictures(out: Path) -> None:
    snake = nb.structures.snake(6)
    save(plots.face_numbering(), out, "fig11_2_face_numbering.png")
    save(plots.morphology(snake), out, "fig10_2_snake_morphology.png")
    traj = nb.simulate(snake.with_controller(nb.SineController()), duration=20.0, sample_every=0.1)
    save(plots.trajectory_views(traj, modules=True), out, "fig10_3_snake_trajectory.png")
    save(plots.robot_3d(traj), out, "snake_3d.png")
    if browser.find_browser() is None:
        print("  (no Chromium: skipping the viewer's pictures)")
        return
    html = out / "snake_view.html"
    traj.show(t=traj.t[-1], autoplay=False).save_html(html)
    browser.screenshot(html, out / "viewer_snake.png", size=(1000, 700))
    html.unlink()
    print("  viewer_snake.png")


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[1] / "docs" / "images"
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    print(f"pictures in {out}")
    oscillator_pictures(out)
    robot_pictures(out)
    print(f"done in {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
