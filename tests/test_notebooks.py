"""Every notebook in notebooks/ runs end to end (headless, fresh kernel), and is stored without outputs.

How long one takes is printed (`pytest -s`), not asserted: the suite checks behaviour, the benchmarks
time things (issue 18)."""

import time
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")
pytest.importorskip("ipykernel")

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb"))


@pytest.mark.slow
@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs(path, tmp_path):
    nb = nbformat.read(path, as_version=4)
    t0 = time.perf_counter()
    nbclient.NotebookClient(
        nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
    ).execute()
    took = time.perf_counter() - t0
    print(f"{path.name}: {took:.1f} s")
    errors = [o for c in nb.cells for o in c.get("outputs", []) if o.output_type == "error"]
    assert not errors, errors


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_is_stored_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert all(not c.outputs and c.execution_count is None for c in code)


def test_there_are_notebooks():
    assert {
        "01_quickstart",
        "02_oscillator",
        "03_water_and_joints",
        "04_predefined_robots",
        "05_coevolution",
        "06_reconfiguration",
        "07_steering",
        "08_learning_and_map_elites",
    } <= {p.stem for p in NOTEBOOKS}
