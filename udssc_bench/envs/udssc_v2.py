"""UDSSC v2: the city laid out where control pays, from the headroom map (``udssc-bench headroom``).

| | |
|---|---|
| id | ``udssc-v2`` (short name ``udssc``); ``udssc-v1`` and ``udssc-v0`` stay registered |
| network | the MiniCity replica of ``udssc-v1`` (two two-lane roundabouts, nine intersections, three lane drops, merges), with **priority** at the intersections and lane drops (``junctions="priority"``: netconvert's main road first, yield on the minor approaches; ``networks/udssc-priority/``) |
| routes | ``routes="loop"``: every vehicle drives the fixed city loop (``udssc_bench.sim.udssc_net.CITY_LOOP``, 30 edges, ≈ 724 m) round and round: through both roundabouts, the lane drop e_60 → e_69, the merges and twelve intersections |
| vehicles | ``n_vehicles_total`` = 60 on the loop's lanes at ≥ 10 m spacing, of which ``n_agents`` = 4 augmented (any 1 … 60), ``agent_placement`` = :data:`V2_PLACEMENT` |
| everything else | as ``udssc-v1`` (observation types, action, the flow objective and its terms, termination, warm-up, humans, SUMO's guard; see :mod:`udssc_bench.envs.udssc`) |

Why this layout (the headroom map, ``baselines/headroom/``; seeds 0–9, paired against IDM on the
flow objective, FollowerStopper's U tuned on separate seeds): on udssc-v1 (all-way stops, random
walks) no reference beats IDM with a paired interval above zero, whatever the junction control
(all-way, stop, priority, fixed-time or actuated signals), and random walks through priority
junctions or signals often lock up (standing shares of 0.3–0.6). Vehicles that share one loop
behave like a ring with bottlenecks: every vehicle crosses the same lane drop, merges and
roundabout entries, the seed-to-seed spread shrinks tenfold (paired half-widths of ≈ 7 against
≈ 60), and the gain of a controller grows with its share: FollowerStopper +3.9 % with 4 of 60
vehicles (paired 95 % interval [+3.2, +4.6] %), +6.4 % with 8, +13.2 % with 16, +25.8 % with 30.
At 4 agents no cell reached the 5 % the design aims for (the closest: 30 vehicles +4.3 %, agents
spread along the loop +4.0 %). Every degenerate policy scores below IDM with 4 agents (IDM 971.7,
floor it 941.5, zero correction 890.3, random 627.2, park 160.1, crawl 158.0:
``baselines/objective/udssc-v2-*-4agents.json``); with 30 agents flooring it beats IDM, so the
high-share layout is no track yet.

Version history: v2 — priority junctions, the loop routes (this module); v1 and v0 unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

from udssc_bench.envs.udssc import UDSSCConfig, UDSSCEnv

V2_PLACEMENT = "random"
"""where the agents start: among the loop's vehicles at random"""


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
