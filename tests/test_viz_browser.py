"""The saved page as a person sees it: headless Chromium renders the robot, and it moves."""

import numpy as np
import pytest

import neubot as nb

pytest.importorskip("plotly")
from neubot.viz import browser

pytestmark = [
    pytest.mark.skipif(browser.find_browser() is None, reason="no Chromium (apt-get install chromium)"),
    pytest.mark.slow,  # Chromium renders each page for seconds
]
Image = pytest.importorskip("PIL.Image")

SIZE = (640, 480)


@pytest.fixture(scope="module")
def traj():
    robot = nb.structures.snake(4).with_controller(nb.SineController())
    return nb.simulate(robot, duration=4.0, sample_every=0.1)


def pixels(png):
    with Image.open(png) as im:
        return np.asarray(im.convert("RGB"), dtype=float)


def robot_pixels(img):
    """Where the modules' colours are (root blue, face 0 orange, body blue-grey): the robot, not the page."""
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    orange = (r > 180) & (g > 90) & (g < 170) & (b < 90)
    blue = (b > r + 40) & (b > 120) & (r < 110)
    return orange | blue


def shot(traj, tmp_path, name, wait_ms=1500, **view):
    html = nb.viz.save_html(traj, tmp_path / f"{name}.html", **view)
    return pixels(browser.screenshot(html, tmp_path / f"{name}.png", size=SIZE, wait_ms=wait_ms))


def changed(a, b) -> float:
    return float((np.abs(a - b).max(axis=-1) > 40).mean())


@pytest.fixture(scope="module")
def start(traj, tmp_path_factory):
    return shot(traj, tmp_path_factory.mktemp("start"), "start", t=0.0, autoplay=False)


def test_page_shows_the_robot_and_it_moves_between_two_times(traj, start, tmp_path):
    end = shot(traj, tmp_path, "end", t=traj.t[-1], autoplay=False)
    for img in (start, end):
        assert img.std() > 10  # not a blank page
        assert robot_pixels(img).sum() > 300  # the cubes are drawn (WebGL ran)
    print(f"robot pixels {robot_pixels(start).sum()}, {robot_pixels(end).sum()}; changed {changed(start, end):.2%}")
    assert changed(start, end) > 0.002


def test_page_plays_on_its_own(traj, start, tmp_path):
    # Chromium's virtual time runs slower than the animation's frames, but the slider has left t = 0.
    played = shot(traj, tmp_path, "played", wait_ms=4000)
    assert robot_pixels(played).sum() > 300
    print(f"changed after autoplay {changed(start, played):.2%}")
    assert changed(start, played) > 0.002


def edge_pixels(img):
    """The cubes' dark blue-grey edges (style.EDGE): their count grows with the robot's size on screen."""
    r, b = img[..., 0], img[..., 2]
    return (b > r + 12) & (r < 90) & (b < 130)


def test_the_robot_fills_the_view(tmp_path):
    swim = nb.simulate(nb.structures.snake(6).with_controller(nb.SineController()), duration=20.0, sample_every=0.5)
    near = edge_pixels(shot(swim, tmp_path, "near", t=10.0, autoplay=False, follow=True)).sum()
    far = edge_pixels(shot(swim, tmp_path, "far", t=10.0, autoplay=False, follow=False)).sum()  # the whole path
    print(f"edge pixels: {near} with the following box, {far} with the whole path's")
    assert near > 1.5 * far  # the whole path's camera frames its box closely (issue 20, item 13)
    assert "layout" not in nb.viz.view(swim).figure["frames"][0]  # a 1 m swim: by default, the whole path
