"""The figure-eight layouts' tables from the `evaluate` files beside this script: each policy
paired against IDM by seed (the same seeds, so the same starts), with the degenerate rule and the
headroom check. Writes the tables into README.md between its markers; ``--check`` fails when the
README differs from what the files give (tests/test_scene_reports.py runs it)."""

from __future__ import annotations

import sys
from pathlib import Path

from udssc_bench.markdown_block import report_main
from udssc_bench.scene_report import layout_tables, learned_table

HERE = Path(__file__).resolve().parent
LAYOUTS = {"cross-7agents": "### 7 humans + 7 controlled (Flow's figureeight1)",
           "cross-14agents": "### 14 controlled (Flow's figureeight2)"}  # fmt: skip
POLICIES = ("park", "crawl", "floor", "random", "zero", "cap4", "followerstopper",
            "followerstopper-u6.5", "pi")  # fmt: skip
BEGIN, END = "<!-- tables: begin -->", "<!-- tables: end -->"


def tables() -> str:
    return layout_tables(HERE, LAYOUTS, POLICIES) + learned_table(HERE)


if __name__ == "__main__":
    sys.exit(report_main(HERE / "README.md", BEGIN, END, tables, __file__))
