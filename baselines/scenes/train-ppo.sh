#!/usr/bin/env bash
# PPO (TorchRL, shared parameters) on one of the field's scenes, on the state vector, α 0.7,
# 10 minutes of wall time (the last iterate kept), ending with its verdict on the held-out seeds
# 700000-700009, nominal and twin, as ES's runs beside it (train-es.sh):
#
#   bash baselines/scenes/train-ppo.sh roundabout|merge|figure-eight|bottleneck [SHIELD]
#
# SHIELD (default none): train, and play the verdict, behind that safety layer. One worker:
# these ran beside the Cross Table I sweep on 2 cores. The run goes to
# baselines/scenes/<scene>/ppo-state[-<shield>]/, its transcript (progress bars dropped) to
# train.log there. From the repository root.
set -euo pipefail
scene=$1
shield=${2:-none}
source "$(dirname "$0")/scene-flags.sh" "$scene"
out=baselines/scenes/$scene/ppo-state
[ "$shield" = none ] || out=$out-$shield
log=$(mktemp)
udssc-bench train --algo ppo "${env[@]}" --observation state --shield "$shield" \
  --iterations 1000 --time-budget-min 10 --workers 1 --out "$out" 2>&1 | tr '\r' '\n' \
  | grep -v '^PPO ' > "$log"
mv "$log" "$out/train.log"
