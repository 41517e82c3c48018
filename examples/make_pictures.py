"""Make the pictures of the README tour (docs/tour.md) with the package itself.

    python examples/make_pictures.py [out_dir]      # default: docs/images next to this repo's README

Each picture re-creates a figure of the thesis. The 3D viewer's picture needs Chromium (skipped without).
Takes about half a minute (the drive transition of docs/steering.md included).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

import neubot as nb
from neubot.viz import browser, plots, save_video, view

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
    save_video(traj.after(10.0), out / "snake.gif", fps=8, speed=2.0, size=(4.8, 3.6), dpi=80)
    print("  snake.gif")
    # A CPG on the snake (ch. 10): genes drawn at random, not evolved; the outputs are what Fig. 10.6 plots.
    genome = nb.CpgRobotGenome(snake, max_range=5)
    cpg = nb.Task(duration=10.0, sample_every=0.02).simulate(genome.decode(genome.random(np.random.default_rng(4))))
    save(
        plots.neural_outputs(cpg, title="CPG of the snake (random genes): oscillator outputs"),
        out,
        "fig10_6_neural_outputs.png",
    )
    if browser.find_browser() is None:
        print("  (no Chromium: skipping the viewer's picture)")
        return
    html = out / "snake_view.html"
    view(traj.after(15.0), t=traj.t[-1], autoplay=False, follow=True).save_html(html)  # the last 5 s: a closer view
    try:
        png = browser.screenshot(html, out / "viewer_snake.png", size=(1000, 700))
    finally:
        html.unlink()
    from PIL import Image, ImageOps

    with Image.open(png) as im:  # headless Chromium's viewport is shorter than its window: trim the blank
        shot = im.convert("RGB")
    ImageOps.expand(shot.crop(ImageOps.invert(shot).getbbox()), border=10, fill="white").save(png)
    print("  viewer_snake.png")


def drive_transition_picture(out: Path) -> None:
    """Issue 12: a drive that follows a light sensor bends the rhythm without a jump. A 2-module robot holds
    still (setpoint gain 0) while its CPG runs; BS = 0.85 + 0.3 x the reading of a light sensor on its head.
    Left: a light coming nearer so that the reading ramps 0 -> 1 from 5 to 25 s (BS 0.85 -> 1.15). Right:
    a light switched on at once at 10 s (BS 0.85 -> 1.15 in one step)."""
    from dataclasses import replace

    from matplotlib.figure import Figure

    robot = nb.structures.snake(2)
    robot.add_sensor(0, 0, "light")  # +x of module 0
    genome = nb.CpgRobotGenome(robot, feedback=True)
    cpg = genome.decode(genome.random(np.random.default_rng(0))).controller
    cpg = replace(cpg, drive=(0.85, 0.85), feedback=(0.3, 0.3), feedback_normalise=False, gain=0.0, offsets=(0.0,))
    robot = robot.with_controller(cpg)
    face = np.add(robot.modules[0].position, (robot.modules[0].side / 2, 0, 0))
    ramp = np.linspace(5.0, 25.0, 81)  # reading I / d^2 = (t - 5) / 20: the light at d = 1 / sqrt(reading)
    reading = np.maximum((ramp - 5.0) / 20.0, 1e-4)
    nearing = nb.Light(path=[(t, face[0] + 1 / np.sqrt(x), face[1], face[2]) for t, x in zip(ramp, reading)])
    far, near = (face[0] + 100.0, face[1], face[2]), (face[0] + 1.0, face[1], face[2])
    switched = nb.Light(path=[(10.0, *far), (10.0 + 1e-6, *near)])  # 100 m away, then 1 m: one step
    fig = Figure(figsize=(12, 7.5), layout="constrained")
    axes = fig.subplots(3, 2, sharex="col")
    for col, (light, name, window) in enumerate(
        ((nearing, "light coming nearer", None), (switched, "light switched on at 10 s", (9.0, 11.5)))
    ):
        traj = nb.simulate(robot, duration=35.0, sample_every=0.0075, lights=[light])
        x = traj.sensors["light_m0_f0"]
        drive = np.clip(0.85 + 0.3 * x, *cpg.drive_range)
        output = traj.neural[:, 0]
        ups = nb.oscillators.up_crossings(traj.t, output)
        shown = slice(None) if window is None else (traj.t >= window[0]) & (traj.t <= window[1])
        axes[0, col].plot(traj.t[shown], x[shown], label="light reading")
        axes[0, col].plot(traj.t[shown], drive[shown], label="BS_l = BS_r")
        axes[0, col].legend(loc="center right")
        axes[0, col].set_title(name)
        axes[1, col].plot(traj.t[shown], output[shown], lw=0.7)
        axes[1, col].set_ylabel("x(M_l) - x(M_r)")
        mid = 0.5 * (ups[1:] + ups[:-1])
        keep = slice(None) if window is None else (mid >= window[0]) & (mid <= window[1])
        axes[2, col].plot(mid[keep], 1 / np.diff(ups)[keep], "o-", ms=3)
        axes[2, col].set(ylabel="frequency [Hz], cycle by cycle", xlabel="t [s]")
        for ax in axes[:, col]:
            ax.grid(alpha=0.3)
    save(fig, out, "drive_transition.png")


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[1] / "docs" / "images"
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    print(f"pictures in {out}")
    oscillator_pictures(out)
    structure_pictures(out)
    swimming_pictures(out)
    drive_transition_picture(out)
    print(f"done in {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
