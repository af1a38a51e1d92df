"""The figure-eight layouts' tables from the `evaluate` files beside this script: each policy
paired against IDM by seed (the same seeds, so the same starts), with the degenerate rule and the
headroom check. Writes the tables into README.md between its markers; ``--check`` fails when the
README differs from what the files give (tests/test_scene_reports.py runs it)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from udssc_bench.markdown_block import report_main
from udssc_bench.scene_report import idm_line, policy_table

HERE = Path(__file__).resolve().parent
LAYOUTS = {"cross-7agents": "7 humans + 7 controlled (Flow's figureeight1)",
           "cross-14agents": "14 controlled (Flow's figureeight2)"}  # fmt: skip
POLICIES = ("park", "crawl", "floor", "random", "zero", "cap4", "followerstopper",
            "followerstopper-u6.5", "pi")  # fmt: skip
BEGIN, END = "<!-- tables: begin -->", "<!-- tables: end -->"


def load(tag: str, policy: str) -> dict:
    return json.loads((HERE / f"{tag}-{policy}.json").read_text())


def tables() -> str:
    out = []
    for tag, title in LAYOUTS.items():
        idm = load(tag, "idm")
        rows = {policy: load(tag, policy) for policy in POLICIES}
        out += [f"### {title}", "", idm_line(idm), "", *policy_table(idm, rows), ""]
    return "\n".join(out)


if __name__ == "__main__":
    sys.exit(report_main(HERE / "README.md", BEGIN, END, tables, __file__))
