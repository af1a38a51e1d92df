"""protocol-v5's safety rule applied to a track result: the safety block a result records and
the reasons an entry is shown but not ranked (:data:`~udssc_bench.scoring.protocol.SAFETY`).

The block of a track result, one part per condition, each over the track's seeds plus the
fresh :data:`~udssc_bench.scoring.protocol.SAFETY_SEEDS`::

    "safety": {
        "seeds": {"track": [0, …], "fresh": [500000, …]},
        "nominal": {"episodes": 20, "collisions": 0,
                    "conflict_agent_s": 0.0, "agent_s": 6000.0,
                    "conflict_rate": 0.0, "idm_conflict_rate": 0.0,
                    "limit": 1.0, "holds": true},
        "twin": {…}
    }

Rates are agent-seconds below the conflict TTC per agent-hour; ``conflict_agent_s`` and
``agent_s`` are totals over the episodes (so parts pool exactly). Pure logic: no SUMO.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from udssc_bench.scoring.protocol import SAFETY, SafetyRule


@dataclass(frozen=True)
class Tally:
    """Safety totals over some episodes of one driver."""

    episodes: int
    collisions: int
    conflict_agent_s: float
    agent_s: float

    def __add__(self, other: Tally) -> Tally:
        return Tally(
            self.episodes + other.episodes,
            self.collisions + other.collisions,
            self.conflict_agent_s + other.conflict_agent_s,
            self.agent_s + other.agent_s,
        )

    @property
    def rate(self) -> float:
        """The conflict rate [s per agent-hour] (0 when no agent drove)."""
        return 3600.0 * self.conflict_agent_s / self.agent_s if self.agent_s else 0.0


def tally(collided: list[bool], metrics: list[dict]) -> Tally:
    """The totals of episodes given as each one's collision flag and its episode metrics
    (``conflict_agent_s`` and ``agent_s``, :meth:`TrafficEnv.episode_metrics`)."""
    return Tally(
        len(collided),
        int(sum(bool(c) for c in collided)),
        float(sum(m["conflict_agent_s"] for m in metrics)),
        float(sum(m["agent_s"] for m in metrics)),
    )


def tally_of_result(t: dict, idm: bool = False) -> Tally:
    """The totals a scored track result (or its twin) holds of its own seeds: the policy's, or
    with ``idm`` the paired IDM's (from the mean episode metrics times the episodes)."""
    n = len(t["seeds"])
    m = t["idm_metrics" if idm else "metrics"]
    collisions = 0 if idm else t["collisions"]
    return Tally(n, collisions, n * m["conflict_agent_s"], n * m["agent_s"])


def rule_part(mine: Tally, idm: Tally, rule: SafetyRule = SAFETY) -> dict[str, Any]:
    """One condition's part of the safety block: the policy's totals and rate, IDM's rate on
    the same episodes, the limit max(factor × IDM's, floor) and whether the rule holds there."""
    limit = max(rule.factor * idm.rate, rule.floor_s_per_agent_h)
    return {
        "episodes": mine.episodes,
        "collisions": mine.collisions,
        "conflict_agent_s": mine.conflict_agent_s,
        "agent_s": mine.agent_s,
        "conflict_rate": mine.rate,
        "idm_conflict_rate": idm.rate,
        "limit": limit,
        "holds": mine.collisions <= rule.collisions and mine.rate <= limit,
    }


CONDITIONS = ("nominal", "twin")


def not_ranked(t: dict, rule: SafetyRule = SAFETY) -> list[str]:
    """Why a track result is shown but not ranked under the safety rule (empty: ranked): its
    collisions and conflict rate per condition against the limit, and a throughput whose paired
    interval against IDM lies wholly below zero (nominal). A result without a safety block (an
    earlier protocol's) gives none."""
    safety = t.get("safety")
    if not safety:
        return []
    why = []
    for cond in CONDITIONS:
        part = safety.get(cond)
        if not part:
            why.append(f"no {cond} safety episodes")
            continue
        if part["collisions"] > rule.collisions:
            why.append(f"{part['collisions']} collision(s) in {part['episodes']} {cond} episodes")
        if part["conflict_rate"] > part["limit"]:
            why.append(
                f"{cond} conflict rate {part['conflict_rate']:.1f} s/agent-h above its limit "
                f"{part['limit']:.1f} (max of 2 × IDM's {part['idm_conflict_rate']:.1f} and "
                f"{rule.floor_s_per_agent_h:g})"
            )
    return why + throughput_reason(t, rule)


def throughput_reason(t: dict, rule: SafetyRule = SAFETY) -> list[str]:
    """The throughput part of the rule: a reason when the paired throughput difference to IDM
    (nominal) has its whole 95 % interval below zero, none otherwise or without the figure."""
    thr = (t.get("efficiency") or {}).get("throughput_veh_per_h")
    if not (rule.throughput and thr and thr["vs_idm"]["ci95"][1] < 0):
        return []
    lo, hi = thr["vs_idm"]["ci95"]
    return [f"throughput below IDM's: {thr['vs_idm']['mean']:+.0f} veh/h [{lo:+.0f}, {hi:+.0f}]"]


def not_ranked_on_track_seeds(t: dict, rule: SafetyRule = SAFETY) -> list[str]:
    """What of the rule a result without a safety block breaks on its own seeds (the
    degenerate rows are scored so): collisions nominal or on the twin, and throughput."""
    why = []
    twin = t.get("twin") if (t.get("twin") or {}).get("status") == "ok" else None
    for cond, part in (("nominal", t), ("twin", twin)):
        if part and part["collisions"] > rule.collisions:
            why.append(f"{part['collisions']} collision(s) in {len(part['seeds'])} {cond} episodes")
    return why + throughput_reason(t, rule)


def bar_mean_return(t: dict) -> float:
    """The return a track result's gain is measured from: IDM's, or for a shielded entry the
    better of IDM's and the shield's own driver's on the same seeds."""
    driver = t.get("shield_driver")
    if not driver:
        return t["idm_mean_return"]
    return max(t["idm_mean_return"], driver["mean_return"])


def unranked(results: list[dict], track: str) -> list[tuple[dict, list[str]]]:
    """The ok entries of ``track`` that break the safety rule, each with its reasons."""
    rows = [
        (r, why)
        for r in results
        if r["tracks"].get(track, {}).get("status") == "ok"
        and (why := not_ranked(r["tracks"][track]))
    ]
    return sorted(rows, key=lambda rw: rw[0]["submission"]["name"])
