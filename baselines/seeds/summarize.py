"""Summarise run.sh: per layout and number of seeds n, the policy's score as torch and as ONNX,
their difference, and the paired 95 % CI half-width of policy − IDM (the track's resolution);
then per layout the spread of the per-seed differences ONNX − torch against the spread of
policy − IDM. Both the mean difference and the half-width shrink as 1/√n, so their ratio does not
depend on n: in expectation it is about 0.8·sd(ONNX − torch) / (t·sd(policy − IDM))."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from udssc_bench.evaluation.stats import mean_ci95, t_quantile_975

LAYOUTS = ("four", "high")


def _returns(out: Path, layout: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """IDM's, the torch run's and the ONNX run's returns of one layout, per seed."""
    idm, torch_, onnx = (
        np.asarray(json.loads((out / f"{layout}-{k}.json").read_text())["returns"])
        for k in ("idm", "torch", "onnx")
    )
    return idm, torch_, onnx


BY_SEEDS = (
    "layout | seeds | IDM | torch | ONNX | ONNX − torch | paired CI half-width (torch − IDM) "
    "| ratio | seeds that differ"
)
SPREADS = (
    "layout | sd(ONNX − torch) | sd(torch − IDM) | their ratio | largest seed difference "
    "| expected ratio of the mean difference to the half-width (any n)"
)


def _header(columns: str) -> None:
    """A markdown table's header row (columns separated by " | ") and its rule."""
    print(f"| {columns} |")
    print("|" + "---|" * (columns.count("|") + 1))


def main(folder: str) -> None:
    runs = {layout: _returns(Path(folder), layout) for layout in LAYOUTS}
    _header(BY_SEEDS)
    for layout, (idm, torch_, onnx) in runs.items():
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
    print()
    _header(SPREADS)
    for layout, (idm, torch_, onnx) in runs.items():
        sd_bits, sd_pair = np.std(onnx - torch_, ddof=1), np.std(torch_ - idm, ddof=1)
        expected = np.sqrt(2 / np.pi) * sd_bits / (t_quantile_975(len(idm) - 1) * sd_pair)
        print(
            f"| {layout} | {sd_bits:.2f} | {sd_pair:.2f} | {sd_bits / sd_pair:.2f} | "
            f"{np.max(np.abs(onnx - torch_)):.2f} | {expected:.2f} |"
        )


if __name__ == "__main__":
    main(sys.argv[1])
