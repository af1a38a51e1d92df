"""The leaderboard as a small static site: ``index.html`` (per-track tables, the degenerate and
privileged reference rows, the archive), ``protocol.html`` and one page per entry
(``entries/<name>.html``: metadata, per-seed returns against IDM, pictures, the command that
reproduces it). Plain HTML and one inline style sheet; no JavaScript, no external assets.

Pictures (``entries/<name>-<track>-paired.png`` and ``-episode.png``) are drawn by
``udssc-bench leaderboard pictures`` (it plays episodes); pages show the ones that exist.
"""

from __future__ import annotations

import html
import os
from pathlib import Path
from typing import Any

from udssc_bench.evaluation.stats import paired_text
from udssc_bench.scoring.environment import digest as scoring_digest
from udssc_bench.scoring.protocol import (
    CARRIED,
    COMPOSITE_IDS,
    PROTOCOL_ID,
    RULES,
    TRACK_IDS,
    TRACKS,
    TWINS,
)
from udssc_bench.scoring.twins import (
    efficiency_parts,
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

STYLE = (
    "body{font-family:system-ui,sans-serif;margin:2em auto;max-width:86em;padding:0 1em;"
    "color:#222}table{border-collapse:collapse;margin:.6em 0 1.6em}td,th{border:1px solid #ccc;"
    "padding:.25em .55em;text-align:right;white-space:nowrap}td.l{white-space:normal}"
    "td a{white-space:nowrap}td.l,th.l{text-align:left}th{background:#f3f3f3;white-space:normal}"
    "nav a{margin-right:1.2em}img{max-width:100%;border:1px solid #ddd;margin:.4em 0}"
    ".bad{color:#b00}.small{font-size:.9em;color:#555}code{background:#f3f3f3;padding:0 .2em}"
)


def esc(x: Any) -> str:
    return html.escape(str(x))


def page(title: str, body: list[str], root: str = "") -> str:
    """A whole HTML page; ``root`` is the relative path back to the site's folder."""
    nav = (
        f"<nav><a href='{root}index.html'>Leaderboard</a>"
        f"<a href='{root}protocol.html'>Protocol ({PROTOCOL_ID})</a></nav>"
    )
    return "\n".join(
        [
            "<!doctype html><html lang='en'><head><meta charset='utf-8'>",
            f"<meta name='viewport' content='width=device-width'><title>{esc(title)}</title>",
            f"<style>{STYLE}</style></head><body>",
            nav,
            f"<h1>{esc(title)}</h1>",
            *body,
            f"<p class='small'>udssc-bench leaderboard, {PROTOCOL_ID}. Regenerate with "
            "<code>udssc-bench leaderboard build</code>.</p></body></html>",
            "",
        ]
    )


def table(head: list[str] | None, rows: list[list[str]], left: int = 2) -> str:
    """An HTML table (``head`` None: no header row); the first ``left`` columns are
    left-aligned; cells are HTML already."""
    out = ["<table>"]
    if head:
        th = "".join(f"<th{' class=l' if i < left else ''}>{h}</th>" for i, h in enumerate(head))
        out.append(f"<tr>{th}</tr>")
    for r in rows:
        out.append(
            "<tr>"
            + "".join(f"<td{' class=l' if i < left else ''}>{c}</td>" for i, c in enumerate(r))
            + "</tr>"
        )
    out.append("</table>")
    return "".join(out)


def _pct(x: float | None) -> str:
    return "–" if x is None else f"{100 * x:+.1f}%"


def _k(x: float | None) -> str:
    return "–" if x is None else f"{x / 1000:.1f}k"


def _efficiency_html(t: dict) -> str:
    """The efficiency cell, one figure per line (a narrow column)."""
    return "<br>".join(esc(part) for part in efficiency_parts(t)) or "–"


def entry_file(name: str) -> str:
    return f"entries/{name}.html"


def track_rows(results: list[dict], track: str, ranked) -> list[list[str]]:
    """One row per ranked entry of a track, then those shown but not ranked (with the reason:
    :func:`udssc_bench.scoring.safety.not_ranked`), then the disqualified ones."""
    rows = []
    for rank, r, why in listed(results, track, ranked):
        t, name = r["tracks"][track], r["submission"]["name"]
        m = t.get("metrics", {})
        warn = " <span class=bad>⚠ collision</span>" if t["collisions"] else ""
        kept = t.get("scored_under")
        mark = f" <span class=small title='scored under {esc(kept)}'>†</span>" if kept else ""
        if t.get("shield"):
            mark += f" <span class=small>shield {esc(t['shield'])}</span>"
        if why:
            mark += f"<br><span class=bad>not ranked: {esc('; '.join(why))}</span>"
        rows.append(
            [
                rank,
                f"<a href='{entry_file(name)}'>{esc(name)}</a>{mark}{warn}",
                f"{t['alpha']:.2f}",
                f"{t['mean_return']:.1f}",
                f"[{t['ci95'][0]:.1f}, {t['ci95'][1]:.1f}]",
                esc(vs_bar_cell(t)),
                f"{t['mean_speed_mps']:.2f}",
                _k(m.get("throughput_veh_per_h")),
                f"{t['mean_v_std_mps']:.2f}",
                *safety_cells(track, t),
                f"{t['ttc_min_s']:.2f}",
                esc(twin_cell(t)),
                _efficiency_html(t),
            ]
        )
    for r in results:
        t = r["tracks"].get(track, {})
        if t.get("status") in ("disqualified", "failed"):
            name = r["submission"]["name"]
            rows.append(
                [
                    "–",
                    f"<a href='{entry_file(name)}'>{esc(name)}</a>",
                    f"<span class=bad>{t['status']}</span>",
                    esc(t["reason"]),
                    "",
                    "",
                    "",
                    "",
                    "",
                    "",
                    "",
                    "",
                    "",
                    "",
                ]
            )
    return rows


def robustness_rows(results: list[dict], ranked) -> list[list[str]]:
    """Per track and ranked entry with a twin: nominal, twin, the paired differences."""
    rows = []
    for tid, r, t, twin in twin_entries(results, ranked, TRACK_IDS):
        name = r["submission"]["name"]
        rows.append(
            [
                esc(tid),
                f"<a href='{entry_file(name)}'>{esc(name)}</a>",
                f"{t['mean_return']:.1f}",
                f"{twin['mean_return']:.1f}",
                esc(paired_text(twin["vs_idm"])),
                esc(paired_text(twin["drop"])),
                f"{t['idm_mean_return']:.1f} → {twin['idm_mean_return']:.1f}",
                str(twin["collisions"]),
            ]
        )
    return rows


TRACK_HEAD = [
    "rank",
    "entry",
    "α",
    "mean return",
    "95 % CI",
    "vs IDM (shielded: and vs the shield's driver, paired)",
    "mean speed [m/s]",
    "throughput [veh/h]",
    "v_std [m/s]",
    "collisions nominal / twin (track + fresh seeds)",
    "conflicts [s/agent-h] nominal / twin (limit)",
    "TTC min [s]",
    "twin (drop)",
    "efficiency vs IDM (paired, % of IDM)",
]


def index_page(
    results: list[dict],
    ranked,
    composite,
    degenerate: dict | None,
    references: list[dict],
    archive: dict[str, list[dict]],
) -> str:
    body = [
        "<p>Controllers for mixed-autonomy traffic from pixels, scored on fixed seeds against "
        "IDM on the same seeds. See the <a href='protocol.html'>protocol</a> for the tracks, "
        "the rules and how to submit.</p>",
        "<h2>Composite</h2>",
    ]
    comp = composite(results)
    rows = [
        [str(i), f"<a href='{entry_file(n)}'>{esc(n)}</a>", f"{c:.3f}"]
        for i, (n, c) in enumerate(sorted(comp.items(), key=lambda kv: (-kv[1], kv[0])), 1)
    ]
    body.append(table(["rank", "entry", "composite"], rows))
    pixel = esc(", ".join(COMPOSITE_IDS))
    body.append(
        f"<p>The composite is the mean over the pixel tracks ({pixel}) of each entry's gain"
        " over its bar (IDM; for a shielded entry the better of IDM and the shield's own"
        " driver) as a share of the best ranked entry's gain; a track where the entry is not"
        " ranked counts 0. Entries on other tracks only are ranked in those tracks' tables."
        " An entry that breaks the <a href='protocol.html#safety'>safety rule</a> on a track"
        " is shown there with the reason, unranked.</p>"
    )
    for tid in TRACK_IDS:
        body += [
            f"<h2 id='{tid}'>{esc(tid)}: {esc(TRACKS[tid].title)}</h2>",
            table(TRACK_HEAD, track_rows(results, tid, ranked)),
        ]
    body += [
        "<h2 id='robustness'>Robustness: the perturbed twins</h2>",
        "<p>Each track played again with heterogeneous humans, sensor and actuation faults "
        "(levels on the <a href='protocol.html#twins'>protocol page</a>), on the same seeds, "
        "IDM in the same perturbed episodes; drop = twin − nominal per seed; paired 95 % "
        "intervals. Not part of the composite.</p>",
        table(
            [
                "track",
                "entry",
                "nominal",
                "twin",
                "twin vs IDM (paired)",
                "drop from nominal",
                "IDM nominal → twin",
                "twin collisions",
            ],
            robustness_rows(results, ranked),
        ),
    ]
    if degenerate:
        from udssc_bench.evaluation.degenerate import DEGENERATE

        rows = []
        for tid, per in degenerate["tracks"].items():
            for name, t in per.items():
                spec = DEGENERATE[name]
                holds = rule_holds(t)
                bad = "<span class=bad>no</span>"
                nominal_verdict = verdict(holds, spec.rule, bad)
                twin_verdict = verdict(twin_holds(t), spec.rule, bad)
                rows.append(
                    [
                        esc(tid),
                        esc(name),
                        esc(spec.what),
                        f"{t['mean_return']:.1f}",
                        _pct(t["improvement_over_idm"]),
                        f"{t['idm_mean_return']:.1f}",
                        f"{t['mean_speed_mps']:.2f}",
                        str(t["collisions"]),
                        nominal_verdict,
                        esc(paired_text((t.get("twin") or {}).get("vs_idm"))),
                        twin_verdict,
                        _efficiency_html(t),
                        esc(standing_text(t)),
                    ]
                )
        body += [
            "<h2 id='degenerate'>What a broken policy scores</h2>",
            "<p>Built-in degenerate controllers, played like an entry. Every track's "
            "objective must rank each rule policy below IDM or see it collide; "
            "<code>zero</code> (a sluggish IDM) is context. The last column applies the "
            "safety rule's collision and throughput parts on the track's own seeds (these rows "
            "play no fresh seeds).</p>",
            table(
                [
                    "track",
                    "policy",
                    "what",
                    "mean return",
                    "vs IDM",
                    "IDM",
                    "mean speed [m/s]",
                    "collisions",
                    "below IDM or collided",
                    "twin vs IDM",
                    "on the twin too",
                    "efficiency vs IDM (paired, % of IDM)",
                    "as an entry under the safety rule",
                ],
                rows,
                3,
            ),
        ]
    if references:
        rows = [
            [
                esc(r["env"]),
                esc(r["config"].get("reward", "seed")),
                str(r["config"]["n_agents"]),
                esc(r["policy"]),
                f"{r['mean_return']:.1f}",
                f"[{r['ci95'][0]:.1f}, {r['ci95'][1]:.1f}]",
                str(r["collisions"]),
                "–"
                if not r.get("twin")
                else f"{r['twin']['mean_return']:.1f} ({r['twin']['collisions']})",
            ]
            for r in references
        ]
        body += [
            "<h2 id='references'>Privileged references (not submissions)</h2>",
            "<p>Hand-designed wave dampers (Stern et al., 2018) driven by the true gap and "
            "speeds, which a raster-only submission cannot see.</p>",
            table(
                [
                    "env",
                    "objective",
                    "agents",
                    "controller",
                    "mean return",
                    "95 % t-interval",
                    "collisions",
                    "perturbed twin (collisions)",
                ],
                rows,
            ),
        ]
    for protocol, old in archive.items():
        rows = [
            [
                esc(tid),
                esc(r["submission"]["name"]),
                f"{r['tracks'][tid]['mean_return']:.1f}",
                _pct(r["tracks"][tid]["improvement_over_idm"]),
                str(r["tracks"][tid]["collisions"]),
            ]
            for tid in sorted({t for r in old for t in r["tracks"]})
            for r in ranked(old, tid)
        ]
        body += [
            f"<h2 id='archive-{esc(protocol)}'>Archive: {esc(protocol)}</h2>",
            f"<p>Scored under {esc(protocol)}; not comparable with {PROTOCOL_ID}.</p>",
            table(["track", "entry", "mean return", "vs IDM", "collisions"], rows),
        ]
    return page(f"udssc-bench leaderboard ({PROTOCOL_ID})", body)


def safety_section() -> list[str]:
    """The protocol page's safety rule and shields, from the protocol's own definitions."""
    from udssc_bench.scoring.protocol import PROTOCOL_SHIELDS, SAFETY, SAFETY_SEEDS, SHIELD_DRIVER

    fresh = f"{SAFETY_SEEDS[0]}–{SAFETY_SEEDS[-1]}"
    return [
        "<h2 id='safety'>Safety rule and shields</h2><ul>",
        f"<li>Every track also plays {len(SAFETY_SEEDS)} fresh seeds ({fresh}), nominal and "
        "on its twin, for this rule only (their returns are not scored). On the track's seeds "
        "plus those, in each condition apart, an entry is ranked only with "
        f"at most {SAFETY.collisions} collisions and a conflict rate (agent-seconds below the "
        f"conflict TTC per agent-hour) at most max({SAFETY.factor:g} × IDM's on the same "
        f"episodes, {SAFETY.floor_s_per_agent_h:g} s). The floor: twice IDM's rate alone "
        "asks for exactly zero wherever IDM has none, which one 0.1 s step would break; 1 s "
        "per agent-hour is 0.03 % of the time below the threshold, about 100 conflict steps "
        "over the city's seeds and 17 over a loop's.</li>",
        "<li>Where the scene counts throughput (the city), an entry whose paired throughput "
        "difference to IDM has its whole 95 % interval below zero is not ranked either: the "
        "flow objective pays for smoothness, and a 4 m/s speed cap (the degenerate row "
        "<code>cap4</code>) buys it with throughput.</li>",
        "<li>An entry that breaks the rule is shown with the reason, unranked, and scores 0 "
        "there in the composite.</li>",
        "<li>A submission may declare a shield per track (<code>shield = "
        f'"{"|".join(PROTOCOL_SHIELDS)}"</code>); scoring plays the project\'s own implementation '
        "(<code>udssc_bench/shields.py</code>, rules on each env card), which reads the "
        "host's perception, never the agent's observation. IDM stays the unshielded host. "
        f"A shielded entry is also paired against the shield's own driver "
        f"(<code>{SHIELD_DRIVER}</code>: α = 1, a₊ = +3 every decision behind the same "
        "shield), which beats IDM on some shielded tracks; its gain in the composite is "
        "measured from the better of the two.</li></ul>",
    ]


def protocol_page() -> str:
    rows = [
        [
            esc(t.id),
            esc(t.env_id),
            esc(t.title),
            esc(t.observation),
            esc(", ".join(f"{k}={v}" for k, v in t.config.items()) or "defaults"),
            esc(f"{t.seeds[0]}–{t.seeds[-1]}"),
        ]
        for t in TRACKS.values()
    ]
    body = [
        "<p>Every entered track plays the submission on the track's evaluation seeds and "
        "IDM (α = 0) on the same seeds; episodes are 3000 steps of 0.1 s.</p>",
        "<h2>Tracks</h2>",
        table(["track", "env", "what", "observation", "config", "seeds"], rows, 5),
        "<h2 id='twins'>Robustness twins</h2>",
        "<p>Every track is also played perturbed (the same seeds, IDM in the same perturbed "
        "episodes; draws seeded by the episode seed; <code>udssc_bench/perturbations</code>). "
        "Reported beside the nominal score, not in the composite.</p>",
        table(
            ["track", "twin levels"],
            [
                [esc(tid), esc(", ".join(f"{k} = {v}" for k, v in levels.items()))]
                for tid, levels in TWINS.items()
            ],
            2,
        ),
        "<h2>Rules</h2><ul>",
        "<li>Per track: mean episode return with a 95 % percentile-bootstrap interval, the "
        "improvement over IDM, mean speed, the seed's v_std, the city's throughput and "
        "delay, collisions, the smallest time to collision.</li>",
        "<li>Every track is scored on the flow objective (speed, dispersion and conflicts; "
        "see <code>udssc_bench/rewards.py</code>), under which no degenerate policy beats "
        "IDM, nominal or on the twins. protocol-v3 moved Circle and Cross to it from the "
        "seed's reward, which paid a random policy's slow, even traffic above IDM on Cross's "
        "twin; protocol-v4 moved the city to udssc-v2 (where a controller can beat IDM with "
        "4 agents) on 30 seeds.</li>",
        "<li>Tracks unchanged since an earlier protocol keep the results scored under it "
        f"(marked †; {esc(', '.join(f'{t} since {p}' for t, p in CARRIED.items()))}), "
        "for the same policy file at the same α.</li>",
        "<li>A collision that ends an episode (in the city: one involving an augmented "
        "vehicle) counts with its return as it is; under the safety rule below such an entry "
        "is shown but not ranked on that track.</li>",
        "<li>Nothing from a submission is unpickled, imported or executed as Python. ONNX "
        f"models run in a process of their own with a {RULES.memory_mib / 1024:g} GiB memory "
        f"cap; a decision over {RULES.decision_timeout_s:g} s stops the model. A policy that "
        "returns NaN or the wrong shape, raises, needs more than "
        f"{RULES.decision_limit_ms:g} ms per decision on average or "
        f"{RULES.episode_budget_s:g} s per episode, or takes another input "
        "than the track's observation, is disqualified on that track with the reason.</li>",
        "<li>Composite: the mean over tracks of (R − R_bar) / (R_best − R_bar), R_bar IDM's "
        "return (a shielded entry: the better of IDM's and the shield's driver's), R_best the "
        "best ranked entry's; 0 where the entry is not ranked.</li>",
        "<li>Beside every score: the efficiency figures (throughput in the city, mean speed, "
        "travel time with open traffic, fuel from SUMO's emission model), per seed for the "
        "entry and IDM and their paired difference with a 95 % interval, shown as a share of "
        "IDM's mean (for results scored before they were recorded: –).</li></ul>",
        *safety_section(),
        "<h2 id='reproducibility'>Reproducibility</h2>",
        "<p>Scores are computed in the pinned scoring environment "
        f"(<code>udssc_bench/scoring/constraints.txt</code>, digest "
        f"<code>{esc(scoring_digest())}</code>): every package that can move a score at one "
        "version. <code>udssc-bench score</code> warns outside it, and each results file "
        "records the digest and any difference. In that environment a score reproduces bit "
        "for bit on a machine of the same CPU feature level (scoring twice, and with the "
        "compiled kernel on or off, gives the same returns). It moves when the policy runs "
        "through another runtime (its torch file instead of its ONNX file), when a pinned "
        "package changes, and between CPU feature levels (numpy's AVX-512 reductions round "
        "the last bit otherwise than AVX2's, and a chaotic episode grows that bit), which "
        "every result records as <code>numpy_simd</code>. By how much, measured: "
        "<code>baselines/reproducibility/</code>.</p>",
        "<h2>How to submit</h2>",
        "<p>A folder with <code>submission.toml</code> (name, authors, contact, description, "
        "licence, and a <code>[tracks.&lt;track&gt;]</code> table with <code>alpha</code> and "
        "<code>policy</code> per track) and one .onnx or .safetensors file per track; "
        "<code>udssc-bench score FOLDER</code> scores it and <code>udssc-bench leaderboard "
        "build</code> publishes it. Details: <code>leaderboard/README.md</code>.</p>",
    ]
    return page(f"Scoring protocol {PROTOCOL_ID}", body)


def _rel(path: str, base: Path) -> str:
    return os.path.relpath(path, base) if os.path.isabs(path) else os.path.relpath(Path(path), base)


def picture_names(name: str, track: str) -> tuple[str, str]:
    """The paired-returns plot and the episode picture of an entry's track, relative to the site."""
    return f"entries/{name}-{track}-paired.png", f"entries/{name}-{track}-episode.png"


def shield_picture(name: str, track: str) -> str:
    """An entry's twin episode with and without a shield, where one was drawn (``udssc-bench plot
    timespace … --compare-shield none``), relative to the site."""
    return f"entries/{name}-{track}-twin-shield.png"


def score_command(name: str, folder: str) -> str:
    """The command that scores an entry again over its results file (``--baseline`` for the
    project's own rows, whose names are reserved)."""
    from udssc_bench.scoring.fields import reserved_names

    flags = " --replace" + (" --baseline" if name in reserved_names() else "")
    return f"udssc-bench score {folder}{flags}"


def entry_page(r: dict, site: Path) -> str:
    s, name = r["submission"], r["submission"]["name"]
    folder = _rel(s["folder"], site / "entries")
    meta = [
        ["name", esc(name)],
        ["authors", esc(", ".join(s["authors"]))],
        ["contact", esc(s["contact"])],
        ["description", esc(s["description"])],
        ["licence", esc(s["licence"])],
        ["protocol", esc(r.get("protocol", ""))],
        ["udssc-bench / SUMO", esc(f"{r.get('udssc_bench_version')} / {r.get('sumo_version')}")],
        ["git commit", esc(r.get("git_commit", ""))],
        [
            "files (sha256)",
            "<br>".join(
                f"{esc(f)}: <code>{esc(h[:16])}…</code>" for f, h in s["files_sha256"].items()
            ),
        ],
    ]
    body = [
        table(None, meta, 2),
        f"<p>Reproduce this entry: <code>{esc(score_command(name, s['folder']))}</code> "
        f"(<a href='{esc(folder)}'>submission folder</a>).</p>",
    ]
    for tid in TRACK_IDS:
        t = r["tracks"].get(tid)
        if t is None:
            continue
        body.append(f"<h2 id='{tid}'>{esc(tid)}: {esc(TRACKS[tid].title)}</h2>")
        if t["status"] != "ok":
            body.append(f"<p class=bad>{esc(t['status'])}: {esc(t['reason'])}</p>")
            continue
        paired, episode = picture_names(name, tid)
        for pic, alt in (
            (paired, "per-seed returns against IDM"),
            (episode, f"seed {TRACKS[tid].seeds[0]} of this entry beside IDM"),
            (shield_picture(name, tid), "a twin episode of this entry with and without a shield"),
        ):
            if (site / pic).exists():
                body.append(f"<p><img src='{esc(Path(pic).name)}' alt='{esc(alt)}'></p>")
                if pic == shield_picture(name, tid):
                    body.append(
                        "<p class=small>The track's perturbed twin: the same policy with a "
                        "shield (left) and without one (right), on the same seed.</p>"
                    )
        rows = [
            [str(seed), f"{ret:.1f}", f"{idm:.1f}", f"{ret - idm:+.1f}"]
            for seed, ret, idm in zip(t["seeds"], t["returns"], t["idm_returns"], strict=True)
        ]
        body.append(table(["seed", "return", "IDM", "difference"], rows, 1))
    return page(f"Entry: {name}", body, root="../")


def site_pages(
    results: list[dict],
    site: Path,
    ranked,
    composite,
    degenerate: dict | None,
    references: list[dict],
    archive: dict[str, list[dict]],
) -> dict[Path, str]:
    """Every page of the site: path → HTML."""
    pages = {
        site / "index.html": index_page(
            results, ranked, composite, degenerate, references, archive
        ),
        site / "protocol.html": protocol_page(),
    }
    for r in results:
        pages[site / entry_file(r["submission"]["name"])] = entry_page(r, site)
    return pages
