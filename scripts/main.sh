#!/usr/bin/env bash
# The main job: set the machine up, then run neubot's demonstration. Extra arguments go to `neubot demo`.
set -euo pipefail
cd "$(dirname "$0")/.."
NEUBOT_EXTRAS=test bash scripts/bootstrap.sh
exec .venv/bin/neubot demo "$@"
