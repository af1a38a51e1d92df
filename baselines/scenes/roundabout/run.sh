#!/usr/bin/env bash
# The UDSSC roundabout merge (Jang et al. 2019) as udssc-roundabout-v0, on its flow objective,
# seeds 0-9, on the state vector (the cheapest observation to play; the dynamics are the same
# whatever the agents see). IDM, every degenerate policy and the privileged references, each an
# `evaluate` file; then report.py pairs them against IDM by seed and writes README.md's tables.
# From the repository root; a few minutes on 2 cores.
set -euo pipefail
here=baselines/scenes/roundabout
for policy in idm park crawl floor random zero cap4 followerstopper pi; do
  udssc-bench evaluate --env udssc-roundabout --observation state --policy "$policy" \
    --episodes 10 --json --out "$here/roundabout-$policy.json" > /dev/null
done
# FollowerStopper at the ring's limit (U = 8 m/s) and between (U = 6)
for u in 6 8; do
  udssc-bench evaluate --env udssc-roundabout --observation state --policy followerstopper \
    --fs-u-mps $u --episodes 10 --json --out "$here/roundabout-followerstopper-u$u.json" > /dev/null
done
python "$here/report.py"
