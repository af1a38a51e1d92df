#!/usr/bin/env bash
# ES on one of the field's scenes, on the state vector (the raster costs several times more per
# episode), otherwise the suite's defaults (α 0.7, 50 iterations of 8 antithetic pairs), ending
# with its verdict on the held-out seeds 700000-700009, nominal and twin:
#
#   bash baselines/scenes/train-es.sh roundabout|merge|figure-eight|bottleneck [SHIELD [CLONE]]
#
# SHIELD (default none): train, and play the verdict, behind that safety layer
# (udssc_bench.shields). CLONE: start from that policy.safetensors (a behaviour clone of
# FollowerStopper by baselines/imitation/fs_clone.py) instead of a fresh network. One worker
# (these ran beside the Cross Table I sweep on 2 cores), ITERATIONS (default 50) and WORKERS
# (default 1) from the environment. The run goes to
# baselines/scenes/<scene>/es-state[-<shield>][-from-clone]/, its transcript (progress bars
# dropped) to train.log there. From the repository root.
set -euo pipefail
scene=$1
shield=${2:-none}
init=${3:-none}
source "$(dirname "$0")/scene-flags.sh" "$scene"
out=baselines/scenes/$scene/es-state
[ "$shield" = none ] || out=$out-$shield
[ "$init" = none ] || out=$out-from-clone
log=$(mktemp)
udssc-bench train "${env[@]}" --observation state --shield "$shield" --init-policy "$init" \
  --iterations "${ITERATIONS:-50}" --workers "${WORKERS:-1}" --out "$out" 2>&1 \
  | tr '\r' '\n' | grep -v '^ES ' > "$log"
mv "$log" "$out/train.log"
