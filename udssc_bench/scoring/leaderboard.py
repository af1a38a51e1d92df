"""The published table: ``leaderboard/README.md`` and a static ``leaderboard/index.html``, built
from the committed results files only (so CI can rebuild them and fail when they are stale).

Ranking per track: collision-free entries first, then by mean return. Composite score: the mean
over the protocol's tracks of (R − R_IDM) / (R_best − R_IDM), R_IDM the paired IDM return of that
entry and R_best the best mean return of any ok entry on that track (0 = IDM, 1 = the best known);
an entry missing a track, or disqualified on it, scores 0 there.
"""

from __future__ import annotations

import html
import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from udssc_bench.scoring.score import PROTOCOL_ID, TRACKS
from udssc_bench.scoring.stats import bootstrap_ci95, sign_flip_p

HEADER = Path(__file__).with_name("leaderboard_header.md")


def load_results(folder: Path) -> list[dict[str, Any]]:
    return [json.loads(p.read_text()) for p in sorted(folder.glob("*.json"))]


def ranked(results: list[dict], env: str) -> list[dict]:
    rows = [r for r in results if r["tracks"].get(env, {}).get("status") == "ok"]

    def key(r: dict) -> tuple:
        t = r["tracks"][env]
        return (t["collisions"] > 0, -t["mean_return"], r["submission"]["name"])

    return sorted(rows, key=key)


def composite(results: list[dict]) -> dict[str, float]:
    best = {env: max((r["tracks"][env]["mean_return"] for r in ranked(results, env)), default=None)
            for env in TRACKS}  # fmt: skip
    out = {}
    for r in results:
        parts = []
        for env in TRACKS:
            t = r["tracks"].get(env)
            if not t or t.get("status") != "ok" or best[env] is None:
                parts.append(0.0)
                continue
            span = best[env] - t["idm_mean_return"]
            parts.append((t["mean_return"] - t["idm_mean_return"]) / span if span > 0 else 0.0)
        out[r["submission"]["name"]] = float(np.mean(parts))
    return out


def _rel(path: str, base: Path) -> str:
    return os.path.relpath(path, base) if os.path.isabs(path) else os.path.relpath(Path(path), base)


