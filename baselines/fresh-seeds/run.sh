#!/usr/bin/env bash
# Conflicts on 60 seeds the board does not play (30-89): does a conflict term of 0 on the
# protocol's 30 seeds hold? From the repository root, one process per line (2 cores: about
# 25 minutes for all). Each JSON holds the mean reward terms over its 60 episodes.
set -euo pipefail
out=baselines/fresh-seeds
common="--env udssc-v2 --n-agents 4 --episodes 60 --seed 30"
udssc-bench evaluate $common --alpha 0 --policy idm --out $out/idm-30.json
udssc-bench evaluate $common --alpha 0.3 --policy baselines/submissions/dagger-es/udssc.onnx \
  --out $out/dagger-es-onnx-30.json
for fit in b128 over6 over12; do  # earlier raster students, exported as the board would
  udssc-bench export baselines/imitation/distill-es-city-raster-$fit/policy.safetensors \
    --out /tmp/fresh-$fit > /dev/null
  udssc-bench evaluate $common --alpha 0.3 --policy /tmp/fresh-$fit/policy.onnx \
    --out $out/$fit-onnx-30.json
done
for e in es-city ppo-es; do
  udssc-bench evaluate $common --observation state --alpha 0.3 \
    --policy baselines/submissions/$e/udssc-state-v2.onnx --out $out/$e-state-onnx-30.json
done
