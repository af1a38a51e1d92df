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
spread along the loop +4.0 %), nor did a refinement on this layout
(``baselines/headroom/refine-4agents/``): U tuned on 20 seeds (4.5 m/s) gives +37.1
[+32.7, +41.1] on seeds 0–29 (+3.8 %, mostly smoother traffic); an agent that stops for a junction
foe waiting on it changes nothing (the loop's vehicles seldom meet a junction foe, so the state
vector's junction flag is nearly always 0 here), one that lets lane changers in loses (+1.3 %,
one episode locked up), and jam absorption at that U gives +38.1 [+34.0, +41.9] (+3.9 %). Every degenerate policy scores below IDM with 4 agents (IDM 971.7,
floor it 941.5, zero correction 890.3, random 627.2, park 160.1, crawl 158.0:
``baselines/objective/udssc-v2-*-4agents.json``). With 30 agents at v2's conflict price (5)
flooring it under SUMO's guard beats IDM (1178.7 against 1020.2): thirty cars at SUMO's safe
speed move the loop faster while closing on their leaders. The high-share layout
(:data:`HIGH_SHARE`: 30 of 60 controlled, the conflict price at 20) prices that driving: IDM
1018.8, FollowerStopper 1282.9, +25.9 % (paired +264.1 [+242.3, +289.0]; 3.91 against 3.20 m/s,
24.1k against 19.6k junction passages per hour, standing 7.3 against 12.4 %), and every degenerate
policy below IDM (floor it 939.2, zero 509.4, random 119.9, crawl 39.0, park 22.5; no collision,
no teleport: ``baselines/headroom/high-share/``). 20 is a round weight above the 14.9 at which
flooring it falls to IDM's return, computed from the terms recorded at weight 5 (the conflict
term does not change the dynamics), then checked by playing it.

Learned policies (README, *udssc-v2*; seeds 0–29, paired against IDM). At the high share, ES on
the state vector, fine-tuned with conflicts priced at 400, scores +53.2 [+48.7, +57.6], and its
conflict term is half of IDM's; the raster CNN taught by that policy (DAgger,
``baselines/imitation/distill-es-city-highshare-raster/``) scores +38.6 [+33.5, +43.4] as ONNX,
its conflict term 1.4 times IDM's. With 4 agents a fresh network found nothing (ES −3.3, PPO
−10.2). ES started from a behaviour clone of FollowerStopper scores +33.9 [+29.0, +38.7], and
+37.2 [+31.8, +42.3] after a fine-tune with conflicts priced at 100. The reference itself keeps
+33.5 through the learners' interface (α = 0.3, one decision per second,
``baselines/headroom/interface/``). PPO from the same clone keeps +30.2 (seeds 0–9). The clone
alone played by 30 agents scores +120.4 [+112.6, +128.6], faster traffic, but with eleven times
IDM's conflict term. With 4 agents on rasters, the CNN taught by the 4-agent state policy (DAgger,
a cautious fit, taught once more under faults:
``baselines/imitation/distill-es-city-raster-over6-randomized/``) scores +42.7 [+38.2, +47.2]
as ONNX, with 4 agent-steps below 1.5 s time to collision in 30 episodes where IDM has none; on
seeds 30–89 it has 13 and IDM none, as every learned 4-agent policy has some there
(``baselines/fresh-seeds/``). ``udssc-bench train`` on this env starts from the FollowerStopper clone
at α = 0.3 unless ``--init-policy`` says otherwise (:mod:`udssc_bench.warmstart`). So
``udssc-bench train --env udssc --n-agents 4`` scores +30.1 [+12.1, +41.7] (+3.1 %) on seeds 0–29
after its 50 iterations. From a fresh network at α = 0.7 the same command scored −40.7
(``baselines/es/udssc-v2-headline*/``).

Scored: protocol-v4's city tracks ``udssc-v2`` (4 agents, rasters), ``udssc-state-v2`` and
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
