#!/usr/bin/env bash
# What moves a score between installs: the same policy files evaluated on the same seeds in
# environments that differ from the pinned one (udssc_bench/scoring/constraints.txt) in one
# package each, with numba off, and through the other policy path (torch instead of ONNX).
# From the repository root, with the pinned environment active (it runs the "pinned" rows);
# the other environments are made in $TMPDIR. About 15 minutes on 2 cores.
set -euo pipefail
here=baselines/reproducibility
root=$(pwd)
tmp=${TMPDIR:-/tmp}/udssc-repro
mkdir -p "$tmp"
evaluate() {  # variant, python, then evaluate's arguments
  local variant=$1 py=$2; shift 2
  for spec in "circle circle-v0 circle 10" "cross cross-v0 cross 10" "udssc udssc-v2 dagger 5"; do
    set -- $spec
    local policy=baselines/submissions/es-seed/$3.onnx alpha=0.7
    if [ "$3" = dagger ]; then policy=baselines/submissions/dagger-es/udssc.onnx; alpha=0.3; fi
    if [ "${SAFETENSORS:-0}" = 1 ]; then policy=${policy%.onnx}.safetensors; fi
    [ -f "$here/$variant-$1.json" ] && continue  # delete the file to play it again
    "$py" -m udssc_bench.cli evaluate --env "$2" --reward flow --alpha "$alpha" \
      --policy "$policy" --episodes "$4" --json --out "$here/$variant-$1.json" > /dev/null
  done
}
evaluate pinned python
evaluate again python
UDSSC_BENCH_NUMBA=0 evaluate no-numba python
SAFETENSORS=1 evaluate torch python
for change in "numpy==2.3.5" "opencv-python-headless==4.11.0.86" "onnxruntime==1.24.4"; do
  name=${change%%==*}-${change##*==}
  venv=$tmp/$name
  if [ ! -x "$venv/bin/python" ]; then
    python -m venv "$venv"
    "$venv/bin/pip" install -q torch==2.13.0  # the CPU build first, as the README installs it
    grep -v "^${change%%==*}==" udssc_bench/scoring/constraints.txt | grep -v "^torch==" \
      > "$venv/constraints.txt"
    "$venv/bin/pip" install -q -c "$venv/constraints.txt" "$change" -e "$root[leaderboard,train,fast]"
  fi
  evaluate "$name" "$venv/bin/python"
done
python "$here/report.py"
