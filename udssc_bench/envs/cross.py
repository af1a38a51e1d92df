"""Cross: the seed's figure eight, two 270° loops of radius 30 m through one priority junction.

| | |
|---|---|
| id | ``cross-v0`` |
| network | figure eight (``radius_m`` = 30 m loops), ≈ 402 m of single-lane road, 30 m/s limit, one priority junction at (0, 0) without traffic light: the north–south stream (priority 78) has right of way over the east–west stream (priority 46) |
| vehicles | ``n_humans`` = 13 IDM humans + ``n_agents`` = 1 augmented, evenly spread, ± ``jitter_m`` = 1 m |
| agents | ``av_0`` … ``av_{n_agents-1}``, fixed for the episode |
| Flow's layouts | ``n_humans`` + ``n_agents`` = 14 as in Flow's figure-eight benchmarks: 13 + 1 (``figureeight0``, the default), 7 + 7 (``figureeight1``: the agents spread evenly, so every other vehicle) and 0 + 14 (``figureeight2``); their tables: ``baselines/scenes/figure-eight/`` |
| observation | Box(0, 255, (100, 100, 5), uint8): ego raster, 25 m radius, 2 px/m, heading up, 5 frames 1 s apart, newest last (``observation="raster"``, default); ``"raster-marked"``, ``"state"`` (float32 (21,)) and ``"grid"`` (float32 (25, 25, 3)) are the other types, with the same dynamics (``udssc_bench.observations``) |
| global | ``state()``: float32 (N, 6) per vehicle (present, augmented, x, y, speed, heading); ``render_mode="rgb_array"``: the scene from above, agents red |
| action | Box(−5, 3, (1,), float32): correction a₊ [m/s²]; applied a = (1 − α)·a₀ + α·a₊, clipped to [−5, 3] |
| reward | Σ over the env step's 0.1 s steps of (0.8·v_avg − 0.2·v_std)/30, shared; + ``collision_penalty`` on a collision |
| termination | a collision (rear-end or in the junction) ends the episode for every agent; truncation after 3000 steps of 0.1 s |
| warm-up | none |
| junction rule, humans | SUMO speed mode 25: the IDM speed is capped by SUMO's safe speed, which regards the leader across the junction and SUMO's right of way (east–west yields to north–south) |
| junction rule, augmented | a₀ is IDM on the nearer of its real leader (across the junction) and a virtual stop before the conflict area when a foe is inside it or has priority and would arrive first (``drivers.yield_gap``); no SUMO cap, so a correction can hit a crossing vehicle, unless ``sumo_guard=True`` (then as humans) |
| perturbations | off by default: heterogeneous humans (``human_spread``), SUMO's Krauss/EIDM humans (``human_model``), sensor faults (``obs_noise_std``, ``obs_drop_prob``, ``obs_latency_frames``, ``obs_pose_noise_m``), actuation faults (``act_delay_steps``, ``act_lag_s``, ``act_noise_std_mps2``); units and rules in :mod:`udssc_bench.perturbations`, the presets in :mod:`udssc_bench.perturbations.presets`, the leaderboard's twin of this scene's tracks in :data:`udssc_bench.scoring.protocol.TWINS` |
| safety layer | ``shield="none"`` (default, off); ``"gipps"``: the executed acceleration is capped so that the next speed v' meets v'·0.1 + v'²/(2·4.5) ≤ gap − 0.5 + max(v_lead²/(2·5) − 0.1·v_lead, 0) [m, m/s], i.e. the vehicle can stop 0.5 m behind a leader braking at 5 m/s² (the junction rule's virtual stop counts as a leader at rest: the host's right of way); ``"ttc"``: that, plus the barrier h = gap − 0.5 − 1.5·(v − v_lead) ≥ 0 on the real leader, kept by h' ≥ 0.8·h per step (τ = ``reward_conflict_ttc_s``, raised by twice the actuation lag ``act_lag_s`` where there is one); ``"defensive"``: ``"ttc"``, plus a stop before a junction conflict for any foe under way (> 0.5 m/s) that would reach it first, whatever its priority (``drivers.yield_gap``'s arrival test), a foe counting as in the conflict until its rear is out, and inside the junction holding the agent while it moves faster than 0.05 m/s (creeping included); every junction stop kept as a leader at rest, also one beyond a moving leader; a gap under s₀ across a lane's end measured along the route; near a junction where a foe that yields to the agent waits at the conflict, no harder acceleration than the host's; no lane change of the agent's own inside a junction; the barrier takes the real leader's braking over the last step (its speed change, the same leader) as going on over the next. Never below −5 m/s²; before the actuation faults, which it allows for; off in an episode at α = 0 (the host alone); from the true state, never the observation (:mod:`udssc_bench.shields`) |
| cost | ``infos[a]["cost"]`` (Safety-Gymnasium's convention): the seconds of the env step in which the agent closed on its real leader with time to collision below ``reward_conflict_ttc_s`` = 1.5 s, + 10 on the step it collides; ``episode_metrics()`` adds ``conflict_agent_s``, ``agent_s`` and ``shield_interventions`` (agent-steps the shield lowered) |

Scored: protocol-v6's tracks ``cross-v0`` and ``cross-state-v0`` (1 agent among 14, the flow
objective) and ``cross-7agents-state-v0`` (Flow's figureeight1: ``n_humans=7, n_agents=7``,
the flow objective, the state vector).

Version history: v0 — first release (observation types, ``state()``, ``render()``,
reward terms in infos, ``reward="flow"``, the perturbations, the shields and the per-step
``cost`` came later as options or infos; the defaults are unchanged).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.envs.loop import LoopEnv
from udssc_bench.sim.networks import CROSS_RADIUS_M, cross_net, cross_sources
from udssc_bench.sim.plain import PlainNetwork


@dataclass(frozen=True)
class CrossConfig(EnvConfig):
    """Cross settings (defaults: the seed paper's figure eight)."""

    n_humans: int = field(default=13, metadata={"help": "number of IDM human vehicles"})
    warmup_steps: int = field(default=0, metadata={"help": "IDM-only steps before the episode"})
    radius_m: float = field(
        default=CROSS_RADIUS_M, metadata={"help": "radius of the figure eight's two loops [m]"}
    )

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.radius_m >= 15.0:
            raise ConfigError(f"radius_m={self.radius_m}: the figure eight needs ≥ 15 m")


class CrossEnv(LoopEnv):
    """The Cross scene; see the module's env card."""

    metadata: ClassVar[dict] = {"name": "cross-v0", "render_modes": ["rgb_array"]}
    config_class = CrossConfig
    network_name = "cross"
    junction_exits = ("centre_top", "centre_left")

    @classmethod
    def network_sources(cls) -> PlainNetwork:
        return cross_sources()

    def net_file(self) -> Path:
        return cross_net(self.config.radius_m)[0]

    def loop_edges(self) -> tuple[str, ...]:
        return cross_net(self.config.radius_m)[1].loop
