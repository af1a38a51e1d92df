"""The scoring protocol: its id, its tracks, the fixed evaluation seeds and the rules (shared by
the trainer's final evaluation, ablations and the leaderboard), and the protocols before it.

protocol-v6 (current): protocol-v5's tracks, rules and twins, and three tracks from the field's
scenes (:data:`_SCENE_TRACKS`, on the state vector): Jang's UDSSC roundabout merge, Flow's
on-ramp merge (merge0) and Flow's figure eight with 7 of 14 vehicles controlled
(figureeight1), each of which showed headroom over IDM (``baselines/scenes/``). The roundabout
and the merge are open traffic, so their twins are the open ones (no heterogeneous humans).
Every protocol-v5 track carries (:data:`CARRIED`), shielded entries and safety blocks
included.

protocol-v5: protocol-v4's tracks, seeds and twins, with a safety rule and shields
(:data:`SAFETY`). A submission may declare a shield per track (one of
:data:`PROTOCOL_SHIELDS`); scoring plays the project's own implementation. An entry
is ranked on a track only when it keeps the rule, judged on the track's seeds plus
:data:`SAFETY_SEEDS` (fresh ones), nominal and on the twin: no collision in any of those
episodes, a conflict rate at most max(2 × IDM's, :attr:`SafetyRule.floor_s_per_agent_h`), and,
where the scene counts throughput, a paired throughput interval against IDM that is not wholly
below zero. An entry that breaks it is shown with the reason, not ranked. A shielded entry is
also paired against the shield's own driver (:data:`SHIELD_DRIVER`: floor it behind the same
shield), which beats IDM on some shielded tracks; the board shows both.

protocol-v4: every track on the flow objective (:mod:`udssc_bench.rewards`: mean
speed against the limit, its spread and, for the agents, conflicts). The city is ``udssc-v2``
(the layout where control pays, see its env card): 4 agents among 60 on rasters (in the
composite) and on the state vector, and the high share (30 of 60 controlled, conflicts priced
at 20) on the state vector. The city tracks play 30 seeds (0–29): the city is chaotic, and 30
seeds halve the high share's paired interval against 10 (``baselines/seeds/summary.md``).
Circle and Cross, on rasters (composite) and on the state vector, keep protocol-v3's
definitions and 10 seeds (0–9). The state tracks are listed apart, not in the composite: the
benchmark is about pixels, these compare learners. The tracks (:data:`TRACK_LIST`, each with
its seeds), rules (:data:`RULES`) and robustness twins (:data:`TWINS`) are fingerprinted
(:func:`digest`) and tied to the id (:data:`DIGESTS`): changing any of them is a new protocol.

A track whose definition an earlier protocol shares (:data:`CARRIED`: every protocol-v4 track)
keeps the results scored under that protocol (``udssc-bench score --carry``, only for the same
policy file at the same α, unshielded); every other track is scored anew. Under protocol-v4,
Circle and Cross were carried from protocol-v3 the same way.
protocol-v3 (:data:`PROTOCOL_V3_TRACKS`: the same loops, the city as ``udssc-v1``, where no
controller beat IDM with 4 agents), protocol-v2 (:data:`PROTOCOL_V2_TRACKS`: Circle and Cross on
the seed's reward) and protocol-v1 (the city as ``udssc-v0`` on the seed's reward, which ranks a
still city above a moving one) stay readable in ``leaderboard/results/<protocol>/``.

Robustness twins: every track is also played perturbed (:data:`TWINS`, levels from
:mod:`udssc_bench.perturbations.presets`): heterogeneous humans, sensor faults and actuation
faults together (the ``all`` preset) on the closed scenes; sensor and actuation faults on the
open city, whose vehicles come and go. The same seeds, the policy and IDM in the same perturbed
episodes (perturbation draws are seeded by the episode seed); the leaderboard shows the
perturbed return, its difference to IDM and the drop from nominal, each paired, with intervals.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, field
from typing import Any

from udssc_bench.evaluation.guard import LIMITS, Limits

PROTOCOL_ID = "protocol-v6"

EVAL_SEEDS: tuple[int, ...] = tuple(range(10))
"""The loops' evaluation episode seeds (and every track's before protocol-v4): disjoint from
training seeds (``es.config.TRAIN_SEED_BASE``)."""

CITY_SEEDS: tuple[int, ...] = tuple(range(30))
"""The city tracks' evaluation seeds from protocol-v4 on (also disjoint from training seeds)."""


