#!/usr/bin/env bash
# udssc-v2 with 4 agents: FollowerStopper's U on a finer grid (20 tuning seeds), then the tuned U
# alone, with junction or lane-change courtesy, and jam absorption on seeds 0–29 (refine.py's docstring).
# Run from the repository root; writes refine.json beside this script.
set -euo pipefail
here=baselines/headroom/refine-4agents
python "$here/refine.py" --workers "${WORKERS:-2}" > "$here/refine.json.tmp"
mv "$here/refine.json.tmp" "$here/refine.json"
