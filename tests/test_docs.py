"""Every Python block of README.md and docs/*.md runs as written, on its own: each block alone, in a
fresh interpreter, in an empty folder. A block that cannot run here (a browser, an interactive window,
minutes of work) says so in its page with `<!-- not run: the reason -->` on the line above it, and is
skipped with that reason."""

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[1]
DOCUMENTS = ["README.md"] + sorted(str(p.relative_to(ROOT)) for p in (ROOT / "docs").glob("*.md"))
FENCE = re.compile(r"^```python\n(.*?)^```", flags=re.S | re.M)


def python_blocks(path: Path) -> list[tuple[str, str | None]]:
    """The page's Python blocks in order, each with the reason it is not run (None: it runs)."""
    text = path.read_text(encoding="utf-8")
    blocks = []
    for m in FENCE.finditer(text):
        above, reason = text[: m.start()].rstrip(), None
        if above.endswith("-->"):
            comment = above[above.rfind("<!--") + 4 : -3].strip()
            if comment.startswith("not run:"):
                reason = comment.removeprefix("not run:").strip()
        blocks.append((m.group(1), reason))
    return blocks


CASES = [(doc, k) for doc in DOCUMENTS for k in range(len(python_blocks(ROOT / doc)))]


def environment() -> dict:
    env = {"MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin"}
    if os.environ.get("PYTHONPATH"):  # a worktree's package, not the installed one
        env["PYTHONPATH"] = os.environ["PYTHONPATH"]
    return env


@pytest.mark.parametrize(("document", "index"), CASES, ids=[f"{d}:block{k + 1}" for d, k in CASES])
def test_block_runs_alone(document, index, tmp_path):
    code, not_run = python_blocks(ROOT / document)[index]
    if not_run is not None:
        assert not_run, f"{document} block {index + 1}: '<!-- not run: -->' must give the reason"
        pytest.skip(f"{document} block {index + 1}: {not_run}")
    script = tmp_path / "block.py"
    script.write_text(code, encoding="utf-8")
    out = subprocess.run(
        [sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=300, env=environment()
    )
    assert out.returncode == 0, f"{document} block {index + 1}:\n{code}\n--- stderr:\n{out.stderr[-3000:]}"


def test_every_page_is_covered():
    """The pages with Python blocks are all collected, and a 'not run' mark sits only above a Python block."""
    assert {"README.md", "docs/tour.md", "docs/steering.md", "docs/coevolution.md"} <= {d for d, _ in CASES}
    for doc in DOCUMENTS:
        text = (ROOT / doc).read_text(encoding="utf-8")
        for m in re.finditer(r"<!--\s*not run:", text):
            after = text[m.end() :].split("-->", 1)
            assert len(after) == 2, f"{doc}: a '<!-- not run:' comment is not closed"
            assert after[1].lstrip().startswith("```python\n"), f"{doc}: '<!-- not run' is not above a Python block"


def test_architecture_names_every_module():
    """docs/architecture.md gives every module of python/neubot and every file of cpp/neubot its job."""
    text = (ROOT / "docs/architecture.md").read_text(encoding="utf-8")
    python = {p.stem for p in (ROOT / "python/neubot").rglob("*.py") if p.name != "__init__.py"}
    cpp = {p.name.split(".")[0] for p in (ROOT / "cpp/neubot").rglob("*") if p.suffix in (".hpp", ".cpp")}
    missing = sorted(n for n in python | cpp if not re.search(rf"\b{re.escape(n)}(\.|`)", text))
    assert not missing, f"docs/architecture.md does not say what these do: {missing}"
