#!/usr/bin/env bash
# protocol-v3's leaderboard, from the repository root (2 cores: about 25 minutes beside a
# training). Circle and Cross moved to the flow objective: their tracks are played anew; the
# city tracks are unchanged since protocol-v2 and keep their results (--carry), scored from the
# same submission files.
# protocol-v2's files stay in leaderboard/results/protocol-v2/ and
# leaderboard/references/protocol-v2/degenerate.json.
set -euo pipefail
out=baselines/protocol-v3
udssc-bench score baselines/submissions/idm --baseline --carry leaderboard/results/protocol-v2 \
  --workers 2 --json > $out/score-idm.json
for entry in es-seed es-randomized ppo-state; do
  udssc-bench score baselines/submissions/$entry --carry leaderboard/results/protocol-v2 \
    --workers 2 --json > $out/score-$entry.json
done
udssc-bench leaderboard degenerate --carry leaderboard/references/protocol-v2/degenerate.json \
  --workers 2
# The privileged references under the flow objective, nominal and on the twins' levels
for env in circle cross; do
  for ref in followerstopper pi; do
    udssc-bench evaluate --env $env --policy $ref --reward flow --episodes 10 \
      --out baselines/references/$ref-$env-v0-flow.json
    udssc-bench evaluate --env $env --policy $ref --reward flow --perturb all --episodes 10 \
      --out baselines/references/twins/$ref-$env-v0-flow.json
  done
done
udssc-bench leaderboard pictures
udssc-bench leaderboard build
