"""The scoring protocol's constants: its id, its tracks and the fixed evaluation seeds (shared by
the trainer's final evaluation, ablations and the leaderboard).

protocol-v2 (current): Circle and Cross on the seed's reward; the city on its flow objective
(udssc-v1), closed and with open traffic, 4 agents each. protocol-v1 scored the city as
``udssc-v0`` (the seed's reward, which ranks a still city above a moving one); its results stay
readable in ``leaderboard/results/protocol-v1/``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

PROTOCOL_ID = "protocol-v2"

EVAL_SEEDS: tuple[int, ...] = tuple(range(10))
"""Evaluation episode seeds: disjoint from training seeds (udssc_bench.es.train.TRAIN_SEED_BASE)."""


@dataclass(frozen=True)
class TrackSpec:
    """A scored track: an env id at its defaults plus these config overrides."""

    id: str
    env_id: str
    title: str
    config: dict[str, Any] = field(default_factory=dict)


TRACKS: dict[str, TrackSpec] = {
    t.id: t
    for t in (
        TrackSpec("circle-v0", "circle-v0", "Circle: ring road, 21 humans + 1 agent"),
        TrackSpec("cross-v0", "cross-v0", "Cross: figure eight, 13 humans + 1 agent"),
        TrackSpec("udssc-v1", "udssc-v1", "UDSSC city, 4 agents among 60, closed traffic"),
        TrackSpec(
            "udssc-open-v1", "udssc-v1", "UDSSC city, 4 agents, open traffic (gates, trips)",
            {"traffic": "open"},
        ),
    )
}  # fmt: skip
TRACK_IDS: tuple[str, ...] = tuple(TRACKS)

RENAMED: dict[str, str] = {"udssc-v0": "udssc-v1"}
"""protocol-v1 track ids that protocol-v2 scores under another id."""
