#!/usr/bin/env bash
# Where the shield's driver's conflicts come from (conflict_trace.py's docstring): floor it behind
# ttc and defensive on Cross (1 agent) and on the figure eight with 7 agents, nominal and twin;
# defensive as it was before it fed the leader's braking forward (--lead-decel off), at its own
# margin (0.5 m), at the host's s0 (2 m) and at 3 m, and defensive as it is. Scaled to 2 cores:
# Cross on seeds 0-4, the figure eight on seeds 0-2.
set -euo pipefail
here=baselines/safety
out=$here/conflicts
mkdir -p "$out"
run() {  # NAME TRACK SEEDS SHIELD [flags...]
  local name=$1; shift
  python "$here/conflict_trace.py" --track "$1" --seeds "$2" --shield "$3" "${@:4}" \
    --out "$out/$name.json" > /dev/null
}
for t in cross-v0:0:5 cross-7agents-state-v0:0:3; do
  track=${t%%:*}; seeds=${t#*:}
  for twin in "" --twin; do
    sfx=${twin:+-twin}
    run "$track-ttc$sfx" "$track" "$seeds" ttc $twin
    for m in 0.5 2 3; do
      run "$track-defensive-before-m$m$sfx" "$track" "$seeds" defensive --lead-decel off --margin "$m" $twin
    done
    run "$track-defensive$sfx" "$track" "$seeds" defensive $twin
  done
done
python "$here/conflicts_report.py"
