"""protocol-v5's tables in baselines/protocol-v5/README.md, from the committed results
(``leaderboard/results/*.json`` and ``leaderboard/references/degenerate.json``; no SUMO).

    python baselines/protocol-v5/report.py [--check]

``--check`` fails when the README is not what the files give.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from udssc_bench.evaluation.stats import paired_difference, paired_text
from udssc_bench.markdown_block import update_block
from udssc_bench.scoring.leaderboard import load_results
from udssc_bench.scoring.protocol import SAFETY, SAFETY_SEEDS, TRACK_IDS
from udssc_bench.scoring.safety import not_ranked
from udssc_bench.scoring.twins import efficiency_parts, standing_text

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "baselines" / "protocol-v5" / "README.md"
BEGIN, END = "<!-- tables: begin (report.py) -->", "<!-- tables: end -->"


def _above(p: dict | None) -> str:
    return "" if not p or p["ci95"][0] <= 0 else " **CI > 0**"


def _pair(p: dict | None) -> str:
    return paired_text(p) + _above(p)


def _safety(t: dict) -> tuple[str, str]:
    parts = [t["safety"].get(c) for c in ("nominal", "twin")]
    coll = " / ".join("–" if p is None else f"{p['collisions']} of {p['episodes']}" for p in parts)
    rate = " / ".join(
        "–" if p is None else f"{p['conflict_rate']:.1f} ({p['limit']:.1f})" for p in parts
    )
    return coll, rate


def _throughput(t: dict) -> str:
    parts = [p for p in efficiency_parts(t) if p.startswith("throughput")]
    return parts[0].removeprefix("throughput ") if parts else "–"


def target_met(t: dict) -> bool:
    """The issue's target on one track: ranked under the rule, and the paired gain over IDM
    above zero nominal and on the twin."""
    twin = t.get("twin") or {}
    nominal = paired_difference(t["returns"], t["idm_returns"])
    return (
        not not_ranked(t)
        and nominal["ci95"][0] > 0
        and twin.get("status") == "ok"
        and twin["vs_idm"]["ci95"][0] > 0
    )


def entries_table(results: list[dict]) -> list[str]:
    lines = [
        "### Every entry under the safety rule",
        "",
        "Gains are paired against unshielded IDM on the track's seeds (10 on the loops, 30 in the "
        "city), with 95 % bootstrap intervals. Collisions and conflict rates count the track's "
        f"and the {len(SAFETY_SEEDS)} fresh seeds, nominal / twin, the rate's limit in brackets "
        f"(max of {SAFETY.factor:g} × IDM's and {SAFETY.floor_s_per_agent_h:g}). "
        "Target: ranked, and both gains above zero.",
        "",
        "| track | entry | shield | nominal vs IDM | twin vs IDM | nominal / twin vs the "
        "shield's driver | collisions | conflicts [s/agent-h] (limit) | throughput vs IDM | "
        "ranked | target |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for tid in TRACK_IDS:
        for r in sorted(results, key=lambda r: r["submission"]["name"]):
            t = r["tracks"].get(tid)
            if not t or t.get("status") != "ok" or r["submission"]["name"] == "idm":
                continue
            twin = t.get("twin") or {}
            nominal = paired_difference(t["returns"], t["idm_returns"])
            driver = "–"
            if t.get("shield_driver"):
                tw = (twin.get("shield_driver") or {}).get("vs_driver")
                driver = f"{_pair(t['shield_driver']['vs_driver'])} / {_pair(tw)}"
            coll, rate = _safety(t)
            why = not_ranked(t)
            lines.append(
                f"| {tid} | {r['submission']['name']} | {t.get('shield', 'none')} | "
                f"{_pair(nominal)} | {_pair(twin.get('vs_idm'))} | {driver} | {coll} | {rate} | "
                f"{_throughput(t)} | {'yes' if not why else 'no: ' + '; '.join(why)} | "
                f"{'**met**' if target_met(t) else 'no'} |"
            )
    return lines


def degenerate_table(path: Path) -> list[str]:
    data = json.loads(path.read_text())
    lines = [
        "",
        "### The degenerate rows as entries (on the track's own seeds)",
        "",
        "| track | policy | vs IDM | throughput vs IDM | under the rule |",
        "|---|---|---|---|---|",
    ]
    for tid in TRACK_IDS:
        for name, t in data["tracks"].get(tid, {}).items():
            nominal = paired_difference(t["returns"], t["idm_returns"])
            lines.append(
                f"| {tid} | {name} | {_pair(nominal)} | {_throughput(t)} | {standing_text(t)} |"
            )
    return lines


def provenance(results: list[dict]) -> list[str]:
    seen = sorted(
        {
            (r.get("git_commit"), r.get("sumo_version"), r.get("udssc_bench_version"))
            for r in results
        }
    )
    return [
        "",
        *(
            f"Scored at commit {c}, SUMO {s}, udssc-bench {v} (carried tracks: their "
            "protocol-v4 provenance is in each file's `carried_provenance`)."
            for c, s, v in seen
        ),
    ]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="fail if the README is out of date")
    args = ap.parse_args()
    results = load_results(ROOT / "leaderboard" / "results")
    lines = entries_table(results)
    lines += degenerate_table(ROOT / "leaderboard" / "references" / "degenerate.json")
    lines += provenance(results)
    ok = update_block(README, BEGIN, END, "\n".join(lines) + "\n", check=args.check)
    if not ok:
        sys.exit(f"{README} is stale: run python baselines/protocol-v5/report.py")


if __name__ == "__main__":
    main()
