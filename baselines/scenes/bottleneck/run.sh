#!/usr/bin/env bash
# The bottleneck (bottleneck0: n = 1, 10 % controlled) as bottleneck-v0, on its flow objective,
# seeds 0-9, on the state vector (the cheapest observation to play; the dynamics are the same
# whatever the agents see). IDM, every degenerate policy and the privileged references, each an
# `evaluate` file; then report.py pairs them against IDM by seed and writes README.md's tables.
# From the repository root; a few minutes on 2 cores.
set -euo pipefail
here=baselines/scenes/bottleneck
for policy in idm park crawl floor random zero cap4 followerstopper pi; do
  udssc-bench evaluate --env bottleneck --observation state --policy "$policy" \
    --episodes 10 --json --out "$here/bottleneck-$policy.json" > /dev/null
done
# FollowerStopper as a meter before the lane drops (U = 10, 15 m/s)
for u in 10 15; do
  udssc-bench evaluate --env bottleneck --observation state --policy followerstopper \
    --fs-u-mps $u --episodes 10 --json --out "$here/bottleneck-followerstopper-u$u.json" > /dev/null
done
python "$here/report.py"
