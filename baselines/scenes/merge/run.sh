#!/usr/bin/env bash
# Flow's on-ramp merge (merge0: 10 % of the highway's arrivals controlled) as merge-v0, on its
# flow objective, seeds 0-9, on the state vector (the dynamics are the observation's whatever
# it is; the state vector is the cheapest to play). IDM, every degenerate policy and the
# privileged references, each an `evaluate` file; then report.py pairs them against IDM by seed
# and writes README.md's tables. From the repository root; about 10 minutes on 2 cores.
set -euo pipefail
here=baselines/scenes/merge
for policy in idm park crawl floor random zero cap4 followerstopper pi; do
  udssc-bench evaluate --env merge --observation state --policy "$policy" --episodes 10 \
    --json --out "$here/merge0-$policy.json" > /dev/null
done
# FollowerStopper at the speed limit: the best of U = 20 and 30 on seeds 0-4
udssc-bench evaluate --env merge --observation state --policy followerstopper --fs-u-mps 30 \
  --episodes 10 --json --out "$here/merge0-followerstopper-u30.json" > /dev/null
python "$here/report.py"
# merge1 and merge2 (Flow's 25 % and 33.3 % controlled; the agent cap 1.5 × the expected number)
for layout in "merge1 0.25 72" "merge2 0.3333333333333333 96"; do
  set -- $layout
  for policy in idm park crawl floor random zero cap4 followerstopper pi; do
    udssc-bench evaluate --env merge --observation state --controlled-share "$2" --n-agents "$3" \
      --policy "$policy" --episodes 10 --json --out "$here/$1-$policy.json" > /dev/null
  done
  udssc-bench evaluate --env merge --observation state --controlled-share "$2" --n-agents "$3" \
    --policy followerstopper --fs-u-mps 30 --episodes 10 --json \
    --out "$here/$1-followerstopper-u30.json" > /dev/null
done
python "$here/report.py"