@dataclass(frozen=True)
class TrackSpec:
    """A scored track: a registered env id at its defaults plus these config overrides."""

    id: str
    env_id: str
    title: str
    config: dict[str, Any] = field(default_factory=dict)
    observation: str = "raster"
    """the observation type a submission to this track must take"""
    composite: bool = True
    """counted in the composite score (the pixel tracks); the state tracks are listed apart"""
    seeds: tuple[int, ...] = EVAL_SEEDS
    """the evaluation episode seeds, the same for the entry and its paired IDM"""


_CITY_V1_TRACKS: tuple[TrackSpec, ...] = (
    TrackSpec("udssc-v1", "udssc-v1", "UDSSC city, 4 agents among 60, closed traffic"),
    TrackSpec("udssc-open-v1", "udssc-v1", "UDSSC city, 4 agents, open traffic (gates, trips)",
              {"traffic": "open"}),
    TrackSpec("udssc-state-v1", "udssc-v1", "UDSSC city, closed, on the state vector",
              {"observation": "state"}, "state", False),
)  # fmt: skip

_LOOP_TRACKS: tuple[TrackSpec, ...] = (
    TrackSpec("circle-v0", "circle-v0", "Circle: ring road, 21 humans + 1 agent, flow objective",
              {"reward": "flow"}),
    TrackSpec("circle-state-v0", "circle-v0", "Circle on the state vector",
              {"reward": "flow", "observation": "state"}, "state", False),
    TrackSpec("cross-v0", "cross-v0", "Cross: figure eight, 13 humans + 1 agent, flow objective",
              {"reward": "flow"}),
    TrackSpec("cross-state-v0", "cross-v0", "Cross on the state vector",
              {"reward": "flow", "observation": "state"}, "state", False),
)  # fmt: skip

_HIGH_SHARE = {"n_agents": 30, "reward_conflict_weight": 20.0}  # udssc_v2.HIGH_SHARE, spelled out

TRACK_LIST: tuple[TrackSpec, ...] = (
    *_LOOP_TRACKS,
    TrackSpec("udssc-v2", "udssc-v2", "UDSSC city v2, 4 agents among 60, closed traffic",
              seeds=CITY_SEEDS),
    TrackSpec("udssc-state-v2", "udssc-v2", "UDSSC city v2, 4 agents, on the state vector",
              {"observation": "state"}, "state", False, CITY_SEEDS),
    TrackSpec("udssc-highshare-state-v2", "udssc-v2",
              "UDSSC city v2, 30 agents among 60 (conflicts priced at 20), on the state vector",
              {**_HIGH_SHARE, "observation": "state"}, "state", False, CITY_SEEDS),
)  # fmt: skip

PROTOCOL_V5_TRACKS: tuple[TrackSpec, ...] = TRACK_LIST
"""protocol-v5's tracks (its digest is still checked)"""

PROTOCOL_V4_TRACKS: tuple[TrackSpec, ...] = PROTOCOL_V5_TRACKS
"""protocol-v4's tracks: protocol-v5's (it added the safety rule and shields, not tracks)"""

_SCENE_TRACKS: tuple[TrackSpec, ...] = (
    TrackSpec("udssc-roundabout-state-v0", "udssc-roundabout-v0",
              "UDSSC roundabout merge (Jang et al.), open traffic, on the state vector",
              {"observation": "state"}, "state", False),
    TrackSpec("merge-state-v0", "merge-v0",
              "Flow's on-ramp merge (merge0: 10 % controlled), on the state vector",
              {"observation": "state"}, "state", False),
    TrackSpec("cross-7agents-state-v0", "cross-v0",
              "Flow's figure eight with 7 humans + 7 agents (figureeight1), on the state vector",
              {"n_humans": 7, "n_agents": 7, "reward": "flow", "observation": "state"},
              "state", False),
)  # fmt: skip
"""protocol-v6's new tracks: the field's scenes whose headroom table shows a privileged
reference beating IDM with a paired interval above zero (``baselines/scenes/``); on the
state vector, where their first learned entries were trained"""

