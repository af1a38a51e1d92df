"""The figure-eight layouts' tables from the `evaluate` files beside this script: each policy
paired against IDM by seed (the same seeds, so the same starts), with the degenerate rule and the
headroom check. Writes the tables into README.md between its markers; ``--check`` fails when the
README differs from what the files give (tests/test_scene_reports.py runs it)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from udssc_bench.evaluation.degenerate import DEGENERATE
from udssc_bench.evaluation.stats import paired_difference, paired_text
from udssc_bench.markdown_block import update_block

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
        out += [
            f"### {title}",
            "",
            f"IDM: {idm['mean_return']:.1f} [{idm['ci95'][0]:.1f}, {idm['ci95'][1]:.1f}], "
            f"mean speed {idm['mean_speed_mps']:.2f} m/s, {idm['collisions']} collisions, "
            f"seeds {idm['seeds'][0]}–{idm['seeds'][-1]}.",
            "",
            "| policy | kind | mean return | vs IDM (paired, 95 % CI) | seeds above IDM | "
            "mean speed [m/s] | collisions | conflicts [s/agent-h] | verdict |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for policy in POLICIES:
            r = load(tag, policy)
            assert r["seeds"] == idm["seeds"], (tag, policy)
            diff = paired_difference(r["returns"], idm["returns"])
            above = int(np.sum(np.array(r["returns"]) > np.array(idm["returns"])))
            if policy in DEGENERATE:
                rule = DEGENERATE[policy].rule
                kind = "degenerate" if rule else "degenerate (context)"
                holds = r["collisions"] > 0 or r["mean_return"] < idm["mean_return"]
                verdict = ("below IDM or collided" if holds else "**beats IDM**") if rule else ""
            else:
                kind = "privileged reference"
                lo = diff["ci95"][0]
                verdict = (
                    "headroom: beats IDM, CI above 0"
                    if lo > 0 and r["collisions"] == 0
                    else "collides"
                    if r["collisions"]
                    else "no headroom shown"
                )
            rate = r.get("conflict_rate_s_per_agent_h")
            out.append(
                f"| {policy} | {kind} | {r['mean_return']:.1f} | {paired_text(diff)} | "
                f"{above} of {len(idm['seeds'])} | {r['mean_speed_mps']:.2f} | "
                f"{r['collisions']} | {'–' if rate is None else f'{rate:.1f}'} | {verdict} |"
            )
        out.append("")
    return "\n".join(out)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--check", action="store_true", help="fail if README.md is stale")
    args = p.parse_args()
    readme = HERE / "README.md"
    if not update_block(readme, BEGIN, END, tables(), check=args.check):
        print(f"{readme} is stale: python {__file__}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
