#!/usr/bin/env bash
# Installs everything neubot needs on a fresh Debian machine, then (re)installs the package into .venv.
# Idempotent: a second run only rebuilds what changed (scikit-build-core keeps build/ between runs).
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(build-essential pkg-config libode-dev libeigen3-dev libgsl-dev libgtest-dev python3-venv
              chromium)  # chromium: the viewer's tests look at the page in a headless browser
missing=()
for p in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "[bootstrap] installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  echo "[bootstrap] creating virtual environment .venv"
  "$PY" -m venv .venv
fi
VPY=.venv/bin/python
$VPY -m pip install -q --upgrade pip >/dev/null
$VPY -m pip install -q "scikit-build-core>=0.10" "pybind11>=2.12" "cmake>=3.18" ninja
# The first build compiles the C++ core; pip -v shows the compiler's progress, which is all a newcomer sees
# of the first minutes (the whole output goes to the log, printed on failure).
LOG=build/bootstrap-install.log
mkdir -p build
echo "[bootstrap] building and installing neubot into .venv: the first build compiles the C++ core, about" \
     "3 minutes on 2 cores; later runs rebuild only what changed (log: $LOG)"
set +e
# NEUBOT_CPP_TESTS=1 (scripts/test.sh) builds the GoogleTest suite in the same build, beside the extension,
# so that the core is compiled once.
CONFIG=()
[ "${NEUBOT_CPP_TESTS:-0}" = 1 ] && CONFIG=(-C cmake.define.NEUBOT_TESTS=ON)
$VPY -m pip install -v --no-build-isolation "${CONFIG[@]}" ".[${NEUBOT_EXTRAS:-test,notebooks}]" 2>&1 | tee "$LOG" \
  | grep --line-buffered -E '^ *\[[0-9]+/[0-9]+\] ' \
  | sed -u -E 's|^ *\[([0-9]+)/([0-9]+)\] .*[ /]([^ /]+)$|[bootstrap] build step \1 of \2: \3|'
status=${PIPESTATUS[0]}
set -e
if [ "$status" -ne 0 ]; then
  tail -n 40 "$LOG"
  echo "[bootstrap] pip install failed (exit $status); the whole output is in $LOG" >&2
  exit "$status"
fi
