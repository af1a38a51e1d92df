#!/usr/bin/env bash
# run.sh's recipe that held on Circle (ES fine-tuning behind ttc under randomised faults, 20
# iterations, each run with its verdict), applied to the tracks where issue #41's target was not
# met: es-seed's Cross policy (rasters) and ES's state policies of Circle and Cross
# (baselines/es/obs/*-state, the best trial by validation). From the repository root.
set -euo pipefail
here=baselines/safety/train
common=(--reward flow --randomize all --iterations 20 --seed 0 --shield ttc --workers "${WORKERS:-2}")
udssc-bench train --env cross "${common[@]}" \
  --init-policy baselines/submissions/es-seed/cross.safetensors --out "$here/ft-cross" \
  > "$here/ft-cross.log" 2>&1
udssc-bench train --env circle --observation state "${common[@]}" \
  --init-policy baselines/es/obs/circle-state/alpha_0.70/trial_0/policy.safetensors \
  --out "$here/ft-circle-state" > "$here/ft-circle-state.log" 2>&1
udssc-bench train --env cross --observation state "${common[@]}" \
  --init-policy baselines/es/obs/cross-state/alpha_0.70/trial_1/policy.safetensors \
  --out "$here/ft-cross-state" > "$here/ft-cross-state.log" 2>&1
