"""merge-v0's tables from the `evaluate` files beside this script (run.sh): each policy paired
against IDM by seed, with the degenerate rule and the headroom check, and the scene-native
figures (Flow scores the merge by mean speed; outflow and travel time beside it). Writes them into
README.md between its markers; ``--check`` fails when the README differs from what the files give
(tests/test_scene_reports.py runs it)."""

from __future__ import annotations

import sys
from pathlib import Path

from udssc_bench.markdown_block import report_main
from udssc_bench.scene_report import layout_tables, learned_table

HERE = Path(__file__).resolve().parent
POLICIES = ("park", "crawl", "floor", "random", "zero", "cap4", "followerstopper",
            "followerstopper-u30", "pi")  # fmt: skip
METRICS = (
    ("outflow_veh_per_h", "outflow [veh/h]", ".0f"),
    ("mean_travel_time_s", "travel time [s]", ".1f"),
)
BEGIN, END = "<!-- tables: begin -->", "<!-- tables: end -->"


LAYOUTS = {
    "merge0": "### merge0: 10 % of the highway's arrivals controlled",
    "merge1": "### merge1: 25 % controlled",
    "merge2": "### merge2: 33.3 % controlled",
}


def tables() -> str:
    return layout_tables(HERE, LAYOUTS, POLICIES, METRICS) + learned_table(HERE)


if __name__ == "__main__":
    sys.exit(report_main(HERE / "README.md", BEGIN, END, tables, __file__))
