#!/usr/bin/env bash
# Speed before and after a change, back to back on one machine: `udssc-bench bench` of BEFORE (a
# commit, in a temporary worktree) and of this tree, alternating, ROUNDS times (ratios drift on
# shared machines; report medians and ranges). Both sides measure with this tree's bench.py (one
# definition of bare SUMO); each side's env code is its own.
#   usage: baselines/speed/ab.sh BEFORE_COMMIT OUT_DIR [ROUNDS]
#   then:  python baselines/speed/table.py OUT_DIR
set -euo pipefail
before=$1 out=$2 rounds=${3:-3}
root=$(git rev-parse --show-toplevel)
py=${PYTHON:-python}
wt="$(mktemp -d)/before"
git -C "$root" worktree add -q -f "$wt" "$before"
trap 'git -C "$root" worktree remove -f "$wt"' EXIT
cp "$root/udssc_bench/bench.py" "$wt/udssc_bench/bench.py"
# bench.py's release(ids, type_id) (older trees take ids only)
"$py" - "$wt/udssc_bench/sim/connection.py" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
if "type_id: str | None = None" not in s:
    s = s.replace("def release(self, vids: Sequence[str]) -> None:",
                  "def release(self, vids: Sequence[str], type_id: str | None = None) -> None:")
    s = s.replace("            api.vehicle.setSpeedMode(vid, 31)\n",
                  "            api.vehicle.setSpeedMode(vid, 31)\n"
                  "            if type_id is not None and api.vehicle.getTypeID(vid) != type_id:\n"
                  "                api.vehicle.setType(vid, type_id)\n", 1)
    open(p, "w").write(s)
PY
mkdir -p "$out"
for side in before after; do
  dir=$([ $side = before ] && echo "$wt" || echo "$root")
  (cd "$dir" && PYTHONPATH="$dir" "$py" -c "import json; from udssc_bench.provenance import provenance; \
from importlib.util import find_spec; print(json.dumps({**provenance(), 'numba': find_spec('numba') is not None}))") > "$out/$side-provenance.json"
done
for r in $(seq 1 "$rounds"); do
  for side in before after; do
    dir=$([ $side = before ] && echo "$wt" || echo "$root")
    (cd "$dir" && PYTHONPATH="$dir" "$py" -m udssc_bench.cli bench --env circle,cross --json) > "$out/$side-$r-loops.json"
    (cd "$dir" && PYTHONPATH="$dir" "$py" -m udssc_bench.cli bench --env udssc --n-agents 1,4,16,32 --json) > "$out/$side-$r-city.json"
  done
done
