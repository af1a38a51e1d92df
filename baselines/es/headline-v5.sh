#!/usr/bin/env bash
# The headline command with its defaults, from the repository root: udssc-v2, 4 agents, α 0.3,
# 50 ES iterations of 8 antithetic pairs, starting from dagger-es's raster policy and behind
# the ttc shield (udssc_bench/warmstart.py), ending with its verdict on the held-out seeds
# 700000-700009, nominal and twin, paired against the unshielded host and the shield's own
# driver. Only --out differs from what a user types; the transcript (progress bars dropped)
# goes to train.log beside the run. 2 workers on 2 cores.
set -euo pipefail
out=baselines/es/udssc-v2-headline-v5
udssc-bench train --env udssc --n-agents 4 --out "$out" 2>&1 | tr '\r' '\n' \
  | grep -v '^ES udssc' > "/tmp/headline-v5.log"
mv /tmp/headline-v5.log "$out/train.log"
