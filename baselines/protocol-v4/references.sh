#!/usr/bin/env bash
# The privileged reference on protocol-v4's city tracks, from the repository root: FollowerStopper
# (U = 6 m/s, the headroom map's best with 4 agents and at the high share; α = 1, a decision
# every 0.1 s, the true gap and speeds) on udssc-v2 with 4 and with 30 agents (conflicts priced
# at 20), on the city's 30 seeds, nominal and on the twins' levels (--perturb all). Two at a
# time (2 cores: about 10 minutes).
set -euo pipefail
ref=baselines/references
fs=(udssc-bench evaluate --env udssc-v2 --policy followerstopper --fs-u-mps 6 --episodes 30 --json)
high=(--n-agents 30 --reward-conflict-weight 20)
"${fs[@]}" --out $ref/followerstopper-udssc-v2-4agents.json > /dev/null &
"${fs[@]}" --perturb all --out $ref/twins/followerstopper-udssc-v2-4agents.json > /dev/null &
wait
"${fs[@]}" "${high[@]}" --out $ref/followerstopper-udssc-v2-30agents.json > /dev/null &
"${fs[@]}" "${high[@]}" --perturb all --out $ref/twins/followerstopper-udssc-v2-30agents.json \
  > /dev/null &
wait
