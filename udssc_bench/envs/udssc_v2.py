"""UDSSC v2: the city laid out where control pays, from the headroom map (``udssc-bench headroom``).

| | |
|---|---|
| id | ``udssc-v2`` (short name ``udssc``); ``udssc-v1`` and ``udssc-v0`` stay registered |
| network | the MiniCity replica of ``udssc-v1`` (two two-lane roundabouts, nine intersections, three lane drops, merges), with **priority** at the intersections and lane drops (``junctions="priority"``: netconvert's main road first, yield on the minor approaches; ``networks/udssc-priority/``) |
| routes | ``routes="loop"``: every vehicle drives the fixed city loop (``udssc_bench.sim.udssc_net.CITY_LOOP``, 30 edges, ≈ 724 m) round and round: through both roundabouts, the lane drop e_60 → e_69, the merges and twelve intersections |
| vehicles | ``n_vehicles_total`` = 60 on the loop's lanes at ≥ 10 m spacing, of which ``n_agents`` = 4 augmented (any 1 … 60), ``agent_placement`` = :data:`V2_PLACEMENT` |
| everything else | as ``udssc-v1`` (observation types, action, the flow objective and its terms, termination, warm-up, humans, SUMO's guard; see :mod:`udssc_bench.envs.udssc`) |

Why this layout: on udssc-v1 (all-way stops, random walks) no reference beats IDM with a paired
interval above zero, whatever the junction control, and random walks through priority junctions or
signals often lock up. Vehicles that share one loop behave like a ring with bottlenecks: every
vehicle crosses the same lane drop, merges and roundabout entries, the seed-to-seed spread
shrinks, and a controller's gain grows with its share of the vehicles. The high-share layout
(:data:`HIGH_SHARE`: 30 of 60 controlled) prices conflicts at 20, the round weight above the one
at which flooring it under SUMO's guard falls to IDM's return. The measured figures live with
their result files: the headroom map and its refinement (``baselines/headroom/``), the degenerate
rows (``baselines/objective/``), the learned policies (``baselines/protocol-v4/README.md``,
``baselines/es/``, ``baselines/imitation/``, ``baselines/fresh-seeds/``). ``udssc-bench train`` on this env starts
at α = 0.3 from a shipped policy (on rasters dagger-es's, on the state vector a behaviour clone
of FollowerStopper) and behind ``shield="ttc"``, unless ``--init-policy`` and ``--shield`` say
otherwise (:mod:`udssc_bench.warmstart`); the env's own default stays ``shield="none"``.

Scored: protocol-v6's (and protocol-v5's) city tracks ``udssc-v2`` (4 agents, rasters), ``udssc-state-v2`` and
``udssc-highshare-state-v2`` (:data:`HIGH_SHARE`), on seeds 0–29
(:mod:`udssc_bench.scoring.protocol`).

Version history: v2 — priority junctions, the loop routes (this module); v1 and v0 unchanged.
The shields (``shield=``) and the per-step ``cost`` came later as options and infos, on every
version; the defaults are unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

from udssc_bench.envs.udssc import UDSSCConfig, UDSSCEnv

V2_PLACEMENT = "random"
"""where the agents start: among the loop's vehicles at random"""

HIGH_SHARE: dict[str, float] = {"n_agents": 30, "reward_conflict_weight": 20.0}
"""the high-share layout of udssc-v2: half the vehicles controlled, conflicts priced 4× higher
(see the module's card; protocol-v4's track ``udssc-highshare-state-v2``)"""


@dataclass(frozen=True)
class UDSSCConfigV2(UDSSCConfig):
    """udssc-v2: priority junctions and every vehicle on the city loop (see the module's card)."""

    junctions: str = field(
        default="priority",
        metadata={"help": "control of the nine intersections and the lane drops (v2: priority)"},
    )
    routes: str = field(
        default="loop",
        metadata={"help": "random, loop (v2: every vehicle on the city loop) or mix"},
    )
    agent_placement: str = field(
        default=V2_PLACEMENT,
        metadata={"help": "random (any of the vehicles) or spaced (evenly along the loop)"},
    )


class UDSSCEnvV2(UDSSCEnv):
    """udssc-v2: the city where control pays (see the module's env card)."""

    metadata: ClassVar[dict] = {"name": "udssc-v2", "render_modes": ["rgb_array"]}
    config_class = UDSSCConfigV2
    network_name = "udssc-priority"
