#!/usr/bin/env bash
# protocol-v4's entries scored again, from the repository root (2 cores: about 45 minutes), to
# record the efficiency figures beside every score (throughput, mean speed, fuel per seed, paired
# against IDM) and to add the cap4 row to the degenerate scores. Nothing else changes: the same
# tracks, seeds, policy files and alphas play the same episodes bit for bit, so every return is
# what run.sh wrote. Circle's and Cross's rows are played again here instead of carried from
# protocol-v3, for their efficiency figures.
set -euo pipefail
out=baselines/protocol-v4
udssc-bench leaderboard degenerate --rows cap4 --workers 2
udssc-bench score baselines/submissions/idm --baseline --replace --workers 2 --json \
  > $out/score-idm.json
for entry in es-seed es-randomized ppo-state es-city ppo-clone ppo-es dagger-es; do
  udssc-bench score baselines/submissions/$entry --replace --workers 2 --json \
    > $out/score-$entry.json
done
udssc-bench leaderboard build
