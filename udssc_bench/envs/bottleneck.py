"""Bottleneck: Flow's bottleneck (bottleneck0–1 at scaling n = 1, Vinitsky et al. 2018), open
traffic through two zipper lane drops, 4 → 2 → 1 lanes.

| | |
|---|---|
| id | ``bottleneck-v0`` (short name ``bottleneck``) |
| network | a straight road: 100, 310 and 140 m with 4 lanes, then 280 m with 2 lanes, then 155 m with 1 lane; each lane drop a zipper merge; 23 m/s (``udssc_bench.sim.bottleneck_net``, ``networks/bottleneck/``) |
| traffic | open: vehicles arrive at the road's start as seeded Poisson arrivals (``inflow_veh_per_h`` = 1900, Flow's 2018 value at n = 1), entering at 10 m/s (Flow's) on SUMO's best lane; each arrival after the episode starts is controlled with probability ``controlled_share`` = 0.1 (Flow's), as long as agent ids are left (``n_agents`` = 40, the cap: ids are never reused); ``av_0`` enters when the episode starts. Every vehicle leaves at the road's end; an agent that leaves is ``terminated`` with ``infos["left_city"] = True`` |
| observation | as every scene: ego raster (default), ``"raster-marked"``, ``"state"``, ``"grid"`` (``udssc_bench.observations``) |
| action | Box(−5, 3, (1,), float32): correction a₊ [m/s²]; applied a = (1 − α)·a₀ + α·a₊, clipped to [−5, 3]; lane changes are SUMO's (the agent controls the acceleration only) |
| reward | ``reward="flow"`` (default): Σ over the env step's 0.1 s steps of 1 − mean((23 − vᵢ)²)/23² over every vehicle on the road and every vehicle waiting to enter (at 0 m/s), split into ``speed`` and ``dispersion``, minus ``conflict`` = 5 × the share of agents whose time to collision with their leader is below 1.5 s; + ``collision_penalty`` on a collision |
| infos | as the merge: ``mean_speed_mps``, ``delay_veh_s``, ``outflow_veh_per_h`` (Flow's bottleneck score: vehicles that left per hour since the episode began), ``trips_completed``, ``mean_travel_time_s`` and ``max_travel_time_s`` (0 until a trip completes), ``waiting_at_entries`` |
| termination | a collision involving an agent ends the episode (``collision_scope="augmented"``); truncation after ``horizon_steps`` = 5000 steps of 0.1 s (500 s: Flow's 1000 steps of 0.5 s, over which it measures the outflow) |
| warm-up | 200 steps of 0.1 s on IDM before the episode starts (Flow's 40 steps of 0.5 s) |
| humans | SUMO's own IDM (v₀ 23, s₀ 2, T 1, a 1, b 1.5, δ 4; ``human_driver="sumo"``) with SUMO's lane-change model + the acceleration noise of every scene |
| augmented | a₀ is that IDM on the real leader; at a lane drop it yields to a vehicle on the other lane only when that one is nearer the merge (turns, as SUMO's zipper humans take them; yielding to every one, as at a priority junction, or to every one that would arrive first, waits for ever beside a queue: measured); SUMO's guard off (``sumo_guard=False``, as on the merge) |
| perturbations, cost | as every scene (see :mod:`udssc_bench.envs.circle`'s card) |
| safety layer | as every scene; at the zippers only ``"defensive"`` holds: it follows the vehicle nearer the merge from the first step SUMO lists it within the agent's stopping reach until the agent is past the merge (driving distances to the shared edge, less 5 m, s₀ = 2 m behind), measures a gap under s₀ across a lane's end along the route, and keeps the agents from changing lanes inside a junction; flooring it collides behind ``"gipps"`` and ``"ttc"`` (a merging vehicle is in neither's leader search), never behind ``"defensive"`` (``tests/test_shielded_envs.py``) |

Where it differs from Flow's: Flow steps SUMO every 0.5 s, here every 0.1 s with a decision every
1 s (the suite's); Flow's inflow is evenly spaced on random lanes, here seeded Poisson arrivals
on SUMO's best lane; Flow's bottleneck controls per-segment speed limits centrally (and, in
bottleneck2, n = 2), here each controlled vehicle is an agent with its own observation and the
shared policy; n = 2 (bottleneck2's 8 → 4 → 2 lanes) is not built yet.

Version history: v0 — first release.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from udssc_bench.envs.open_road import OpenRoadConfig, OpenRoadEnv
from udssc_bench.sim.bottleneck_net import ROUTE, SPEED_LIMIT_MPS, ZIPPERS_M, bottleneck_sources
from udssc_bench.sim.plain import PlainNetwork

DEPART_SPEED = "10"
"""entry speed [m/s], Flow's bottleneck inflow's (SUMO inserts a vehicle once it is safe)"""


@dataclass(frozen=True)
class BottleneckConfig(OpenRoadConfig):
    """Bottleneck settings (defaults: Flow's bottleneck at n = 1, 10 % controlled)."""

    n_agents: int = field(
        default=40, metadata={"help": "agent ids: the most controlled vehicles in an episode"}
    )
    horizon_steps: int = field(default=5000, metadata={"help": "simulated steps per episode"})
    warmup_steps: int = field(default=200, metadata={"help": "IDM-only steps before the episode"})
    speed_limit_mps: float = field(
        default=SPEED_LIMIT_MPS, metadata={"help": "road speed limit [m/s]"}
    )
    idm_v0_mps: float = field(
        default=SPEED_LIMIT_MPS, metadata={"help": "IDM desired speed v0 [m/s]"}
    )
    inflow_veh_per_h: float = field(
        default=1900.0, metadata={"help": "arrivals at the road's start [veh/h]"}
    )
    controlled_share: float = field(
        default=0.1, metadata={"help": "share of arrivals that are agents (0 … 1)"}
    )

    humans_need_sumo: ClassVar[str] = (
        "the bottleneck's humans change lanes at the lane drops, which SUMO's own model does"
    )

    def __post_init__(self) -> None:
        self.check_share("controlled_share")
        self.check_rate("inflow_veh_per_h")
        super().__post_init__()


class BottleneckEnv(OpenRoadEnv):
    """Flow's bottleneck; see the module's env card."""

    metadata: ClassVar[dict] = {"name": "bottleneck-v0", "render_modes": ["rgb_array"]}
    config_class = BottleneckConfig
    network_name = "bottleneck"
    lane_change_mode = None  # keep SUMO's lane-change model: the lane drops need it
    zipper_junctions = True  # the lane drops are zippers: the nearer one goes first
    first_route = "road"
    depart_speeds: ClassVar[dict[str, str]] = {"road": DEPART_SPEED}
    entry_name = "the road's start"

    @classmethod
    def network_sources(cls) -> PlainNetwork:
        return bottleneck_sources()

    def place_vehicles(self, rng: np.random.Generator) -> list[str]:
        cfg = self.config
        self.sim.add_route("road", list(ROUTE))
        self._arrivals = self._arrival_steps(rng, cfg.inflow_veh_per_h)
        self._controlled = self._controlled_steps(rng, cfg.controlled_share)
        self._start_trips()
        return []

    def _before_sim_step(self) -> None:
        t = self.view.clock
        if t < len(self._arrivals) and self._arrivals[t]:
            self._arrive("road", bool(self._controlled[t]))

    road_marks_m: ClassVar[tuple[float, ...]] = ZIPPERS_M
    """the lane drops along the road [m] (the pictures mark them)"""
    road_mark_label: ClassVar[str] = "lane drop"
    road_axis_label: ClassVar[str] = "position along the road [m]"

    def highway_position_m(self) -> np.ndarray:
        """Every vehicle's position along the road from its start [m] (N,): the road runs along
        the x axis from 0 (the pictures read this; every lane alike)."""
        return self.sim.positions(self.vehicle_ids)[:, 0].astype(float)
