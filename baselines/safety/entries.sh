#!/usr/bin/env bash
# The learned entries under every shield, nominal and twin (entries.py's docstring); from the
# repository root. Scaled to 2 cores: 10 seeds per track (the loops' protocol seeds; the city's
# first 10 of its 30).
set -euo pipefail
here=baselines/safety
python "$here/entries.py" --workers "${WORKERS:-2}" --seeds 0:10 \
  --entries es-seed:circle-v0,es-seed:cross-v0,es-randomized:circle-v0,es-randomized:cross-v0 \
  > "$here/entries-loops.json.tmp"
mv "$here/entries-loops.json.tmp" "$here/entries-loops.json"
python "$here/entries.py" --workers "${WORKERS:-2}" --seeds 0:10 \
  --entries dagger-es:udssc-v2,es-city:udssc-state-v2 > "$here/entries-city.json.tmp"
mv "$here/entries-city.json.tmp" "$here/entries-city.json"
