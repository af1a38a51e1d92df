#!/usr/bin/env bash
# Constrained ES on udssc-roundabout-v0 from es-state-ttc's policy (ES behind ttc, which held
# against IDM but spent 3.2 s per agent-hour below 1.5 s time to collision where IDM spends
# none): 30 iterations behind ttc with the mean episode cost (agent-seconds below the conflict
# TTC, + 10 per collision) held at 0.05 by a Lagrange multiplier (about 0.5 s per agent-hour at
# the roundabout's ≈ 350 agent-seconds per episode, under the protocol's 1 s floor). Ends with
# its verdict on the held-out seeds. One worker. From the repository root.
set -euo pipefail
out=baselines/scenes/roundabout/es-state-ttc-constrained
log=$(mktemp)
udssc-bench train --env udssc-roundabout --observation state --shield ttc \
  --init-policy baselines/scenes/roundabout/es-state-ttc/policy.safetensors \
  --es-cost-limit 0.05 --iterations 30 --workers 1 --out "$out" 2>&1 | tr '\r' '\n' \
  | grep -v '^ES ' > "$log"
mv "$log" "$out/train.log"
