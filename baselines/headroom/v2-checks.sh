#!/usr/bin/env bash
# udssc-v2's checks after the headroom map: IDM and every degenerate policy on seeds 0–9, with
# 4 agents and with the high share (30 of 60). Run from the repository root.
set -euo pipefail
for n in 4 30; do
  udssc-bench evaluate --env udssc-v2 --n-agents "$n" --policy idm --episodes 10 \
    --out "baselines/idm/udssc-v2-${n}agents.json"
  for p in park crawl floor random zero; do
    udssc-bench evaluate --env udssc-v2 --n-agents "$n" --policy "$p" --episodes 10 \
      --out "baselines/objective/udssc-v2-${p}-${n}agents.json"
  done
done
