#!/usr/bin/env bash
# The whole test suite: lint and format checks, C++ (GoogleTest through ctest), then Python (pytest).
# Sets up the machine first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
export PATH="$PWD/.venv/bin:$PATH"

bash scripts/lint.sh

echo "[test] C++ suite"
cmake -S . -B build/cpp-tests -G Ninja -DNEUBOT_TESTS=ON -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/cpp-tests -j "$(nproc)"
ctest --test-dir build/cpp-tests --output-on-failure -j "$(nproc)"

echo "[test] Python suite"
# Run from a folder outside the source tree so that the installed package, not python/, is imported.
cd tests && python -m pytest -q "$@"
