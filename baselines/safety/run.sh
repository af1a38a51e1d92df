#!/usr/bin/env bash
# Every scored track's dynamics under each shield (shield_cost.py's docstring); from the repository
# root, writes one JSON per track beside this script. Scaled to 2 cores: the loops on their 10
# protocol seeds, the city on 10 of its 30 (0–9), the high share on 3 with IDM and floor-it only.
set -euo pipefail
here=baselines/safety
for t in circle-v0 cross-v0; do
  python "$here/shield_cost.py" --track "$t" --seeds 0:10 --workers "${WORKERS:-2}" > "$here/cost-$t.json.tmp"
  mv "$here/cost-$t.json.tmp" "$here/cost-$t.json"
done
python "$here/shield_cost.py" --track udssc-v2 --seeds 0:10 --drivers idm,floor-full,floor,absorb \
  --workers "${WORKERS:-2}" > "$here/cost-udssc-v2.json.tmp"
mv "$here/cost-udssc-v2.json.tmp" "$here/cost-udssc-v2.json"
python "$here/shield_cost.py" --track udssc-highshare-state-v2 --seeds 0:3 --drivers idm,floor-full \
  --twin-drivers idm,floor-full --workers "${WORKERS:-2}" > "$here/cost-udssc-highshare-state-v2.json.tmp"
mv "$here/cost-udssc-highshare-state-v2.json.tmp" "$here/cost-udssc-highshare-state-v2.json"