TRACK_LIST = (*PROTOCOL_V5_TRACKS, *_SCENE_TRACKS)

PROTOCOL_V3_TRACKS: tuple[TrackSpec, ...] = (*_LOOP_TRACKS, *_CITY_V1_TRACKS)
"""protocol-v3's tracks, as they were (its digest is still checked)"""

PROTOCOL_V2_TRACKS: tuple[TrackSpec, ...] = (
    TrackSpec("circle-v0", "circle-v0", "Circle: ring road, 21 humans + 1 agent"),
    TrackSpec("circle-state-v0", "circle-v0", "Circle on the state vector",
              {"observation": "state"}, "state", False),
    TrackSpec("cross-v0", "cross-v0", "Cross: figure eight, 13 humans + 1 agent"),
    TrackSpec("cross-state-v0", "cross-v0", "Cross on the state vector",
              {"observation": "state"}, "state", False),
    *_CITY_V1_TRACKS,
)  # fmt: skip
"""protocol-v2's tracks, as they were (its digest is still checked)"""

PROTOCOL_SHIELDS: tuple[str, ...] = ("none", "gipps", "ttc")
"""the shields a submission may declare (protocol-v5 and v6). The envs may offer newer ones
(:data:`~udssc_bench.shields.SHIELDS`: ``"defensive"``, still being amended as its diagnoses
go on); a shield enters scoring with a new protocol id, since it changes what an entry may do"""

SAFETY_SEEDS: tuple[int, ...] = tuple(range(500_000, 500_010))
"""fresh seeds every track also plays, nominal and twin, for the safety rule only (their
returns are not scored): 10 per track, disjoint from the tracks', training's and the verdicts'
seeds"""


@dataclass(frozen=True)
class SafetyRule:
    """What an entry must keep on a track to be ranked there (protocol-v5), on the track's seeds
    plus :data:`SAFETY_SEEDS`, nominal and on the twin, each condition apart."""

    collisions: int = 0
    """the most episodes that may end on a collision"""
    factor: float = 2.0
    """the conflict rate may be this many times IDM's on the same episodes …"""
    floor_s_per_agent_h: float = 1.0
    """… or this rate [agent-seconds below the conflict TTC per agent-hour], whichever is
    larger. Why 1 s: one second per hour of driving is 0.03 % of the time below 1.5 s TTC, under
    what IDM itself shows on the twins, and coarse enough to be measured: one 0.1 s conflict
    step is 0.01 s/agent-h over the city's 40 seeds × 4 agents × 300 s, 0.06 s/agent-h over the
    loops' 20 × 1 × 300 s, so the floor is about 100 and 17 conflict steps, not one unlucky one.
    Twice IDM's rate alone asks for exactly zero wherever IDM has none (every nominal track)."""
    throughput: bool = True
    """not ranked where the paired throughput difference to IDM has its whole 95 % interval
    below zero (scenes that count throughput: the city); the flow objective pays for
    smoothness, and a speed cap buys it with throughput"""


SAFETY = SafetyRule()

SHIELD_DRIVER = "shield-driver"  # udssc_bench.evaluation.builtin.SHIELD_DRIVER, spelled out
"""the built-in driver a shielded entry is also paired against: α = 1, a₊ = +3 m/s² every
decision behind the entry's shield (what the shield alone makes of floor it)"""

EFFICIENCY: tuple[str, ...] = (
    "throughput_veh_per_h",
    "mean_speed_mps",
    "mean_travel_time_s",
    "fuel_g_per_km",
)
"""the traffic figures a result pairs against IDM's, where the scene has them (throughput in
the city, travel time with open traffic; the loops' throughput follows their mean speed)"""

