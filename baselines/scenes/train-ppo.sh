#!/usr/bin/env bash
# PPO (TorchRL, shared parameters) on one of the field's scenes, on the state vector, α 0.7,
# 10 minutes of wall time (the last iterate kept), ending with its verdict on the held-out seeds
# 700000-700009, nominal and twin, as ES's runs beside it (train-es.sh):
#
#   bash baselines/scenes/train-ppo.sh roundabout|merge|figure-eight [SHIELD]
#
# SHIELD (default none): train, and play the verdict, behind that safety layer. One worker:
# these ran beside the Cross Table I sweep on 2 cores. The run goes to
# baselines/scenes/<scene>/ppo-state[-<shield>]/, its transcript (progress bars dropped) to
# train.log there. From the repository root.
set -euo pipefail
scene=$1
shield=${2:-none}
case "$scene" in
  roundabout) env=(--env udssc-roundabout) ;;
  merge) env=(--env merge) ;;
  figure-eight) env=(--env cross --n-humans 7 --n-agents 7 --reward flow) ;;
  *) echo "unknown scene $scene: roundabout, merge or figure-eight" >&2; exit 2 ;;
esac
out=baselines/scenes/$scene/ppo-state
[ "$shield" = none ] || out=$out-$shield
log=$(mktemp)
udssc-bench train --algo ppo "${env[@]}" --observation state --shield "$shield" \
  --iterations 1000 --time-budget-min 10 --workers 1 --out "$out" 2>&1 | tr '\r' '\n' \
  | grep -v '^PPO ' > "$log"
mv "$log" "$out/train.log"
