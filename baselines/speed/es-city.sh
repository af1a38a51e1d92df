#!/usr/bin/env bash
# Seconds per ES iteration in the city (4 agents, 16 candidates + IDM per iteration, 2 workers),
# for BEFORE (a commit, in a temporary worktree) and this tree, raster and state observations,
# back to back: metrics.jsonl's wall_s of 3 iterations each (validation off, 1 final episode).
#   usage: baselines/speed/es-city.sh BEFORE_COMMIT OUT_DIR
set -euo pipefail
before=$1 out=$2
root=$(git rev-parse --show-toplevel)
py=${PYTHON:-python}
wt="$(mktemp -d)/before"
git -C "$root" worktree add -q -f "$wt" "$before"
trap 'git -C "$root" worktree remove -f "$wt"' EXIT
mkdir -p "$out"
for obs in raster state; do
  for side in before after; do
    dir=$([ $side = before ] && echo "$wt" || echo "$root")
    run="$(mktemp -d)/run"
    (cd "$dir" && PYTHONPATH="$dir" "$py" -m udssc_bench.cli train --env udssc --n-agents 4 \
      --observation $obs --iterations 3 --validate-every 0 --eval-episodes 1 --out "$run" --json > /dev/null)
    cp "$run/metrics.jsonl" "$out/$side-$obs-metrics.jsonl"
    cp "$run/config.json" "$out/$side-$obs-config.json"
  done
done
