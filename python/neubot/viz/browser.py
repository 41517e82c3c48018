"""A page as a person sees it: headless Chromium renders an HTML file to a PNG (for tests and the docs).

Debian's `chromium` package (scripts/bootstrap.sh installs it). WebGL runs on SwiftShader, the CPU
renderer, so this works on a machine without a GPU or a display.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")


def find_browser() -> str | None:
    """The path of a Chromium-family browser, or None."""
    for name in BROWSERS:
        path = shutil.which(name)
        if path:
            return path
    return None


def screenshot(html, png, size=(1000, 750), wait_ms: int = 3000, timeout: float = 120.0) -> Path:
    """Render the page `html` to `png` after `wait_ms` of the page's (virtual) time; returns the PNG's path.

    The animation of a View plays during that time, so two waits give two moments of the same page.
    """
    browser = find_browser()
    if browser is None:
        raise RuntimeError("no Chromium found (apt-get install chromium)")
    html, png = Path(html).resolve(), Path(png)
    if not html.is_file():
        raise FileNotFoundError(f"{html}: no such page")
    png.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{png.name}.", suffix=".png", dir=png.parent)
    os.close(fd)
    with tempfile.TemporaryDirectory(prefix="neubot-chromium-") as profile:
        cmd = [
            browser,
            "--headless",
            "--no-sandbox",
            "--disable-dev-shm-usage",
            "--hide-scrollbars",
            "--use-angle=swiftshader",
            "--enable-unsafe-swiftshader",
            "--mute-audio",
            "--no-first-run",
            f"--user-data-dir={profile}",
            f"--window-size={size[0]},{size[1]}",
            f"--virtual-time-budget={int(wait_ms)}",
            f"--screenshot={tmp}",
            html.as_uri(),
        ]
        try:
            done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
            if done.returncode != 0 or os.path.getsize(tmp) == 0:
                raise RuntimeError(f"{browser} could not render {html}: {done.stderr.strip()[-500:]}")
            os.chmod(tmp, 0o644)  # mkstemp's private mode is not what a picture to share should have
            os.replace(tmp, png)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
    return png
