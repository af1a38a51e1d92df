"""The two tables of README.md from ``circle/robustness.json`` and ``cross/robustness.json``
(`udssc-bench robustness`, run.sh): per condition IDM's mean return, each policy's paired
difference to IDM (95 % interval) and its collisions, and the last policy's paired difference to
the nominal-trained one. ``--check`` fails when the README differs from what the files give
(tests/test_scene_reports.py runs it)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from udssc_bench.evaluation.stats import paired_text
from udssc_bench.markdown_block import report_main

HERE = Path(__file__).resolve().parent
BEGIN, END = "<!-- tables: begin (report.py) -->", "<!-- tables: end -->"
SCENES = (  # heading, folder, (policy key, column label), the policy compared with "nominal"
    ("Circle", "circle", (("nominal", "nominal-trained"), ("randomized", "randomised-trained")),
     "randomized"),
    ("Cross (a second randomised trial, run seed 2, after the first failed; "
     "`baselines/es/cross-randomized-all-s2`)", "cross",
     (("nominal", "nominal-trained"), ("randomized", "randomised (seed 1)"),
      ("randomized-s2", "randomised (seed 2)")), "randomized-s2"),
)  # fmt: skip


def table(folder: str, policies: tuple[tuple[str, str], ...], last: str) -> list[str]:
    """One scene's rows: condition, IDM, then per policy its mean return, paired gain and
    collisions, then ``last`` − nominal."""
    d = json.loads((HERE / folder / "robustness.json").read_text())
    head = ["condition", "IDM"]
    for _, label in policies:
        head += [label, "vs IDM (paired)", "coll."]
    head.append(f"{dict(policies)[last]} − nominal-trained")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for condition, row in d["conditions"].items():
        cells = [condition, f"{row['idm']['mean']:.1f}"]
        for key, _ in policies:
            p = row[key]
            cells += [f"{p['mean']:.1f}", paired_text(p["vs_idm"]), str(p["collisions"])]
        cells.append(paired_text(row[last].get("vs_nominal")))
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def tables() -> str:
    out: list[str] = []
    for heading, folder, policies, last in SCENES:
        out += [f"{heading}:", "", *table(folder, policies, last), ""]
        out += [f"![{folder}: gain over IDM under each perturbation]({folder}/robustness.png)", ""]
    return "\n".join(out)


if __name__ == "__main__":
    sys.exit(report_main(HERE / "README.md", BEGIN, END, tables, __file__))
