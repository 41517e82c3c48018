"""Coverage-guided fuzzing (atheris, libFuzzer) of every reader, and of simulate() on what a reader accepts.

    python fuzz/fuzz_readers.py READER -n INPUTS [--stats FILE] [--crashes DIR] [libFuzzer options...]

READER is settings, structure, json, obj, run (a run file of neubot.evolution.runfile's schema) or tree (a
TreeGenome's genes as JSON, read with the default genome, the thesis's first set). The
seeds are fuzz/corpus/READER (copied to a scratch folder, so that the repo's corpus is not changed). Each
input is written to a file and, in a forked child (isolate.py), read and, if accepted, simulated for a
short episode (for a run file: a random robot of its first run's genome, in its task's settings): an
abort, a segfault or a hang is then an outcome that is counted and saved to --crashes, not the end of the
run. After a child that did not crash, the reader runs again in this process, so that libFuzzer sees the
Python coverage it reached.

Outcomes: "clean" (ValueError or OSError, the documented errors of bad input), "unclear:TYPE" (any other
exception), "status:S" (accepted and simulated to status S; "status:network" for an oscillator run file,
which has no robot), "crash" and "hang". After INPUTS inputs the counts are written as JSON to --stats
(and printed) and the process exits 0; it exits 1 if any input crashed or hung. Half of the mutations
are token-level (one number or literal replaced by an extreme value, a line dropped or repeated), and
each outcome class feeds back as coverage (see feedback()).
"""

from __future__ import annotations

import argparse
import json
import os
import random
import re
import shutil
import sys
import tempfile
import warnings
from collections import Counter
from pathlib import Path

import atheris
import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import isolate  # noqa: E402

with atheris.instrument_imports():
    import neubot as nb
    from neubot.evolution import runfile

warnings.simplefilter("ignore")  # unknown settings are warned about: a fuzzer makes thousands
SUFFIX = {"settings": ".txt", "structure": ".txt", "json": ".json", "obj": ".obj", "run": ".toml", "tree": ".json"}
TREE = nb.TreeGenome()
EPISODE = {"duration": 0.5, "sample_every": 0.1}  # short: the point is what reaches ODE, not swimming
CHILD_TIMEOUT = 60.0


def read(reader: str, path: str):
    """The reader's result: Settings, a Robot (from a structure, JSON or tree genes), Settings with the mesh
    as shape (read_obj runs in simulate), or the runs of a run file (each checked, genome and task built, by
    load_runs)."""
    if reader == "run":
        return runfile.load_runs(path)
    if reader == "tree":
        with open(path, "rb") as f:  # from_json takes text: what is not UTF-8 reaches it replaced
            return TREE.decode(TREE.from_json(f.read().decode("utf-8", errors="replace")))
    if reader == "settings":
        return nb.Settings.load(path)
    if reader in ("structure", "json"):
        return nb.Robot.load(path)
    return nb.Settings(shape=path)


def read_and_simulate(reader: str, path: str) -> str:
    got = read(reader, path)
    if reader == "run":  # a random robot of the first run's genome, in its task's water, for a short episode
        run = got[0]
        genome = run.make_genome()
        task = run.make_task(genome)
        if task is None:  # an oscillator run: its phenotype is a network, not a robot
            return "network"
        robot = genome.decode(genome.random(np.random.default_rng(run.seed)))
        return task.replace(settle=0.0, **EPISODE).simulate(robot).status
    if reader == "settings":
        got.shape = ""  # a settings file may name any file: keep the episode about the settings
        robot = nb.structures.snake(3).with_controller(nb.SineController())
        return nb.simulate(robot, settings=got, **EPISODE).status
    if reader == "obj":
        lands = nb.Robot()
        lands.add_module(position=(0, 0, -0.85), mass=1.5)  # meets the seabed within the episode
        statuses = [
            nb.simulate(r, settings=got, **EPISODE).status
            for r in (nb.structures.snake(3).with_controller(nb.SineController()), lands)
        ]
        return "/".join(statuses)
    return nb.simulate(got, **EPISODE).status


# Token-level mutation: byte flips rarely keep a JSON or .obj file well-formed, so half of the mutations
# replace one number or literal by an extreme value, or drop or repeat a line, and keep the rest intact.
TOKEN = re.compile(rb"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|true|false|null")
EXTREME_TOKENS = [
    b"0",
    b"-0",
    b"1",
    b"-1",
    b"2",
    b"7",
    b"0.5",
    b"1.5",
    b"0.25",
    b"-0.25",
    b"0.45",
    b"1e-300",
    b"5e-324",
    b"1e-9",
    b"1e6",
    b"1e9",
    b"1e150",
    b"1e300",
    b"1e308",
    b"-1e308",
    b"1e999",
    b"nan",
    b"inf",
    b"-inf",
    b"NaN",
    b"Infinity",
    b"true",
    b"false",
    b"null",
    b'"x"',
    b"[]",
    b"{}",
    b"99999999999999999999",
]


