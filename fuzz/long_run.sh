#!/usr/bin/env bash
# The long fuzzing run (issues 9 and 19): INPUTS inputs per reader (default 20,000: settings, structure,
# JSON robot and .obj files, run files, tree genes, and damaged run stores through `neubot best` and
# through GA.resume) and CALLS random extreme-value API calls (default 10,000), one process at a time at
# the lowest priority. Writes one JSON of counts per fuzzer to OUT (default out/fuzz), prints a line per
# fuzzer as it ends, and exits 1 if any input crashed, hung, or (for stores) gave a silent wrong result.
set -uo pipefail
cd "$(dirname "$0")/.."
INPUTS=${INPUTS:-20000}; CALLS=${CALLS:-10000}; OUT=${OUT:-out/fuzz}
PY=${PYTHON:-.venv/bin/python}
mkdir -p "$OUT"
status=0
for reader in settings structure json obj run tree; do
  nice -n 19 "$PY" fuzz/fuzz_readers.py "$reader" -n "$INPUTS" --stats "$OUT/$reader.json" \
    --crashes "$OUT/crashes" 2>"$OUT/$reader.log" | tail -n 1 || status=1
done
for reader in best resume; do
  nice -n 19 "$PY" fuzz/fuzz_stores.py "$reader" -n "$INPUTS" --stats "$OUT/store-$reader.json" \
    --crashes "$OUT/crashes" 2>"$OUT/store-$reader.log" || status=1
done
nice -n 19 "$PY" fuzz/fuzz_api.py -n "$CALLS" --stats "$OUT/api.json" || status=1
exit $status
