"""How the robustness twins of a track's result read in the leaderboard's tables (shared by the
markdown table and the site)."""

from __future__ import annotations


def twin_entries(results: list[dict], ranked, track_ids) -> list[tuple[str, dict, dict, dict]]:
    """(track id, result, nominal track result, its twin) for every ranked entry whose twin
    played, track by track."""
    out = []
    for tid in track_ids:
        for r in ranked(results, tid):
            t = r["tracks"][tid]
            twin = t.get("twin")
            if twin and twin["status"] == "ok":
                out.append((tid, r, t, twin))
    return out


def twin_cell(t: dict) -> str:
    """A track result's robustness twin in one cell: its return and, in brackets, the drop from
    nominal (the intervals are in the robustness table)."""
    twin = t.get("twin")
    if not twin:
        return "–"
    if twin["status"] != "ok":
        return twin["status"]
    return f"{twin['mean_return']:.1f} ({twin['drop']['mean']:+.1f})"


def verdict(holds: bool | None, rule: bool, no: str) -> str:
    """A degenerate policy's cell: "yes" when the rule holds, ``no`` (the table's markup for a
    failure) when not, "(context)" for a policy outside the rule, "–" when not scored."""
    if holds is None:
        return "–"
    if not rule:
        return "(context)"
    return "yes" if holds else no


def rule_holds(t: dict) -> bool:
    """Whether a degenerate policy's track result keeps the rule: below IDM, or it collided."""
    return t["collisions"] > 0 or t["mean_return"] < t["idm_mean_return"]


def twin_holds(t: dict) -> bool | None:
    """:func:`rule_holds` on the track's twin (None: no twin scored)."""
    twin = t.get("twin")
    if not twin or twin["status"] != "ok":
        return None
    return rule_holds(twin)


def conflict_rate_of(track_id: str, t: dict) -> float | None:
    """A track result's conflict rate [agent-seconds below the conflict TTC per agent-hour]:
    recorded since the results carry it, else derived from the conflict term of the flow
    objective (its mean per episode is −w·Σ over steps of the share of agents in a conflict,
    so the rate is −term·3600 / (w·horizon steps), whatever the number of agents; episodes
    that ended on a collision count as whole ones, which understates their rate). None when
    neither is known."""
    if t.get("conflict_rate_s_per_agent_h") is not None:
        return t["conflict_rate_s_per_agent_h"]
    from udssc_bench.registry import config_class
    from udssc_bench.scoring.protocol import TRACKS

    term = t.get("reward_terms", {}).get("conflict")
    spec = TRACKS.get(track_id)
    if term is None or spec is None:
        return None
    cfg = config_class(spec.env_id).from_kwargs(**spec.config)
    if cfg.reward != "flow" or not cfg.reward_conflict_weight:
        return None
    return (0.0 - term) * 3600.0 / (cfg.reward_conflict_weight * cfg.horizon_steps)


def safety_cells(track_id: str, t: dict) -> tuple[str, str]:
    """Collisions and the conflict rate of a track result, each as "nominal / twin": from its
    safety block where it has one (protocol-v5: the track's and the fresh seeds, the rates with
    their limits in brackets), else from the track's own seeds."""
    safety = t.get("safety")
    if safety:
        parts = [safety.get(c) for c in ("nominal", "twin")]
        coll = " / ".join("–" if p is None else str(p["collisions"]) for p in parts)
        rates = " / ".join("–" if p is None else f"{p['conflict_rate']:.1f}" for p in parts)
        limits = " / ".join("–" if p is None else f"{p['limit']:.1f}" for p in parts)
        return coll, f"{rates} (limit {limits})"
    twin = t.get("twin") if (t.get("twin") or {}).get("status") == "ok" else None

    def rate(x: dict | None) -> str:
        r = None if x is None else conflict_rate_of(track_id, x)
        return "–" if r is None else f"{r:.1f}"

    coll = f"{t['collisions']} / {'–' if twin is None else twin['collisions']}"
    return coll, f"{rate(t)} / {rate(twin)}"


EFFICIENCY_SHOWN = (
    ("throughput_veh_per_h", "throughput"),
    ("mean_speed_mps", "speed"),
    ("mean_travel_time_s", "travel time"),
    ("fuel_g_per_km", "fuel/km"),
)
"""the efficiency figures the board shows beside a score, and their labels"""


def efficiency_parts(t: dict) -> list[str]:
    """The paired efficiency figures of a track result, each as a share of IDM's mean with its
    95 % interval (``throughput m % [lo, hi]``, ``speed …``); ↓ where throughput's whole
    interval is below IDM's; none for results scored before these were recorded."""
    eff = t.get("efficiency") or {}
    parts = []
    for key, label in EFFICIENCY_SHOWN:
        e = eff.get(key)
        if not e:
            continue
        base = sum(e["idm"]) / len(e["idm"])
        if not base:
            continue
        m, (lo, hi) = e["vs_idm"]["mean"], e["vs_idm"]["ci95"]
        flag = " ↓" if key == "throughput_veh_per_h" and hi < 0 else ""
        lo, m, hi = (100 * x / base for x in (lo, m, hi))
        parts.append(f"{label} {m:+.1f} % [{lo:+.1f}, {hi:+.1f}]{flag}")
    return parts


def efficiency_cell(t: dict) -> str:
    """:func:`efficiency_parts` on one line (– when there are none)."""
    return " · ".join(efficiency_parts(t)) or "–"


def standing_text(t: dict) -> str:
    """A degenerate row as an entry under the safety rule, on its own seeds: "keeps it (ranked
    by its return)" or "not ranked: <reasons>"
    (:func:`udssc_bench.scoring.safety.not_ranked_on_track_seeds`)."""
    from udssc_bench.scoring.safety import not_ranked_on_track_seeds

    why = not_ranked_on_track_seeds(t)
    return f"not ranked: {'; '.join(why)}" if why else "keeps it (ranked by its return)"


def vs_bar_cell(t: dict) -> str:
    """The gain over IDM [% of IDM's return] and, for a shielded entry, its paired difference to
    the shield's own driver on the same seeds."""
    from udssc_bench.evaluation.stats import paired_text

    x = t["improvement_over_idm"]
    gain = "–" if x is None else f"{100 * x:+.1f}%"
    d = t.get("shield_driver")
    if not d:
        return gain
    return f"{gain}; vs {t['shield']} driver {paired_text(d['vs_driver'])}"


def listed(results: list[dict], track: str, ranked) -> list[tuple[str, dict, list[str]]]:
    """A track table's rows in order, as (rank cell, result, reasons not ranked): the ranked
    entries numbered, then those the safety rule leaves unranked, marked "–"."""
    from udssc_bench.scoring.safety import unranked

    rows = [(str(i), r, []) for i, r in enumerate(ranked(results, track), 1)]
    return rows + [("–", r, why) for r, why in unranked(results, track)]
