#!/usr/bin/env bash
# Headroom on Cross under the flow objective (protocol-v3's Cross track), from the repository
# root: FollowerStopper at a range of command speeds U, seeds 0–9; compare with IDM's row of
# leaderboard/results/idm.json (cross-v0), paired by seed. About 5 minutes on 2 cores.
set -euo pipefail
out=baselines/headroom/cross-flow
for u in 4.5 5 5.5 6 6.5 7 8 10; do
  udssc-bench evaluate --env cross --policy followerstopper --fs-u-mps $u --reward flow \
    --episodes 10 --out $out/followerstopper-u$u.json
done
