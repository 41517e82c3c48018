"""See the robots: an interactive 3D view (plotly), videos, and the thesis's plots (matplotlib).

Needs the extra: pip install 'neubot[viz]'. Submodules load their libraries only when used, so that
`import neubot` stays fast:

- neubot.viz.show(robot_or_trajectory) -> View, drawn inline in Jupyter (a script gets a warning: use save_html)
- neubot.viz.view(robot_or_trajectory) -> the same View without drawing it (View.save_html(path), View.figure)
- neubot.viz.save_html(robot_or_trajectory, "run.html"): that one offline file, which plays in any browser
- neubot.viz.save_video(trajectory, "run.mp4" or "run.gif", fps=...)

The model and the simulation know nothing of this package (Robot and Trajectory have no view methods):
views are built here, from the plain data they hold.
- neubot.viz.plots: one function per figure, each returning a matplotlib Figure
- neubot.viz.browser.screenshot(html, png): a page seen by headless Chromium (for tests and docs)
"""

from __future__ import annotations

import importlib

__all__ = ["View", "browser", "plots", "save_html", "save_video", "scene", "show", "view"]

_LAZY = {
    "show": ("viewer", "show"),
    "view": ("viewer", "view"),
    "save_html": ("viewer", "save_html"),
    "View": ("viewer", "View"),
    "save_video": ("video", "save_video"),
}


def __getattr__(name):
    if name in _LAZY:
        module, attr = _LAZY[name]
        return getattr(importlib.import_module(f".{module}", __name__), attr)
    if name in ("plots", "browser", "scene", "viewer", "video"):
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
