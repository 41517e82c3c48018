#!/usr/bin/env bash
# The main job: set the machine up, then co-evolve the body and brain of robots (thesis ch. 11) for a few
# minutes on 2 cores (examples/runs/main.toml), writing the run and the best robot to out/main-job/seed1.
# Run again, it continues the stored run; extra arguments go to `neubot evolve` (e.g. --generations 500).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
exec .venv/bin/neubot evolve examples/runs/main.toml --out out/main-job "$@"
