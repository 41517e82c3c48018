#!/usr/bin/env bash
# The whole test suite: lint and format checks, C++ (GoogleTest through ctest), then Python (pytest).
# Sets up the machine first.
set -euo pipefail
cd "$(dirname "$0")/.."
NEUBOT_CPP_TESTS=1 bash scripts/bootstrap.sh  # builds the C++ suite beside the extension, in one build
export PATH="$PWD/.venv/bin:$PATH"

bash scripts/lint.sh

echo "[test] C++ suite"
# scikit-build-core's build folder for this Python (pyproject.toml: build-dir = "build/{wheel_tag}").
tag=$(python -c 'import sys; print(f"cp{sys.version_info.major}{sys.version_info.minor}")')
ctest --test-dir "$(echo build/"$tag"-*)" --output-on-failure -j "$(nproc)"

echo "[test] Python suite"
# Run from a folder outside the source tree so that the installed package, not python/, is imported;
# on every core (pytest-xdist), each test file kept on one worker so that its module fixtures run once.
cd tests && python -m pytest -q -n auto --dist loadfile "$@"
