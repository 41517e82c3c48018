#!/usr/bin/env bash
# Lint, format and type checks (run by scripts/test.sh, so by .ci/run). Expects .venv (scripts/bootstrap.sh).
# To fix what it finds: .venv/bin/ruff format . && .venv/bin/ruff check --fix . && \
#   git ls-files '*.cpp' '*.hpp' | xargs .venv/bin/clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/.venv/bin:$PATH"

echo "[lint] ruff check, ruff format --check"
ruff check --quiet .
ruff format --check --quiet .
echo "[lint] clang-format"
git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run -Werror
echo "[lint] the stub of the C++ extension is current"
python scripts/make_stub.py --check
echo "[lint] mypy (the package against the stub)"
mypy
