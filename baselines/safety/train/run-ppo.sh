#!/usr/bin/env bash
# PPO-Lagrangian against plain PPO at the same budget (baselines/safety/README.md), as run.sh
# does for ES: ppo-state's Circle policy (the state vector) fine-tuned for 40 iterations on the
# flow objective under randomised faults, without and with a cost limit, unshielded and behind
# ttc; each run ends with its verdict (10 held-out seeds, nominal and twin). From the repository
# root. Scaled to 2 cores: 40 iterations of 1200 decisions, one run seed.
set -euo pipefail
here=baselines/safety/train
common=(--algo ppo --env circle --observation state --reward flow --randomize all
        --iterations 40 --seed 0 --init-policy baselines/submissions/ppo-state/circle-state.safetensors
        --workers "${WORKERS:-2}")
udssc-bench train "${common[@]}" --out "$here/ppo-plain" > "$here/ppo-plain.log" 2>&1
udssc-bench train "${common[@]}" --ppo-cost-limit 0.5 --out "$here/ppo-lagrange" \
  > "$here/ppo-lagrange.log" 2>&1
udssc-bench train "${common[@]}" --shield ttc --out "$here/ppo-shield" > "$here/ppo-shield.log" 2>&1
udssc-bench train "${common[@]}" --shield ttc --ppo-cost-limit 0.5 --out "$here/ppo-shield-lagrange" \
  > "$here/ppo-shield-lagrange.log" 2>&1
