#!/usr/bin/env bash
# The main job: set the machine up, then evolve the CPG of the 6-module snake (thesis ch. 10) for a few
# minutes on 2 cores, and write the best genome, robot and trajectory to out/main-job.
# Extra arguments go to `neubot evolve` (e.g. --structure arrow --generations 100).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
exec .venv/bin/neubot evolve --structure snake --population 50 --children 25 --generations 60 --seed 1 \
  --threads 2 --out out/main-job "$@"
