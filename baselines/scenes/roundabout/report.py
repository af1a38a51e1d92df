"""udssc-roundabout-v0's tables from the `evaluate` files beside this script (run.sh): each
policy paired against IDM by seed, with the degenerate rule and the headroom check, and the
scene-native figures (Jang et al. report the average and the maximum travel time; here each
episode's mean and maximum, averaged over the seeds; outflow beside them). Writes them into
README.md between its markers; ``--check`` fails when the README differs from what the files
give (tests/test_scene_reports.py runs it)."""

from __future__ import annotations

import sys
from pathlib import Path

from udssc_bench.markdown_block import report_main
from udssc_bench.scene_report import layout_tables, learned_table

HERE = Path(__file__).resolve().parent
POLICIES = ("park", "crawl", "floor", "random", "zero", "cap4", "followerstopper",
            "followerstopper-u6", "followerstopper-u8", "pi")  # fmt: skip
METRICS = (
    ("mean_travel_time_s", "mean travel time [s]", ".1f"),
    ("max_travel_time_s", "max travel time [s]", ".1f"),
    ("outflow_veh_per_h", "outflow [veh/h]", ".0f"),
)
BEGIN, END = "<!-- tables: begin -->", "<!-- tables: end -->"


LAYOUTS = {"roundabout": "### Jang's inflows: 150 veh/h from the north, 200 from the west"}


def tables() -> str:
    return layout_tables(HERE, LAYOUTS, POLICIES, METRICS) + learned_table(HERE)


if __name__ == "__main__":
    sys.exit(report_main(HERE / "README.md", BEGIN, END, tables, __file__))
