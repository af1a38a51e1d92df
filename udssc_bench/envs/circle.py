"""Circle: a single-lane ring road, the setting of Sugiyama's and Stern's stop-and-go wave experiments.

| | |
|---|---|
| id | ``circle-v0`` |
| network | single-lane ring, ``ring_length_m`` = 260 m, 30 m/s limit, no junction conflict |
| vehicles | ``n_humans`` = 21 IDM humans + ``n_agents`` = 1 augmented, evenly spread, ± ``jitter_m`` = 1 m |
| agents | ``av_0`` … ``av_{n_agents-1}``, fixed for the episode |
| observation | Box(0, 255, (100, 100, 5), uint8): ego raster, 25 m radius, 2 px/m, heading up, 5 frames 1 s apart, newest last (``observation="raster"``, default); ``"raster-marked"``, ``"state"`` (float32 (21,)) and ``"grid"`` (float32 (25, 25, 3)) are the other types, with the same dynamics (``udssc_bench.observations``) |
| global | ``state()``: float32 (N, 6) per vehicle (present, augmented, x, y, speed, heading); ``render_mode="rgb_array"``: the scene from above, agents red |
| action | Box(−5, 3, (1,), float32): correction a₊ [m/s²]; applied a = (1 − α)·a₀ + α·a₊, clipped to [−5, 3] |
| reward | Σ over the env step's 0.1 s steps of (0.8·v_avg − 0.2·v_std)/30, shared by all agents; + ``collision_penalty`` on a collision |
| termination | a collision (any vehicles) ends the episode for every agent; truncation after ``horizon_steps`` = 3000 steps of 0.1 s (300 env steps of 1 s) |
| warm-up | 250 steps of 0.1 s with every driver on IDM before the episode starts |
| humans | IDM (v₀ 30, s₀ 2, T 1, a 1, b 1.5, δ 4) + acceleration noise σ·√dt·N(0,1), σ = 0.2, applied as speeds, capped by SUMO's safe speed (speed mode 25) |
| augmented | a₀ is that same noisy IDM on its real leader; SUMO's guard off unless ``sumo_guard=True`` |
| perturbations | off by default: heterogeneous humans (``human_spread``), SUMO's Krauss/EIDM humans (``human_model``), sensor faults (``obs_noise_std``, ``obs_drop_prob``, ``obs_latency_frames``, ``obs_pose_noise_m``), actuation faults (``act_delay_steps``, ``act_lag_s``, ``act_noise_std_mps2``); units and rules in :mod:`udssc_bench.perturbations`, the presets in :mod:`udssc_bench.perturbations.presets`, the leaderboard's twin of this scene's tracks in :data:`udssc_bench.scoring.protocol.TWINS` |
| safety layer | ``shield="none"`` (default, off); ``"gipps"``: the executed acceleration is capped so that the next speed v' meets v'·0.1 + v'²/(2·4.5) ≤ gap − 0.5 + max(v_lead²/(2·5) − 0.1·v_lead, 0) [m, m/s], i.e. the vehicle can stop 0.5 m behind a leader braking at 5 m/s² (the junction rule's virtual stop counts as a leader at rest: the host's right of way); ``"ttc"``: that, plus the barrier h = gap − 0.5 − 1.5·(v − v_lead) ≥ 0 on the real leader, kept by h' ≥ 0.8·h per step (τ = ``reward_conflict_ttc_s``, raised by twice the actuation lag ``act_lag_s`` where there is one); ``"defensive"``: ``"ttc"``, plus a stop before a junction conflict for any foe under way (> 0.5 m/s) that would reach it first, whatever its priority (``drivers.yield_gap``'s arrival test), a foe counting as in the conflict until its rear is out, and inside the junction holding the agent while it moves faster than 0.05 m/s (creeping included); every junction stop kept as a leader at rest, also one beyond a moving leader; a gap under s₀ across a lane's end measured along the route; near a junction where a foe that yields to the agent waits at the conflict, no harder acceleration than the host's; no lane change of the agent's own inside a junction; the barrier takes the real leader's braking over the last step (its speed change, the same leader) as going on over the next. Never below −5 m/s²; before the actuation faults, which it allows for; off in an episode at α = 0 (the host alone); from the true state, never the observation (:mod:`udssc_bench.shields`) |
| cost | ``infos[a]["cost"]`` (Safety-Gymnasium's convention): the seconds of the env step in which the agent closed on its real leader with time to collision below ``reward_conflict_ttc_s`` = 1.5 s, + 10 on the step it collides; ``episode_metrics()`` adds ``conflict_agent_s``, ``agent_s`` and ``shield_interventions`` (agent-steps the shield lowered) |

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
from udssc_bench.sim.networks import DEFAULT_RING_LENGTH_M, circle_net, circle_sources
from udssc_bench.sim.plain import PlainNetwork


@dataclass(frozen=True)
class CircleConfig(EnvConfig):
    """Circle settings (defaults: the seed paper's ring)."""

    ring_length_m: float = field(
        default=DEFAULT_RING_LENGTH_M, metadata={"help": "length of the ring road [m]"}
    )

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.ring_length_m >= 40.0:
            raise ConfigError(f"ring_length_m={self.ring_length_m}: the ring needs ≥ 40 m")


class CircleEnv(LoopEnv):
    """The Circle scene; see the module's env card."""

    metadata: ClassVar[dict] = {"name": "circle-v0", "render_modes": ["rgb_array"]}
    config_class = CircleConfig
    has_junctions = False
    network_name = "circle"

    @classmethod
    def network_sources(cls) -> PlainNetwork:
        return circle_sources()

    def net_file(self) -> Path:
        return circle_net(self.config.ring_length_m)[0]

    def loop_edges(self) -> tuple[str, ...]:
        return circle_net(self.config.ring_length_m)[1].loop
