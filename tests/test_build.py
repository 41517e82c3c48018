"""The build names the Debian package to install when a system library is missing."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.skipif(
    shutil.which("cmake") is None or not (ROOT / "CMakeLists.txt").exists(), reason="needs cmake and the source tree"
)
def test_missing_ode_is_named(tmp_path):
    env = dict(os.environ, PKG_CONFIG_LIBDIR=str(tmp_path / "no-pkgconfig"))  # hides ode.pc
    out = subprocess.run(
        ["cmake", "-S", str(ROOT), "-B", str(tmp_path / "build")], capture_output=True, text=True, env=env, timeout=120
    )
    assert out.returncode != 0
    assert "apt-get install libode-dev" in " ".join(out.stderr.split())
