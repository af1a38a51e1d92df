"""Summarise run.sh: per layout and number of seeds n, the policy's score as torch and as ONNX,
their difference, and the paired 95 % CI half-width of policy − IDM (the track's resolution)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from udssc_bench.evaluation.stats import mean_ci95


def main(folder: str) -> None:
    out = Path(folder)
    print(
        "| layout | seeds | IDM | torch | ONNX | ONNX − torch | paired CI half-width (torch − IDM) "
        "| ratio | seeds that differ |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for layout in ("four", "high"):
        idm, torch_, onnx = (
            np.asarray(json.loads((out / f"{layout}-{k}.json").read_text())["returns"])
            for k in ("idm", "torch", "onnx")
        )
        for n in (10, 20, 30):
            if n > len(idm):
                continue
            _, lo, hi = mean_ci95(torch_[:n] - idm[:n])
            half = (hi - lo) / 2
            delta = float(onnx[:n].mean() - torch_[:n].mean())
            moved = int(np.sum(np.abs(onnx[:n] - torch_[:n]) > 1e-6))
            print(
                f"| {layout} | {n} | {idm[:n].mean():.1f} | {torch_[:n].mean():.1f} | "
                f"{onnx[:n].mean():.1f} | {delta:+.2f} | {half:.2f} | {abs(delta) / half:.2f} | "
                f"{moved} of {n} |"
            )


if __name__ == "__main__":
    main(sys.argv[1])
