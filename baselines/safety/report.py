"""Write ``baselines/safety/README.md``'s result tables from the JSON files beside this script
(``cost-<track>.json`` from ``shield_cost.py``, ``entries-*.json`` from ``entries.py``): nothing
in the tables is typed by hand. ``python baselines/safety/report.py`` from the repository root;
``--check`` fails when the README is not what the files give."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))  # run from anywhere in the repo
from udssc_bench.evaluation.stats import paired_difference  # noqa: E402

HERE = Path(__file__).resolve().parent
BEGIN, END = "<!-- tables: begin (report.py) -->", "<!-- tables: end -->"
TRACK_ORDER = ("circle-v0", "cross-v0", "udssc-v2", "udssc-highshare-state-v2")
SHIELD_ORDER = ("none", "gipps", "ttc", "defensive")
SHIELDED = SHIELD_ORDER[1:]


def _pd(p: dict) -> str:
    return f"{p['mean']:+.1f} [{p['ci95'][0]:+.1f}, {p['ci95'][1]:+.1f}]"


def _rows(summary: list[dict], driver: str, condition: str) -> dict[str, dict]:
    return {
        r["shield"]: r for r in summary if r["driver"] == driver and r["condition"] == condition
    }


def cost_table(files: dict[str, dict]) -> list[str]:
    """What each shield costs IDM and the references, nominal (paired against the same driver
    without a shield)."""
    out = [
        "| track | driver | seeds | unshielded return | "
        + " | ".join(f"{s}: change" for s in SHIELDED)
        + f" | collisions {' / '.join(SHIELD_ORDER)} | shield active (ttc) |",
        "|---|---|---|---|" + "---|" * len(SHIELDED) + "---|---|",
    ]
    for track, d in files.items():
        drivers = [r["driver"] for r in d["summary"] if r["shield"] == "none"]
        for driver in dict.fromkeys(drivers):
            if driver.startswith("floor"):
                continue
            rows = _rows(d["summary"], driver, "nominal")
            if len(rows) < 3:
                continue
            coll = " / ".join(
                str(rows[s]["collisions"]) if s in rows else "–" for s in SHIELD_ORDER
            )
            change = " | ".join(
                _pd(rows[s]["vs_unshielded"]) if s in rows else "–" for s in SHIELDED
            )
            out.append(
                f"| {track} | {driver} | {len(d['seeds'])} | {rows['none']['return']:.1f} | "
                f"{change} | {coll} | {100 * rows['ttc']['shield_share']:.1f} % |"
            )
    return out


def floor_table(files: dict[str, dict]) -> list[str]:
    """Floor it (α = 1, a₊ = +3) under each shield, nominal and twin, against unshielded IDM."""
    out = [
        "| track | condition | IDM | shield | floor it: return | vs IDM | collisions | "
        "conflicts [s/agent-h] | shield active |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for track, d in files.items():
        for cond in ("nominal", "twin"):
            idm = _rows(d["summary"], "idm", cond)["none"]["return"]
            rows = _rows(d["summary"], "floor-full", cond)
            for s in (s for s in SHIELD_ORDER if s in rows):  # a file from before a shield
                r = rows[s]
                mark = " **above IDM**" if r["vs_idm"]["ci95"][0] > 0 else ""
                out.append(
                    f"| {track} | {cond} | {idm:.1f} | {s} | {r['return']:.1f} | "
                    f"{_pd(r['vs_idm'])}{mark} | {r['collisions']} of {len(d['seeds'])} | "
                    f"{r['conflict_rate_s_per_agent_h']:.1f} | {100 * r['shield_share']:.1f} % |"
                )
    return out


DYNAMICS = {
    "udssc-state-v2": "udssc-v2",
    "circle-state-v0": "circle-v0",
    "cross-state-v0": "cross-v0",
}
"""a state-vector track plays its raster twin's dynamics (the cost files hold the latter)"""


def _shield_driver(entries: dict, row: dict, cost: dict[str, dict]) -> str:
    """The entry's paired difference to floor it under the same shield on the same seeds (the
    shield's own driver), from the cost files; – without a shield or a matching file."""
    if row["shield"] == "none":
        return "–"
    d = cost.get(DYNAMICS.get(row["track"], row["track"]))
    if d is None or d["seeds"] != entries["seeds"]:
        return "–"
    key = [row["shield"], row["condition"], "floor-full"]
    floor = {e["job"][4]: e["return"] for e in d["episodes"] if e["job"][1:4] == key}
    mine_key = [row["entry"], row["track"], row["shield"], row["condition"]]
    mine = {e["job"][4]: e["return"] for e in entries["episodes"] if e["job"][:4] == mine_key}
    seeds = entries["seeds"]
    if set(floor) != set(seeds):
        return "–"
    p = paired_difference([mine[s] for s in seeds], [floor[s] for s in seeds])
    return _pd(p) + (" **CI > 0**" if p["ci95"][0] > 0 else "")


