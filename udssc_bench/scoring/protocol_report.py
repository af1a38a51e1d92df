"""The tables of a protocol's page in ``baselines/protocol-v*/README.md`` from its results files
(no SUMO): every entry under the safety rule on the protocol's tracks, the degenerate rows as
entries, and where the results were scored. The reports beside those pages call these."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

from udssc_bench.evaluation.stats import paired_difference, paired_text
from udssc_bench.scoring.protocol import SAFETY, SAFETY_SEEDS
from udssc_bench.scoring.safety import not_ranked
from udssc_bench.scoring.twins import efficiency_parts, standing_text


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


def entries_table(results: list[dict], track_ids: Sequence[str]) -> list[str]:
    """Markdown lines: every entry but IDM on each of ``track_ids`` under the safety rule, its
    gains nominal and on the twin, its safety figures, whether it is ranked and whether it
    meets the safety issue's target (:func:`target_met`)."""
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
    for tid in track_ids:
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


def degenerate_table(path: Path, track_ids: Sequence[str]) -> list[str]:
    """Markdown lines: the degenerate rows of the scores file ``path`` on each of
    ``track_ids``, as entries under the rule."""
    data = json.loads(path.read_text())
    lines = [
        "",
        "### The degenerate rows as entries (on the track's own seeds)",
        "",
        "| track | policy | vs IDM | throughput vs IDM | under the rule |",
        "|---|---|---|---|---|",
    ]
    for tid in track_ids:
        for name, t in data["tracks"].get(tid, {}).items():
            nominal = paired_difference(t["returns"], t["idm_returns"])
            lines.append(
                f"| {tid} | {name} | {_pair(nominal)} | {_throughput(t)} | {standing_text(t)} |"
            )
    return lines


def provenance(results: list[dict], carried_from: str) -> list[str]:
    """Markdown lines: the commits, SUMO and package versions the results were scored at."""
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
            f"{carried_from} provenance is in each file's `carried_provenance`)."
            for c, s, v in seen
        ),
    ]


def report(
    readme: Path,
    results: list[dict],
    degenerate: Path,
    track_ids: Sequence[str],
    carried_from: str,
    check: bool,
) -> None:
    """Write (or with ``check``, compare) ``readme``'s generated block: :func:`entries_table`,
    :func:`degenerate_table` and :func:`provenance` on ``track_ids``; exits with the command
    to run when the page is stale."""
    import sys

    from udssc_bench.markdown_block import update_block

    lines = entries_table(results, track_ids)
    lines += degenerate_table(degenerate, track_ids)
    lines += provenance(results, carried_from)
    begin, end = "<!-- tables: begin (report.py) -->", "<!-- tables: end -->"
    if not update_block(readme, begin, end, "\n".join(lines) + "\n", check=check):
        sys.exit(f"{readme} is stale: run python {readme.parent / 'report.py'}")