RULES: Limits = LIMITS
"""what a submitted policy may spend per decision and per episode (the pools enforce it)"""

TRACKS: dict[str, TrackSpec] = {t.id: t for t in TRACK_LIST}
TRACK_IDS: tuple[str, ...] = tuple(TRACKS)
COMPOSITE_IDS: tuple[str, ...] = tuple(t for t, s in TRACKS.items() if s.composite)
"""the pixel tracks, whose mean makes the composite score"""


def digest(
    tracks: tuple[TrackSpec, ...] | None = None, twins: bool = True, safety: bool = True
) -> str:
    """A fingerprint of what decides a ranking (12 hex): the tracks (default: the current
    protocol's), the seeds, the rules, with ``twins`` the robustness twins' levels
    (protocol-v2 added its twins after its digest was taken: ``twins=False`` reproduces it)
    and, with ``safety``, protocol-v5's safety rule, fresh seeds, shields and shield driver
    (``safety=False`` reproduces the earlier digests).
    A track's own seeds enter only where they differ from :data:`EVAL_SEEDS`, which every
    track had before protocol-v4 (so the earlier digests stand)."""
    tracks = TRACK_LIST if tracks is None else tracks

    def fields(t: TrackSpec) -> dict[str, Any]:
        d = asdict(t)
        if t.seeds == EVAL_SEEDS:
            del d["seeds"]
        return d

    what: dict[str, Any] = {
        "tracks": [fields(t) for t in tracks],
        "seeds": EVAL_SEEDS,
        "rules": asdict(RULES),
    }
    if twins:
        what["twins"] = {t.id: twin_levels(t) for t in tracks}
    if safety:
        what["safety"] = {
            **asdict(SAFETY),
            "seeds": SAFETY_SEEDS,
            "shields": sorted(PROTOCOL_SHIELDS),
            "shield_driver": SHIELD_DRIVER,
        }
    return hashlib.sha256(json.dumps(what, sort_keys=True).encode()).hexdigest()[:12]


DIGESTS: dict[str, str] = {
    "protocol-v2": "7df4c6331448",
    "protocol-v3": "fa3689b7306c",
    "protocol-v4": "3ede8d9af09c",
    "protocol-v5": "225134257b76",
    "protocol-v6": "b6b3de053438",
}
"""protocol id → :func:`digest` of its tracks, seeds, rules (and, from protocol-v3, twins): a
change to any of them without a new protocol id fails ``tests/test_protocol.py``"""


def twin_levels(spec: TrackSpec) -> dict:
    """The perturbation levels of a track's robustness twin (see the module docstring)."""
    from udssc_bench.perturbations.presets import twin_levels_for
    from udssc_bench.registry import config_class

    return twin_levels_for(config_class(spec.env_id).from_kwargs(**spec.config))


TWINS: dict[str, dict] = {tid: twin_levels(t) for tid, t in TRACKS.items()}
"""track id → the config levels its robustness twin adds"""

RENAMED: dict[str, str] = {"udssc-v0": "udssc-v1"}
"""protocol-v1 track ids that protocol-v2 scores under another id."""

CARRIED: dict[str, str] = {t.id: "protocol-v5" for t in PROTOCOL_V5_TRACKS}
"""track id → the earlier protocol whose results it keeps: the track's definition (env, config,
observation, seeds, rules, twin) and the safety rule are the same there, so its episodes are
the same bit for bit (protocol-v6 keeps every protocol-v5 track, its safety block and, for an
entry behind the same shield, its shield driver's pairing; protocol-v5 kept every protocol-v4
track of an unshielded entry and played only its :data:`SAFETY_SEEDS`)"""


def track_observations() -> dict[str, tuple[str, tuple[int, ...]]]:
    """Each track's observation type and the shape of one agent's observation."""
    from udssc_bench.observations import make_observation
    from udssc_bench.registry import config_class

    out = {}
    for tid, t in TRACKS.items():
        cfg = config_class(t.env_id).from_kwargs(**{**t.config, "observation": t.observation})
        out[tid] = (t.observation, make_observation(cfg).shape)
    return out
