"""The table "Where the shield's driver's conflicts come from" in conflicts/README.md, from the
trace files beside it (``conflicts.sh``), each row paired against unshielded IDM's returns on the
same seeds (``leaderboard/results/idm.json``).

    python baselines/safety/conflicts_report.py [--check]
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from udssc_bench.evaluation.stats import paired_difference
from udssc_bench.markdown_block import report_main

HERE = Path(__file__).parent / "conflicts"
README = HERE / "README.md"
IDM = Path("leaderboard/results/idm.json")
BEGIN, END = "<!-- table: begin (conflicts_report.py) -->", "<!-- table: end -->"


def _idm_returns(idm: dict, track: str, condition: str, seeds: list[int]) -> np.ndarray:
    t = idm["tracks"][track]
    block = t if condition == "nominal" else t["twin"]
    by_seed = dict(zip(t["seeds"], block["returns"], strict=True))
    return np.array([by_seed[s] for s in seeds])


def _fmt(x: float | None, spec: str = ".2f") -> str:
    return "–" if x is None else format(x, spec)


def table() -> str:
    idm = json.loads(IDM.read_text())
    rows = [json.loads(p.read_text()) for p in sorted(HERE.glob("*.json"))]
    rows.sort(
        key=lambda r: (r["track"], r["condition"], r["shield"], bool(r.get("lead_decel")),
                       r["margin_m"])
    )  # fmt: skip
    lines = [
        "| track | condition | shield | margin [m] | leader's braking fed forward | seeds "
        "| floor it: return | vs IDM (paired) "
        "| conflicts [s/agent-h] | collisions | conflict steps: gap < s₀ | leader braking ≥ 3 m/s² "
        "| new leader | median gap [m] |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        s = r["summary"]
        mine = np.array([e["return"] for e in r["episodes"]])
        base = _idm_returns(idm, r["track"], r["condition"], r["seeds"])
        d = paired_difference(mine, base)
        seeds = f"{r['seeds'][0]}–{r['seeds'][-1]}"
        ci = f"{d['mean']:+.1f} [{d['ci95'][0]:+.1f}, {d['ci95'][1]:+.1f}]"
        shares = " | ".join(
            _fmt(s[k], ".0%")
            for k in ("share_gap_under_s0", "share_leader_braking_3", "share_new_leader")
        )
        decel = "on" if r.get("lead_decel") else "off"
        lines.append(
            f"| {r['track']} | {r['condition']} | {r['shield']} | {r['margin_m']:g} | {decel} "
            f"| {seeds} | {s['mean_return']:.1f} | {ci} | {s['conflict_rate_s_per_agent_h']:.1f} "
            f"| {s['collisions']} | {shares} | {_fmt(s['median_gap_m'])} |"
        )
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    raise SystemExit(report_main(README, BEGIN, END, table, "baselines/safety/conflicts_report.py"))