def markdown(results: list[dict], results_dir: Path, out_dir: Path) -> str:
    lines = [HEADER.read_text().rstrip(), ""]
    comp = composite(results)
    lines += [
        "## Composite",
        "",
        "| rank | entry | composite | tracks entered |",
        "|---|---|---|---|",
    ]
    by_name = {r["submission"]["name"]: r for r in results}
    for i, (name, c) in enumerate(sorted(comp.items(), key=lambda kv: (-kv[1], kv[0])), 1):
        entered = [e for e in TRACKS if e in by_name[name]["tracks"]]
        lines.append(f"| {i} | {name} | {c:.3f} | {', '.join(entered)} |")
    for env in TRACKS:
        lines += ["", f"## {env}", "",
                  "| rank | entry | α | mean return | 95 % CI | vs IDM | mean speed [m/s] | "
                  "v_std [m/s] | collisions | TTC min [s] | files |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
        for i, r in enumerate(ranked(results, env), 1):
            t, s = r["tracks"][env], r["submission"]
            res_file = _rel(str(results_dir / f"{s['name']}.json"), out_dir)
            sub_link = _rel(s["folder"], out_dir)
            warn = " ⚠" if t["collisions"] else ""
            lines.append(
                f"| {i} | {s['name']}{warn} | {t['alpha']:.2f} | {t['mean_return']:.1f} | "
                f"[{t['ci95'][0]:.1f}, {t['ci95'][1]:.1f}] | "
                f"{100 * t['improvement_over_idm']:+.1f}% | {t['mean_speed_mps']:.2f} | "
                f"{t['mean_v_std_mps']:.2f} | {t['collisions']} | {t['ttc_min_s']:.2f} | "
                f"[submission]({sub_link}) · [result]({res_file}) |"
            )
        dq = [r for r in results if r["tracks"].get(env, {}).get("status") == "disqualified"]
        for r in dq:
            lines.append(f"| – | {r['submission']['name']} | disqualified: "
                         f"{r['tracks'][env]['reason']} |||||||||")  # fmt: skip
    lines += ["", f"Built from {len(results)} result file(s) of {PROTOCOL_ID}; "
              "regenerate with `udssc-bench leaderboard build`."]  # fmt: skip
    return "\n".join(lines) + "\n"


def page(results: list[dict]) -> str:
    """A self-contained HTML page (no scripts, no external assets)."""
    comp = composite(results)
    parts = ["<!doctype html><html lang='en'><head><meta charset='utf-8'>",
             "<title>udssc-bench leaderboard</title><style>body{font-family:sans-serif;"
             "margin:2em;max-width:70em}table{border-collapse:collapse;margin-bottom:2em}"
             "td,th{border:1px solid #ccc;padding:.3em .6em;text-align:right}"
             "td:nth-child(2),th:nth-child(2){text-align:left}</style></head><body>",
             f"<h1>udssc-bench leaderboard ({PROTOCOL_ID})</h1>",
             "<h2>Composite</h2><table>",
             "<tr><th>rank</th><th>entry</th><th>composite</th></tr>"]  # fmt: skip
    for i, (name, c) in enumerate(sorted(comp.items(), key=lambda kv: (-kv[1], kv[0])), 1):
        parts.append(f"<tr><td>{i}</td><td>{html.escape(name)}</td><td>{c:.3f}</td></tr>")
    parts.append("</table>")
    for env in TRACKS:
        parts.append(f"<h2>{env}</h2><table><tr><th>rank</th><th>entry</th><th>α</th>"
                     "<th>mean return</th><th>95 % CI</th><th>vs IDM</th><th>collisions</th>"
                     "<th>TTC min [s]</th></tr>")  # fmt: skip
        for i, r in enumerate(ranked(results, env), 1):
            t = r["tracks"][env]
            parts.append(
                f"<tr><td>{i}</td><td>{html.escape(r['submission']['name'])}</td>"
                f"<td>{t['alpha']:.2f}</td><td>{t['mean_return']:.1f}</td>"
                f"<td>[{t['ci95'][0]:.1f}, {t['ci95'][1]:.1f}]</td>"
                f"<td>{100 * t['improvement_over_idm']:+.1f}%</td><td>{t['collisions']}</td>"
                f"<td>{t['ttc_min_s']:.2f}</td></tr>"
            )
        parts.append("</table>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"


def references_markdown(folder: Path | None, out_dir: Path) -> str:
    """The privileged reference controllers (``udssc-bench evaluate`` results), for context."""
    if folder is None or not folder.is_dir():
        return ""
    rows = [json.loads(p.read_text()) for p in sorted(folder.glob("*.json"))]
    if not rows:
        return ""
    lines = ["", "## Privileged references (not submissions)", "",
             "Hand-designed wave dampers of Stern et al. (2018) driven by the true gap and "
             "speeds, which a raster-only submission cannot see; α = 1, a decision every 0.1 s, "
             "same seeds. They show what a field-tested controller reaches on each track.", "",
             "| track | controller | mean return | 95 % t-interval | collisions | result |",
             "|---|---|---|---|---|---|"]  # fmt: skip
    for r, p in zip(rows, sorted(folder.glob("*.json")), strict=True):
        lo, hi = r["ci95"]
        lines.append(f"| {r['env']} | {r['policy']} | {r['mean_return']:.1f} | "
                     f"[{lo:.1f}, {hi:.1f}] | {r['collisions']} | "
                     f"[json]({_rel(str(p), out_dir)}) |")  # fmt: skip
    return "\n".join(lines) + "\n"


def build(results_dir: Path, out_dir: Path, check: bool = False,
          references: Path | None = None) -> list[Path]:  # fmt: skip
    """Write (or, with ``check``, compare) README.md and index.html; returns stale paths."""
    results = load_results(results_dir)
    md = markdown(results, results_dir, out_dir) + references_markdown(references, out_dir)
    wanted = {out_dir / "README.md": md, out_dir / "index.html": page(results)}
    stale = [p for p, text in wanted.items() if not p.exists() or p.read_text() != text]
    if not check:
        for p in stale:
            p.write_text(wanted[p])
    return stale


def compare(a: dict, b: dict) -> dict[str, Any]:
    """Paired per-seed difference A − B on every track both entered."""
    out = {}
    for env in TRACKS:
        ta, tb = a["tracks"].get(env), b["tracks"].get(env)
        if not ta or not tb or ta.get("status") != "ok" or tb.get("status") != "ok":
            continue
        if ta["seeds"] != tb["seeds"]:
            raise ValueError(f"{env}: the results were scored on different seeds")
        d = np.array(ta["returns"]) - np.array(tb["returns"])
        lo, hi = bootstrap_ci95(d)
        p = sign_flip_p(d)
        significant = bool(p < 0.05 and (lo > 0 or hi < 0))
        out[env] = {"mean_difference": float(d.mean()), "ci95": [lo, hi], "p_value": p,
                    "significant": significant, "n": int(d.size)}  # fmt: skip
    return out
