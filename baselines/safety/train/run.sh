#!/usr/bin/env bash
# Constrained ES against plain ES at the same budget (baselines/safety/README.md): es-seed's Circle
# policy fine-tuned for 20 iterations on the flow objective under randomised faults, without and
# with a cost limit; each run ends with its verdict (10 held-out seeds, nominal and twin). From
# the repository root. Scaled to 2 cores: 20 iterations, one run seed.
set -euo pipefail
here=baselines/safety/train
common=(--env circle --reward flow --randomize all --iterations 20 --seed 0
        --init-policy baselines/submissions/es-seed/circle.safetensors --workers "${WORKERS:-2}")
udssc-bench train "${common[@]}" --out "$here/plain" > "$here/plain.log" 2>&1
udssc-bench train "${common[@]}" --es-cost-limit 0.5 --out "$here/lagrange" > "$here/lagrange.log" 2>&1
udssc-bench train "${common[@]}" --shield ttc --out "$here/shield" > "$here/shield.log" 2>&1
udssc-bench train "${common[@]}" --shield ttc --es-cost-limit 0.5 --out "$here/shield-lagrange" \
  > "$here/shield-lagrange.log" 2>&1
