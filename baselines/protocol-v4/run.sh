#!/usr/bin/env bash
# protocol-v4's leaderboard, from the repository root (2 cores: about an hour). The city moved
# to udssc-v2 on 30 seeds (4 agents on rasters and on the state vector, the high share on the
# state vector): its tracks are played anew. Circle and Cross are unchanged since protocol-v3
# and keep their results (--carry), for the same policy file at the same alpha.
# protocol-v3's files stay in leaderboard/results/protocol-v3/ and
# leaderboard/references/protocol-v3/degenerate.json.
set -euo pipefail
out=baselines/protocol-v4
udssc-bench leaderboard degenerate --carry leaderboard/references/protocol-v3/degenerate.json \
  --workers 2
udssc-bench score baselines/submissions/idm --baseline --carry leaderboard/results/protocol-v3 \
  --workers 2 --json > $out/score-idm.json
for entry in es-city ppo-state ppo-clone ppo-es dagger-es; do
  udssc-bench score baselines/submissions/$entry --workers 2 \
    $( [ -f leaderboard/results/protocol-v3/$entry.json ] \
       && echo --carry leaderboard/results/protocol-v3 ) --json > $out/score-$entry.json
done
for entry in es-seed es-randomized; do  # the loops only: every track carried
  udssc-bench score baselines/submissions/$entry --carry leaderboard/results/protocol-v3 \
    --workers 2 --json > $out/score-$entry.json
done
udssc-bench leaderboard pictures
udssc-bench leaderboard build
