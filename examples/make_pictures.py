"""Make the pictures of the README tour (docs/tour.md) with the package itself.

    python examples/make_pictures.py [out_dir]      # default: docs/images next to this repo's README

Each picture re-creates a figure of the thesis. The 3D viewer's picture needs Chromium (skipped without).
Takes about half a minute.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

import neubot as nb
from neubot.viz import browser, plots

DRIVE = 1.0  # tonic drive of the ch. 9 oscillator pictures
DT = 0.0025  # the network's default step
EVERY = 4  # keep one sample in 4: 100 samples per second


def save(fig, out: Path, name: str) -> None:
    fig.savefig(out / name, dpi=100)
    print(f"  {name}")


def oscillator_pictures(out: Path) -> None:
    net = nb.oscillators.thesis_best()
    act = net.simulate(DRIVE, 10.0, dt=DT, every=EVERY)
    t = np.arange(len(act)) * DT * EVERY
    late = t >= 8.0  # past the start-up transient
    save(
        plots.oscillator_activity(act[late], t=t[late], title="Table 9.3 oscillator, BS = 1"),
        out,
        "fig9_2_oscillator_activity.png",
    )
    rng = np.random.default_rng(3)
    runs = [net.simulate(DRIVE, 6.0, dt=DT, every=EVERY, initial=rng.uniform(-1, 1, 8)) for _ in range(3)]
    save(plots.limit_cycle(runs, title="three starts, one limit cycle (BS = 1)"), out, "fig9_3_limit_cycle.png")
    sweep = nb.oscillators.drive_sweep(net, levels=np.round(np.arange(0.0, 2.41, 0.1), 2))
    save(plots.frequency_vs_drive(sweep, titles=["Table 9.3 oscillator"]), out, "fig9_4_frequency_vs_drive.png")


def structure_pictures(out: Path) -> None:
    save(plots.face_numbering(), out, "fig11_2_face_numbering.png")
    from matplotlib.figure import Figure

    fig = Figure(figsize=(15, 5), layout="constrained")
    for ax, name in zip(fig.subplots(1, 3), ("snake", "tetrapod", "arrow")):
        robot = nb.structures.STRUCTURES[name]()
        plots.morphology(
            robot, ax=ax, title=f"{name}: {len(robot.actuated_joints)} oscillators, {len(robot.links)} links"
        )
    save(fig, out, "fig10_2_oscillator_placement.png")


def swimming_pictures(out: Path) -> None:
    snake = nb.structures.snake(6)
    traj = nb.simulate(snake.with_controller(nb.SineController()), duration=20.0, sample_every=0.1)
    save(
        plots.trajectory_views(traj, modules=True, title="sine-driven snake, 20 s"), out, "fig10_3_snake_trajectory.png"
    )
    traj.after(10.0).save_video(out / "snake.gif", fps=8, speed=2.0, size=(4.8, 3.6), dpi=80)
    print("  snake.gif")
    # A CPG on the snake (ch. 10): genes drawn at random, not evolved; the outputs are what Fig. 10.6 plots.
    genome = nb.CpgRobotGenome(snake, max_range=5, duration=10.0, sample_every=0.02)
    cpg = genome.simulate(genome.random(np.random.default_rng(4)))
    save(
        plots.neural_outputs(cpg, title="CPG of the snake (random genes): oscillator outputs"),
        out,
        "fig10_6_neural_outputs.png",
    )
    if browser.find_browser() is None:
        print("  (no Chromium: skipping the viewer's picture)")
        return
    html = out / "snake_view.html"
    traj.after(15.0).show(t=traj.t[-1], autoplay=False).save_html(html)  # the last 5 s: a closer view
    try:
        png = browser.screenshot(html, out / "viewer_snake.png", size=(1000, 700))
    finally:
        html.unlink()
    from PIL import Image, ImageOps

    with Image.open(png) as im:  # headless Chromium's viewport is shorter than its window: trim the blank
        shot = im.convert("RGB")
    ImageOps.expand(shot.crop(ImageOps.invert(shot).getbbox()), border=10, fill="white").save(png)
    print("  viewer_snake.png")


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[1] / "docs" / "images"
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    print(f"pictures in {out}")
    oscillator_pictures(out)
    structure_pictures(out)
    swimming_pictures(out)
    print(f"done in {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
