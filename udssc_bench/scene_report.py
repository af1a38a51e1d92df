"""A scene's degenerate and headroom table from ``udssc-bench evaluate`` files: each policy paired
against IDM by seed (the same seeds, so the same starts), with the degenerate rule (below IDM or
collided) and the headroom check (a privileged reference above IDM with a paired 95 % interval
above zero and no collision). Shared by the scene reports in ``baselines/scenes/``.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from udssc_bench.evaluation.degenerate import DEGENERATE
from udssc_bench.evaluation.stats import paired_difference, paired_text


def _kind_and_verdict(policy: str, r: dict, idm: dict, diff: dict) -> tuple[str, str]:
    name = policy.split("-u")[0]  # "followerstopper-u6.5": FollowerStopper at U = 6.5 m/s
    if name in DEGENERATE:
        rule = DEGENERATE[name].rule
        holds = r["collisions"] > 0 or r["mean_return"] < idm["mean_return"]
        verdict = ("below IDM or collided" if holds else "**beats IDM**") if rule else ""
        return ("degenerate" if rule else "degenerate (context)"), verdict
    if r["collisions"]:
        return "privileged reference", "collides"
    if diff["ci95"][0] > 0:
        return "privileged reference", "headroom: beats IDM, CI above 0"
    return "privileged reference", "no headroom shown"


def policy_table(
    idm: dict,
    rows: dict[str, dict],
    metrics: Sequence[tuple[str, str, str]] = (),
) -> list[str]:
    """Markdown lines: one row per policy of ``rows`` (name → its evaluate result), paired
    against ``idm``'s, with the mean of each of ``metrics`` ((key in the results' ``metrics``,
    column title, format)) beside IDM's in brackets."""
    extra_head = "".join(f" {title} (IDM) |" for _, title, _ in metrics)
    lines = [
        "| policy | kind | mean return | vs IDM (paired, 95 % CI) | seeds above IDM | "
        f"mean speed [m/s] |{extra_head} collisions | conflicts [s/agent-h] | verdict |",
        "|---|---|---|---|---|---|" + "---|" * len(metrics) + "---|---|---|",
    ]
    for policy, r in rows.items():
        if r["seeds"] != idm["seeds"]:
            raise ValueError(f"{policy} was played on other seeds than IDM")
        diff = paired_difference(r["returns"], idm["returns"])
        above = int(np.sum(np.array(r["returns"]) > np.array(idm["returns"])))
        kind, verdict = _kind_and_verdict(policy, r, idm, diff)
        rate = r.get("conflict_rate_s_per_agent_h")
        extra = "".join(
            f" {format(r['metrics'][key], fmt)} ({format(idm['metrics'][key], fmt)}) |"
            for key, _, fmt in metrics
        )
        lines.append(
            f"| {policy} | {kind} | {r['mean_return']:.1f} | {paired_text(diff)} | "
            f"{above} of {len(idm['seeds'])} | {r['mean_speed_mps']:.2f} |{extra} "
            f"{r['collisions']} | {'–' if rate is None else f'{rate:.1f}'} | {verdict} |"
        )
    return lines


def idm_line(idm: dict) -> str:
    """IDM's own figures, one sentence."""
    return (
        f"IDM: {idm['mean_return']:.1f} [{idm['ci95'][0]:.1f}, {idm['ci95'][1]:.1f}], "
        f"mean speed {idm['mean_speed_mps']:.2f} m/s, {idm['collisions']} collisions, "
        f"seeds {idm['seeds'][0]}–{idm['seeds'][-1]}."
    )


def layout_tables(
    here: Path,
    layouts: dict[str, str],
    policies: Sequence[str],
    metrics: Sequence[tuple[str, str, str]] = (),
) -> str:
    """A scene report's tables from the ``evaluate`` files in ``here``: per layout (the files'
    prefix → its heading) that has ``<prefix>-idm.json``, IDM's line and :func:`policy_table`
    of the ``policies`` whose ``<prefix>-<policy>.json`` exist."""
    import json

    lines: list[str] = []
    for prefix, heading in layouts.items():
        if not (here / f"{prefix}-idm.json").exists():
            continue  # a layout not played yet
        idm = json.loads((here / f"{prefix}-idm.json").read_text())
        rows = {
            p: json.loads((here / f"{prefix}-{p}.json").read_text())
            for p in policies
            if (here / f"{prefix}-{p}.json").exists()
        }
        lines += [heading, "", idm_line(idm), "", *policy_table(idm, rows, metrics), ""]
    return "\n".join(lines)


def learned_table(here: Path, heading: str = "### Learned entries") -> str:
    """The learned runs in ``here`` (each sub-folder with a ``verdict.json``: ``udssc-bench
    train``'s, on the held-out verdict seeds), one row per run and condition: the paired gain
    over IDM with its 95 % interval, seeds above IDM, mean speed, conflicts and collisions
    (policy / IDM), whether it holds and, behind a shield, the gain over the shield's own
    driver. A run's policy replayed behind another shield (``verdict-<shield>.json`` beside it,
    by ``baselines/es/verdict_of.py``) gets rows of its own. Empty when no run has a verdict."""
    import json

    files = sorted(here.glob("*/verdict.json")) + sorted(here.glob("*/verdict-*.json"))
    files.sort(key=lambda f: f.parent.name)  # stable: each run's own verdict first
    if not files:
        return ""
    lines = [
        heading,
        "",
        "| run | shield | condition | vs IDM (paired, 95 % CI) | seeds above IDM | "
        "mean speed [m/s] (IDM) | conflicts [s/agent-h] (IDM) | collisions (IDM) | holds | "
        "vs the shield's driver |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for file in files:
        run, v = file.parent, json.loads(file.read_text())
        shield = v.get("shield") or "none"
        for cond in ("nominal", "twin"):
            c = v[cond]
            speed, rate, hits = (
                c["mean_speed_mps"],
                c["conflict_rate_s_per_agent_h"],
                c["collisions"],
            )
            driver = paired_text(c.get("vs_shield_driver"))
            lines.append(
                f"| `{run.name}/` | {shield} | {cond} | {paired_text(c['gain'])} | "
                f"{c['above_idm']} of {len(v['seeds'])} | {speed[0]:.2f} ({speed[1]:.2f}) | "
                f"{rate[0]:.1f} ({rate[1]:.1f}) | {hits[0]} ({hits[1]}) | "
                f"{'yes' if c['holds'] else 'no'} | {driver} |"
            )
    seeds = v["seeds"]
    lines += ["", f"Held-out seeds {seeds[0]}–{seeds[-1]}, nominal and on the scene's twin."]
    return "\n".join(lines) + "\n"
