"""The reproducibility table from the `evaluate` files beside this script: per variant and
scene, how many seeds' returns differ from the pinned environment's, by how much at most, and
the change of the mean. Writes README.md's table between its markers; ``--check`` fails when the
README differs from what the files give (tests/test_scene_reports.py runs it)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from udssc_bench.markdown_block import report_main

HERE = Path(__file__).resolve().parent
SCENES = ("circle", "cross", "udssc")
VARIANTS = {
    "again": "the pinned environment, run again",
    "no-numba": "numba off (UDSSC_BENCH_NUMBA=0): the numpy paths",
    "torch": "the safetensors file through torch instead of the ONNX file",
    "numpy-2.3.5": "numpy 2.3.5 instead of 2.4.6",
    "opencv-python-headless-4.11.0.86": "OpenCV 4.11 instead of 5.1",
    "onnxruntime-1.24.4": "onnxruntime 1.24.4 instead of 1.32.0",
}
BEGIN, END = "<!-- table: begin -->", "<!-- table: end -->"


def table() -> str:
    base = {s: json.loads((HERE / f"pinned-{s}.json").read_text()) for s in SCENES}
    lines = [
        "| variant | scene | seeds | seeds that differ | largest difference | "
        "mean: pinned → variant |",
        "|---|---|---|---|---|---|",
    ]
    for variant, what in VARIANTS.items():
        for scene in SCENES:
            path = HERE / f"{variant}-{scene}.json"
            if not path.exists():
                continue
            r, b = json.loads(path.read_text()), base[scene]
            assert r["seeds"] == b["seeds"], (variant, scene)
            diffs = [abs(x - y) for x, y in zip(r["returns"], b["returns"], strict=True)]
            n = sum(d > 0 for d in diffs)
            lines.append(
                f"| {what} | {r['env']} | {len(diffs)} | {n} | {max(diffs):.3g} | "
                f"{b['mean_return']:.2f} → {r['mean_return']:.2f} |"
            )
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(report_main(HERE / "README.md", BEGIN, END, table, __file__))
