#!/usr/bin/env bash
# The randomised-trained state policies (issue #41's target on the loops' state tracks): the seed's
# method on the state vector, trained under --randomize all with es-randomized's α, budget and
# flags (100 iterations on Circle, 50 on Cross), on the flow objective the tracks score; on Cross
# two run seeds, kept by validation return as the sweep keeps trials. From the repository root.
set -euo pipefail
common=(--alpha 0.7 --observation state --reward flow --randomize all --workers 2 --eval-episodes 10)
udssc-bench train --env circle "${common[@]}" --iterations 100 --seed 1 \
  --out baselines/es/circle-state-randomized-all --json > /tmp/circle-state-randomized-all.json
mv /tmp/circle-state-randomized-all.json baselines/es/circle-state-randomized-all/train-result.json
for s in 1 2; do
  udssc-bench train --env cross "${common[@]}" --iterations 50 --seed $s \
    --out baselines/es/cross-state-randomized-all-s$s --json > /tmp/cross-state-s$s.json
  mv /tmp/cross-state-s$s.json baselines/es/cross-state-randomized-all-s$s/train-result.json
done
