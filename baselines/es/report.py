"""README.md's Table I block from the sweep folders' ``table1.md`` (written by
``table1_report.py``): Circle and Cross under the seed's reward, each with the flow objective's
row, and their heatmaps. ``--check`` fails when the README differs from what the files give
(tests/test_scene_reports.py runs it)."""

from __future__ import annotations

import sys
from pathlib import Path

from udssc_bench.markdown_block import report_main

HERE = Path(__file__).resolve().parent
BEGIN, END = "<!-- tables: begin (report.py) -->", "<!-- tables: end -->"
SWEEPS = (("Circle", "table1-circle"), ("Cross", "table1-cross-50it"))


def tables() -> str:
    out: list[str] = []
    for scene, folder in SWEEPS:
        table = HERE / folder / "table1.md"
        if not table.exists():
            continue
        out += [f"### {scene} (`baselines/es/{folder}/`)", "", table.read_text().rstrip(), ""]
        if (HERE / folder / "heatmap-table1.png").exists():
            out += [f"![{scene}: the chosen trials' learning, iteration × α]"
                    f"({folder}/heatmap-table1.png)", ""]  # fmt: skip
    return "\n".join(out)


if __name__ == "__main__":
    sys.exit(report_main(HERE / "README.md", BEGIN, END, tables, __file__))