def mutate(data: bytes, max_size: int, seed: int) -> bytes:
    rng = random.Random(seed)
    if rng.random() < 0.5:
        return atheris.Mutate(data, max_size)
    lines = data.split(b"\n")
    if rng.random() < 0.2 and lines:  # drop or repeat a line
        k = rng.randrange(len(lines))
        lines[k : k + 1] = [] if rng.random() < 0.5 else [lines[k], lines[k]]
        return b"\n".join(lines)[:max_size]
    tokens = list(TOKEN.finditer(data))
    if not tokens:
        return atheris.Mutate(data, max_size)
    t = rng.choice(tokens)
    return (data[: t.start()] + rng.choice(EXTREME_TOKENS) + data[t.end() :])[:max_size]


@atheris.instrument_func
def feedback(kind: str, message: str) -> None:
    """Branches per outcome class, so that libFuzzer keeps inputs that reach a new check or status even
    where the check is C++ (the .obj reader, the bounds), whose coverage atheris cannot see."""
    for word in (
        "UTF-8",
        "face index",
        "vertex",
        "triangle",
        "closed",
        "outside",
        "wound",
        "volume",
        "area",
        "edge",
        "integer",
        "number",
        "finite",
        "must be in",
        "at most",
        "unknown",
        "module",
        "joint",
        "link",
        "controller",
        "overlap",
        "below the seabed",
        "cycle",
        "do not meet",
        "mass",
        "side",
    ):
        if word in message:
            return
    if kind.startswith("status:"):
        if "nan" in kind:
            return
        if "unstable" in kind:
            return
        if "stacked" in kind:
            return
        return


def classify(out: isolate.Outcome) -> str:
    if out.kind == "returned":
        return f"status:{out.value}"
    if out.kind == "raised":
        return "clean" if out.value[0] in ("ValueError", "OSError", "FileNotFoundError") else f"unclear:{out.value[0]}"
    return "crash" if out.kind == "signal" else "hang"


class Run:
    def __init__(self, reader: str, inputs: int, stats: Path, crashes: Path):
        self.reader, self.inputs, self.stats, self.crashes = reader, inputs, stats, crashes
        self.counts: Counter = Counter()
        self.examples: dict[str, str] = {}
        self.scratch = Path(tempfile.mkdtemp(prefix=f"neubot-fuzz-{reader}-"))
        self.path = str(self.scratch / f"input{SUFFIX[reader]}")

    def one(self, data: bytes) -> None:
        with open(self.path, "wb") as f:
            f.write(data)
        out = isolate.run(read_and_simulate, self.reader, self.path, timeout=CHILD_TIMEOUT)
        kind = classify(out)
        self.counts[kind] += 1
        feedback(kind, out.value[1] if out.kind == "raised" else "")
        if kind.startswith("unclear") and kind not in self.examples:
            self.examples[kind] = f"{out.value[1]} <- {data[:200]!r}"
        if out.crashed:
            self.crashes.mkdir(parents=True, exist_ok=True)
            (self.crashes / f"{self.reader}-{sum(self.counts.values())}{SUFFIX[self.reader]}").write_bytes(data)
        else:
            try:  # again in this process, for coverage
                read(self.reader, self.path)
            except Exception:
                pass
        if sum(self.counts.values()) >= self.inputs:
            self.finish()

    def finish(self) -> None:
        report = {
            "reader": self.reader,
            "inputs": sum(self.counts.values()),
            "counts": dict(sorted(self.counts.items())),
            "unclear_examples": self.examples,
        }
        self.stats.parent.mkdir(parents=True, exist_ok=True)
        self.stats.write_text(json.dumps(report, indent=1))
        print(json.dumps(report), flush=True)
        shutil.rmtree(self.scratch, ignore_errors=True)
        bad = self.counts["crash"] + self.counts["hang"]
        os._exit(1 if bad else 0)  # libFuzzer would otherwise go on


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("reader", choices=sorted(SUFFIX))
    parser.add_argument("-n", "--inputs", type=int, default=1000)
    parser.add_argument("--stats", type=Path, default=None)
    parser.add_argument("--crashes", type=Path, default=HERE / "crashes")
    args, libfuzzer = parser.parse_known_args(argv)
    stats = args.stats or Path(tempfile.gettempdir()) / f"neubot-fuzz-{args.reader}.json"
    run = Run(args.reader, args.inputs, stats, args.crashes)
    corpus = run.scratch / "corpus"
    shutil.copytree(HERE / "corpus" / args.reader, corpus)
    atheris.Setup(
        [sys.argv[0], "-max_len=4096", "-rss_limit_mb=4096", *libfuzzer, str(corpus)], run.one, custom_mutator=mutate
    )
    atheris.Fuzz()


if __name__ == "__main__":
    main()
