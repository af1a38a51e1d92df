#!/usr/bin/env bash
# How many city seeds a score needs (#23, item 5): one policy scored as safetensors (torch) and as
# ONNX (onnxruntime; actions apart in the last bits) on seeds 0–29 of udssc-v2, beside IDM, on the
# 4-agent layout and the high-share one (30 of 60, conflicts at 20). summarize.py prints, for the
# first 10, 20 and 30 seeds, the two scores' difference against the paired CI half-width (policy
# minus IDM). Run from the repository root; about 25 minutes on 2 cores beside a training.
set -euo pipefail
out=baselines/seeds
n=30
udssc-bench export baselines/es/udssc-v2-state-a0.3-s0/policy.safetensors --out "$out" --stem four
udssc-bench export baselines/es/udssc-v2-highshare-state-a0.3-ft-w100/policy.safetensors \
  --out "$out" --stem high
four=(--env udssc-v2 --observation state --episodes "$n")
high=(--env udssc-v2 --n-agents 30 --reward-conflict-weight 20 --observation state --episodes "$n")
udssc-bench evaluate "${four[@]}" --policy idm --out "$out/four-idm.json"
udssc-bench evaluate "${four[@]}" --alpha 0.3 --policy "$out/four.safetensors" --out "$out/four-torch.json"
udssc-bench evaluate "${four[@]}" --alpha 0.3 --policy "$out/four.onnx" --out "$out/four-onnx.json"
udssc-bench evaluate "${high[@]}" --policy idm --out "$out/high-idm.json"
udssc-bench evaluate "${high[@]}" --alpha 0.3 --policy "$out/high.safetensors" --out "$out/high-torch.json"
udssc-bench evaluate "${high[@]}" --alpha 0.3 --policy "$out/high.onnx" --out "$out/high-onnx.json"
python "$out/summarize.py" "$out" | tee "$out/summary.md"
