"""The published table: ``leaderboard/README.md`` and a static ``leaderboard/index.html``, built
from the committed results files only (so CI can rebuild them and fail when they are stale).

Ranking per track: the entries that keep protocol-v5's safety rule (:mod:`.safety`: no
collision, the conflict-rate limit, throughput not below IDM's), by mean return; those that break
it are shown after them with the reason, unranked (in an archived protocol's results, which
carry no safety block: collision-free entries first). Composite score: the mean over the
protocol's tracks of (R − R_bar) / (R_best − R_bar), R_bar the entry's paired IDM return (for a
shielded entry the better of it and the shield's own driver's) and R_best the best mean return
of any ranked entry on that track (0 = the bar, 1 = the best known); an entry missing a track,
disqualified or unranked on it scores 0 there. Besides the entries: what the
degenerate policies score (``leaderboard/references/degenerate.json``), the privileged reference
controllers (``baselines/references/``) and the archived results of earlier protocols
(``leaderboard/results/<protocol>/``).
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from udssc_bench.evaluation.stats import bootstrap_ci95, paired_text, sign_flip_p
from udssc_bench.scoring.protocol import CARRIED, COMPOSITE_IDS, PROTOCOL_ID, TRACK_IDS, TRACKS
from udssc_bench.scoring.safety import bar_mean_return, not_ranked
from udssc_bench.scoring.twins import (
    efficiency_cell,
    listed,
    rule_holds,
    safety_cells,
    standing_text,
    twin_cell,
    twin_entries,
    twin_holds,
    verdict,
    vs_bar_cell,
)

HEADER = Path(__file__).with_name("leaderboard_header.md")


def load_results(folder: Path, tracks: tuple[str, ...] | None = TRACK_IDS) -> list[dict[str, Any]]:
    """Every ``*.json`` results file directly in ``folder``, each checked as untrusted input
    (:func:`udssc_bench.scoring.results.read_results`; ``tracks=None`` for an archived
    protocol's track ids)."""
    from udssc_bench.scoring.results import read_results

    return [read_results(p, tracks) for p in sorted(folder.glob("*.json"))]


def ranked(results: list[dict], track: str) -> list[dict]:
    """The ok entries of ``track`` that keep the safety rule, best first."""
    rows = [
        r
        for r in results
        if r["tracks"].get(track, {}).get("status") == "ok" and not not_ranked(r["tracks"][track])
    ]

    def key(r: dict) -> tuple:
        t = r["tracks"][track]
        return (t["collisions"] > 0, -t["mean_return"], r["submission"]["name"])

    return sorted(rows, key=key)


def composite(results: list[dict], tracks: Sequence[str] = COMPOSITE_IDS) -> dict[str, float]:
    """Per entry that enters at least one of ``tracks``: the mean over ``tracks`` of its gain
    over IDM as a share of the best entry's gain (0 for a track not entered or failed)."""
    best = {
        tid: max((r["tracks"][tid]["mean_return"] for r in ranked(results, tid)), default=None)
        for tid in tracks
    }
    out = {}
    for r in results:
        if not any(tid in r["tracks"] for tid in tracks):
            continue  # e.g. state tracks only: ranked in its track tables, not here
        parts = []
        for tid in tracks:
            t = r["tracks"].get(tid)
            if not t or t.get("status") != "ok" or best[tid] is None:
                parts.append(0.0)
                continue
            if not_ranked(t):
                parts.append(0.0)
                continue
            bar = bar_mean_return(t)
            span = best[tid] - bar
            parts.append((t["mean_return"] - bar) / span if span > 0 else 0.0)
        out[r["submission"]["name"]] = float(np.mean(parts))
    return out


def _rel(path: str, base: Path) -> str:
    return os.path.relpath(path, base) if os.path.isabs(path) else os.path.relpath(Path(path), base)


def _city_cells(t: dict) -> str:
    m = t.get("metrics", {})
    thr, delay = m.get("throughput_veh_per_h"), m.get("delay_veh_s")
    return (f" {thr / 1000:.1f}k |" if thr is not None else " – |") + (
        f" {delay / 1000:.1f}k |" if delay is not None else " – |"
    )


def _pct(x: float | None) -> str:
    return "–" if x is None else f"{100 * x:+.1f}%"


def robustness_markdown(results: list[dict]) -> list[str]:
    """Per track, each ranked entry's nominal and perturbed-twin scores, paired."""
    from udssc_bench.scoring.protocol import TWINS

    lines = [
        "",
        "## Robustness: the perturbed twins",
        "",
        "Each track played again with perturbations (heterogeneous humans, sensor and "
        "actuation faults: `udssc_bench/scoring/protocol.py`, levels below), on the same seeds, "
        "with IDM in the same perturbed episodes. Drop: twin − nominal return per seed; "
        "both differences paired, with 95 % bootstrap intervals. Not part of the composite.",
        "",
        "| track | entry | nominal | twin | twin vs IDM (paired) | drop from nominal | "
        "IDM nominal → twin | twin collisions |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for tid, r, t, twin in twin_entries(results, ranked, TRACK_IDS):
        lines.append(
            f"| {tid} | {r['submission']['name']} | {t['mean_return']:.1f} | "
            f"{twin['mean_return']:.1f} | {paired_text(twin['vs_idm'])} | "
            f"{paired_text(twin['drop'])} | {t['idm_mean_return']:.1f} → "
            f"{twin['idm_mean_return']:.1f} | {twin['collisions']} |"
        )
    lines += ["", "| track | twin levels |", "|---|---|"]
    for tid, levels in TWINS.items():
        lines.append(f"| {tid} | {', '.join(f'`{k}` {v}' for k, v in levels.items())} |")
    return lines


def track_table(results: list[dict], track: str, results_dir: Path, out_dir: Path) -> list[str]:
    """The markdown rows of one track: ranked entries, then those shown but not ranked (with
    the reason), then the disqualified ones."""
    lines = [
        "| rank | entry | α | mean return | 95 % CI | vs IDM | mean speed [m/s] | "
        "v_std [m/s] | throughput [veh/h] | delay [veh·s] | collisions nominal / twin | "
        "conflicts [s/agent-h] nominal / twin | TTC min [s] | twin (drop) | "
        "efficiency vs IDM (paired, % of IDM) | files |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for rank, r, why in listed(results, track, ranked):
        t, s = r["tracks"][track], r["submission"]
        res_file = _rel(str(results_dir / f"{s['name']}.json"), out_dir)
        sub_link = _rel(s["folder"], out_dir)
        warn = " ⚠" if t["collisions"] else ""
        warn = (" †" if t.get("scored_under") else "") + warn
        warn += f" [shield {t['shield']}]" if t.get("shield") else ""
        warn += f" (not ranked: {'; '.join(why)})" if why else ""
        lines.append(
            f"| {rank} | {s['name']}{warn} | {t['alpha']:.2f} | {t['mean_return']:.1f} | "
            f"[{t['ci95'][0]:.1f}, {t['ci95'][1]:.1f}] | {vs_bar_cell(t)} | "
            f"{t['mean_speed_mps']:.2f} | {t['mean_v_std_mps']:.2f} |{_city_cells(t)} "
            f"{' | '.join(safety_cells(track, t))} | {t['ttc_min_s']:.2f} | {twin_cell(t)} | "
            f"{efficiency_cell(t)} | [submission]({sub_link}) · [result]({res_file}) |"
        )
    for r in results:
        t = r["tracks"].get(track, {})
        if t.get("status") in ("disqualified", "failed"):
            lines.append(
                f"| – | {r['submission']['name']} | {t['status']}: {t['reason']} |||||||||||||||"
            )
    return lines


def markdown(results: list[dict], results_dir: Path, out_dir: Path) -> str:
    lines = [HEADER.read_text().rstrip(), ""]
    comp = composite(results)
    lines += [
        f"## Composite ({PROTOCOL_ID})",
        "",
        "| rank | entry | composite | tracks entered |",
        "|---|---|---|---|",
    ]
    by_name = {r["submission"]["name"]: r for r in results}
    for i, (name, c) in enumerate(sorted(comp.items(), key=lambda kv: (-kv[1], kv[0])), 1):
        entered = [tid for tid in TRACK_IDS if tid in by_name[name]["tracks"]]
        lines.append(f"| {i} | {name} | {c:.3f} | {', '.join(entered)} |")
    for tid in TRACK_IDS:
        lines += ["", f"## {tid}: {TRACKS[tid].title}", ""]
        if tid in CARRIED:
            lines += [f"† scored under {CARRIED[tid]}: this track has not changed since.", ""]
        lines += track_table(results, tid, results_dir, out_dir)
    lines += robustness_markdown(results)
    lines += [
        "",
        f"Built from {len(results)} result file(s) of {PROTOCOL_ID}; "
        "regenerate with `udssc-bench leaderboard build`.",
    ]
    return "\n".join(lines) + "\n"


def degenerate_markdown(path: Path | None, out_dir: Path) -> str:
    """What the degenerate policies score on each track (``udssc-bench leaderboard degenerate``)."""
    if path is None or not path.is_file():
        return ""
    from udssc_bench.evaluation.degenerate import DEGENERATE

    data = json.loads(path.read_text())
    lines = [
        "",
        f"## What a broken policy scores ({data['protocol']})",
        "",
        "Built-in degenerate controllers played like an entry (same seeds, paired IDM). "
        "Every track's objective must rank each rule policy below IDM or see it collide "
        "(`tests/test_degenerate.py`); `zero` (a sluggish IDM) is context. The last column "
        "applies the safety rule's collision and throughput parts on the track's own seeds "
        "(these rows play no fresh seeds). "
        f"[json]({_rel(str(path), out_dir)})",
        "",
        "| track | policy | what | mean return | vs IDM | IDM | mean speed [m/s] | "
        "collisions | below IDM or collided | twin vs IDM | on the twin too | "
        "efficiency vs IDM (paired, % of IDM) | as an entry under the safety rule |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for tid, rows in data["tracks"].items():
        for name, t in rows.items():
            spec = DEGENERATE[name]
            ok = rule_holds(t)
            nominal_verdict = verdict(ok, spec.rule, "**no**")
            twin_verdict = verdict(twin_holds(t), spec.rule, "**no**")
            twin = t.get("twin") or {}
            lines.append(
                f"| {tid} | {name} | {spec.what} | {t['mean_return']:.1f} | "
                f"{_pct(t['improvement_over_idm'])} | {t['idm_mean_return']:.1f} | "
                f"{t['mean_speed_mps']:.2f} | {t['collisions']} | {nominal_verdict} | "
                f"{paired_text(twin.get('vs_idm'))} | {twin_verdict} | {efficiency_cell(t)} | "
                f"{standing_text(t)} |"
            )
    return "\n".join(lines) + "\n"


def _reference_order(path: Path) -> tuple:
    """Controller, env, then the number of controlled vehicles (not the file name's digits)."""
    r = json.loads(path.read_text())
    return (
        r["policy"].split(" ")[0],
        r["env"],
        r["config"].get("reward", "seed"),
        r["config"]["n_agents"],
    )


def reference_paths(folder: Path | None) -> list[Path]:
    """The reference results on a scene the protocol scores (``udssc-bench evaluate`` files in
    ``folder``; those of retired scenes such as udssc-v1 stay on disk, off the board)."""
    if folder is None or not folder.is_dir():
        return []
    scenes = {t.env_id for t in TRACKS.values()}
    paths = [p for p in folder.glob("*.json") if json.loads(p.read_text())["env"] in scenes]
    return sorted(paths, key=_reference_order)


def reference_twin(path: Path) -> dict | None:
    """The same reference on the robustness twin's levels (``twins/<name>.json`` beside it:
    ``udssc-bench evaluate --perturb all``), or None."""
    twin = path.parent / "twins" / path.name
    return json.loads(twin.read_text()) if twin.is_file() else None


def references_markdown(folder: Path | None, out_dir: Path) -> str:
    """The privileged reference controllers (``udssc-bench evaluate`` results), for context."""
    paths = reference_paths(folder)
    if not paths:
        return ""
    lines = [
        "",
        "## Privileged references (not submissions)",
        "",
        "Hand-designed wave dampers of Stern et al. (2018) driven by the true gap and "
        "speeds, which a raster-only submission cannot see; α = 1, a decision every 0.1 s, "
        "same seeds. They show what a field-tested controller reaches on each track.",
        "",
        "| env | objective | agents | controller | mean return | 95 % t-interval | collisions | "
        "perturbed twin (collisions) | result |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for p in paths:
        r = json.loads(p.read_text())
        lo, hi = r["ci95"]
        twin = reference_twin(p)
        twin_text = "–" if twin is None else f"{twin['mean_return']:.1f} ({twin['collisions']})"
        lines.append(
            f"| {r['env']} | {r['config'].get('reward', 'seed')} | {r['config']['n_agents']} | "
            f"{r['policy']} | "
            f"{r['mean_return']:.1f} | "
            f"[{lo:.1f}, {hi:.1f}] | {r['collisions']} | {twin_text} | "
            f"[json]({_rel(str(p), out_dir)}) |"
        )
    return "\n".join(lines) + "\n"


def archive_markdown(results_dir: Path) -> str:
    """Results of earlier protocols (``<results_dir>/<protocol>/``), as they were scored."""
    lines = []
    for folder in sorted(p for p in results_dir.iterdir() if p.is_dir()):
        old = load_results(folder, None)
        if not old:
            continue
        tracks = sorted({tid for r in old for tid in r["tracks"]})
        lines += [
            "",
            f"## Archive: {folder.name}",
            "",
            f"Scored under {folder.name}; kept readable, not comparable with "
            f"{PROTOCOL_ID} (see `udssc_bench/scoring/protocol.py`).",
            "",
            "| track | entry | mean return | 95 % CI | vs IDM | collisions |",
            "|---|---|---|---|---|---|",
        ]
        for tid in tracks:
            for r in ranked(old, tid):
                t = r["tracks"][tid]
                lines.append(
                    f"| {tid} | {r['submission']['name']} | {t['mean_return']:.1f} | "
                    f"[{t['ci95'][0]:.1f}, {t['ci95'][1]:.1f}] | "
                    f"{_pct(t['improvement_over_idm'])} | {t['collisions']} |"
                )
    return "\n".join(lines) + ("\n" if lines else "")


def load_archive(results_dir: Path) -> dict[str, list[dict]]:
    """Results of earlier protocols: ``<results_dir>/<protocol>/*.json``."""
    folders = sorted(p for p in results_dir.iterdir() if p.is_dir())
    return {f.name: rs for f in folders if (rs := load_results(f, None))}


def build(
    results_dir: Path,
    out_dir: Path,
    check: bool = False,
    references: Path | None = None,
    degenerate: Path | None = None,
) -> list[Path]:
    """Write (or, with ``check``, compare) README.md and the site (index.html, protocol.html,
    entries/*.html); returns the stale paths. With ``check``, pictures a page shows must exist."""
    from udssc_bench.scoring.site import site_pages

    results = load_results(results_dir)
    md = (
        markdown(results, results_dir, out_dir)
        + degenerate_markdown(degenerate, out_dir)
        + references_markdown(references, out_dir)
        + archive_markdown(results_dir)
    )
    refs = [
        {**json.loads(p.read_text()), "twin": reference_twin(p)}
        for p in reference_paths(references)
    ]
    deg = json.loads(degenerate.read_text()) if degenerate and degenerate.is_file() else None
    wanted = {
        out_dir / "README.md": md,
        **site_pages(results, out_dir, ranked, composite, deg, refs, load_archive(results_dir)),
    }
    stale = [p for p, text in wanted.items() if not p.exists() or p.read_text() != text]
    if not check:
        for p in stale:
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_text(wanted[p])
    return stale


def compare(a: dict, b: dict) -> dict[str, Any]:
    """Paired per-seed difference A − B on every track both entered (same protocol only)."""
    if a.get("protocol") != b.get("protocol"):
        raise ValueError(
            f"the results were scored under {a.get('protocol')} and "
            f"{b.get('protocol')}: compare results of one protocol"
        )
    out = {}
    for tid in sorted(set(a["tracks"]) & set(b["tracks"])):
        ta, tb = a["tracks"][tid], b["tracks"][tid]
        if ta.get("status") != "ok" or tb.get("status") != "ok":
            continue
        if ta["seeds"] != tb["seeds"]:
            raise ValueError(f"{tid}: the results were scored on different seeds")
        d = np.array(ta["returns"]) - np.array(tb["returns"])
        lo, hi = bootstrap_ci95(d)
        p = sign_flip_p(d)
        significant = bool(p < 0.05 and (lo > 0 or hi < 0))
        out[tid] = {
            "mean_difference": float(d.mean()),
            "ci95": [lo, hi],
            "p_value": p,
            "significant": significant,
            "n": int(d.size),
        }
    return out
