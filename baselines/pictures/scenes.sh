#!/usr/bin/env bash
# The scene thumbnails on the front page and the env pages: each scene from above after 30 s of
# IDM from seed 0 (humans white, the augmented vehicles red).
set -euo pipefail
cd "$(dirname "$0")/../.."
for env in circle cross udssc merge udssc-roundabout bottleneck; do
  udssc-bench plot scene --env "$env" --seed 0 --steps 30 --out "baselines/pictures/scene-$env.png"
done
