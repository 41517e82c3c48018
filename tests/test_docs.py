"""The code in the README, docs/coevolution.md and docs/steering.md runs as written (each file's Python
blocks in order, in one fresh interpreter, in an empty folder)."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCUMENTS = ["README.md", "docs/coevolution.md", "docs/steering.md"]


def python_blocks(path: Path) -> list[str]:
    return re.findall(r"^```python\n(.*?)^```", path.read_text(encoding="utf-8"), flags=re.S | re.M)


@pytest.mark.parametrize("document", DOCUMENTS)
def test_code_blocks_run_as_written(document, tmp_path):
    blocks = python_blocks(ROOT / document)
    assert blocks, f"{document} has no Python block"
    script = tmp_path / "blocks.py"
    script.write_text("\n".join(f"# --- block {k + 1}\n{b}" for k, b in enumerate(blocks)))
    out = subprocess.run(
        [sys.executable, str(script)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=600,
        env={"MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin"},
    )
    assert out.returncode == 0, f"{document}:\n{out.stderr[-3000:]}"