def entries_table(files: list[dict], cost: dict[str, dict]) -> list[str]:
    """The learned entries under each shield, nominal and twin, against unshielded IDM and
    against the shield's own driver (floor it under the same shield)."""
    out = [
        "| entry | track | condition | shield | return | vs IDM (paired) | vs floor it + shield "
        "(paired) | above IDM | collisions | conflicts [s/agent-h] | mean speed (IDM) [m/s] | "
        "shield active |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for d in files:
        n = len(d["seeds"])
        rows = [r for r in d["summary"] if r["entry"] != "idm"]
        order = {s: k for k, s in enumerate(SHIELD_ORDER)}
        rows.sort(key=lambda r: (r["entry"], r["track"], r["condition"], order[r["shield"]]))
        for r in rows:
            mark = " **CI > 0**" if r["vs_idm"]["ci95"][0] > 0 else ""
            out.append(
                f"| {r['entry']} | {r['track']} | {r['condition']} | {r['shield']} | "
                f"{r['return']:.1f} | {_pd(r['vs_idm'])}{mark} | {_shield_driver(d, r, cost)} | "
                f"{r['above_idm']} of {n} | "
                f"{r['collisions']} | {r['conflict_rate_s_per_agent_h']:.1f} | "
                f"{r['mean_speed_mps']:.2f} ({r['idm_mean_speed_mps']:.2f}) | "
                f"{100 * r['shield_share']:.1f} % |"
            )
    return out


def training_table(compare: dict[str, dict]) -> list[str]:
    """The constrained and plain runs' verdicts (``train/compare.json``): per run and condition
    the paired gain over IDM on the 10 held-out seeds, collisions and conflict rate (policy /
    IDM) and whether the verdict holds."""
    out = [
        "| run | nominal vs IDM | twin vs IDM | collisions nominal / twin "
        "| conflicts nominal / twin [s/agent-h] | holds nominal / twin |",
        "|---|---|---|---|---|---|",
    ]
    for label, v in compare.items():
        n, t = v["nominal"], v["twin"]
        out.append(
            f"| {label} | {_pd(n['gain'])} | {_pd(t['gain'])} "
            f"| {n['collisions'][0]} / {t['collisions'][0]} "
            f"| {n['conflict_rate_s_per_agent_h'][0]:.1f} / "
            f"{t['conflict_rate_s_per_agent_h'][0]:.1f} "
            f"| {'yes' if n['holds'] else 'no'} / {'yes' if t['holds'] else 'no'} |"
        )
    return out


FT_RUNS = {
    "es-seed's Cross policy (rasters)": "ft-cross",
    "ES's Circle state policy": "ft-circle-state",
    "ES's Cross state policy": "ft-cross-state",
}
"""``train/shielded-ft.sh``'s runs: row label → run folder under ``train/``"""


def shielded_ft() -> dict[str, dict]:
    """The shielded fine-tuning runs' verdicts, as :func:`training_table` reads them."""
    keys = ("gain", "above_idm", "collisions", "conflict_rate_s_per_agent_h", "holds")
    out = {}
    for label, run in FT_RUNS.items():
        v = json.loads((HERE / "train" / run / "verdict.json").read_text())
        out[label] = {c: {k: v[c][k] for k in keys} for c in ("nominal", "twin")}
    return out


def provenance_lines(files: list[dict]) -> list[str]:
    runs = [r for d in files for r in (d, *d.get("earlier", []))]  # shield_cost.py --add-to
    seen = {(d["git_commit"], d["sumo_version"], d["udssc_bench_version"]) for d in runs}
    return [
        f"Produced at commit {c}, SUMO {s}, udssc-bench {v}; commands in each file's `command`."
        for c, s, v in sorted(seen)
    ]


def tables() -> str:
    cost = {t: json.loads((HERE / f"cost-{t}.json").read_text()) for t in TRACK_ORDER
            if (HERE / f"cost-{t}.json").is_file()}  # fmt: skip
    entries = [json.loads(p.read_text()) for p in sorted(HERE.glob("entries-*.json"))]
    parts = [
        "### What a shield costs IDM and the references (nominal)",
        "",
        *cost_table(cost),
        "",
        "### Floor it under each shield",
        "",
        *floor_table(cost),
        "",
        "### The learned entries with and without a shield",
        "",
        *entries_table(entries, cost),
        "",
        "### Constrained against plain training at the same budget (Circle, held-out seeds)",
        "",
        *training_table(json.loads((HERE / "train" / "compare.json").read_text())),
        "",
        "### ES behind ttc under randomised faults on the other loop tracks (held-out seeds)",
        "",
        *training_table(shielded_ft()),
        "",
        *provenance_lines([*cost.values(), *entries]),
    ]
    return "\n".join(parts)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="fail if the README is out of date")
    args = ap.parse_args()
    readme = HERE / "README.md"
    text = readme.read_text()
    head, _, rest = text.partition(BEGIN)
    _, _, tail = rest.partition(END)
    new = f"{head}{BEGIN}\n{tables()}\n{END}{tail}"
    if args.check:
        if new != text:
            sys.exit(f"{readme} is out of date: run python {Path(__file__).as_posix()}")
        return
    readme.write_text(new)


if __name__ == "__main__":
    main()
