#!/usr/bin/env bash
# Flow's figure eight with 7 and 14 controlled vehicles (figureeight1: every other vehicle of 14;
# figureeight2: all 14) as Cross layouts: cross-v0 with --n-humans 7 --n-agents 7 and with
# --n-humans 0 --n-agents 14, on the flow objective (the loops' scored objective), seeds 0-9.
# IDM, every degenerate policy and the privileged references, each an `evaluate` file; then
# report.py pairs them against IDM by seed and writes README.md's tables. From the repository
# root; about 5 minutes on 2 cores.
set -euo pipefail
here=baselines/scenes/figure-eight
for layout in "7 7" "0 14"; do
  set -- $layout
  tag="cross-${2}agents"
  for policy in idm park crawl floor random zero cap4 followerstopper pi; do
    udssc-bench evaluate --env cross --n-humans "$1" --n-agents "$2" --reward flow \
      --policy "$policy" --episodes 10 --json --out "$here/$tag-$policy.json" > /dev/null
  done
  # FollowerStopper at a command speed near the humans' mean (5.5-5.6 m/s) and above it:
  # U = 6.5 m/s was the best of 4.5, 5.5, 6.5 and 8 on the 7 + 7 layout
  udssc-bench evaluate --env cross --n-humans "$1" --n-agents "$2" --reward flow \
    --policy followerstopper --fs-u-mps 6.5 --episodes 10 --json \
    --out "$here/$tag-followerstopper-u6.5.json" > /dev/null
done
python "$here/report.py"
