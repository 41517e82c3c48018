#!/usr/bin/env bash
# The long fuzzing run of issue 9: INPUTS inputs per reader (default 20,000) and CALLS random extreme-value
# API calls (default 10,000), one process at a time at the lowest priority. Writes one JSON of counts per
# fuzzer to OUT (default out/fuzz) and prints them; exits 1 if any input crashed or hung.
set -uo pipefail
cd "$(dirname "$0")/.."
INPUTS=${INPUTS:-20000}; CALLS=${CALLS:-10000}; OUT=${OUT:-out/fuzz}
PY=${PYTHON:-.venv/bin/python}
mkdir -p "$OUT"
status=0
for reader in settings structure json obj run; do
  nice -n 19 "$PY" fuzz/fuzz_readers.py "$reader" -n "$INPUTS" --stats "$OUT/$reader.json" \
    --crashes "$OUT/crashes" 2>"$OUT/$reader.log" || status=1
done
nice -n 19 "$PY" fuzz/fuzz_api.py -n "$CALLS" --stats "$OUT/api.json" || status=1
exit $status
