"""Merge: Flow's on-ramp merge (merge0–2, Vinitsky et al. 2018), open traffic on one highway lane.

| | |
|---|---|
| id | ``merge-v0`` (short name ``merge``) |
| network | single-lane highway: 100 m of inflow edge, 500 m before the merge, 100 m after it; a single-lane ramp of 100 m of inflow plus 100 m at 45° joins it at a priority junction (the highway has the right of way); 30 m/s everywhere (``udssc_bench.sim.merge_net``, ``networks/merge/``) |
| traffic | open: humans arrive at the highway's start as seeded Poisson arrivals (``highway_inflow_veh_per_h`` = 2000) and at the ramp's (``ramp_inflow_veh_per_h`` = 100, all human); each highway arrival after the episode starts is controlled with probability ``controlled_share`` = 0.1 (Flow's merge0; merge1 0.25, merge2 0.333: :data:`LAYOUTS`), as long as agent ids are left (``n_agents`` = 32, the cap: ids are never reused); ``av_0`` enters when the episode starts. The highway starts filled: humans every 45 m on its edges (the inflow's spacing at ≈ 25 m/s). Every vehicle leaves at the end of ``center``; an agent that leaves is ``terminated`` with ``infos["left_city"] = True`` |
| observation | as every scene: ego raster (default), ``"raster-marked"``, ``"state"``, ``"grid"`` (``udssc_bench.observations``) |
| action | Box(−5, 3, (1,), float32): correction a₊ [m/s²]; applied a = (1 − α)·a₀ + α·a₊, clipped to [−5, 3] |
| reward | ``reward="flow"`` (default): Σ over the env step's 0.1 s steps of 1 − mean((30 − vᵢ)²)/30² over every vehicle on the road and every vehicle waiting to enter (at 0 m/s), split into ``speed`` and ``dispersion``, minus ``conflict`` = 5 × the share of agents whose time to collision with their leader is below 1.5 s; + ``collision_penalty`` on a collision |
| infos | as the city: ``mean_speed_mps`` (Flow's merge score is the mean speed of the vehicles on the road), ``delay_veh_s``, and ``outflow_veh_per_h`` (vehicles that left per hour since the episode began), ``trips_completed``, ``mean_travel_time_s`` and ``max_travel_time_s`` (from the request at an entry to the exit; 0 until a trip completes), ``waiting_at_entries`` |
| termination | a collision involving an agent ends the episode (``collision_scope="augmented"``); truncation after ``horizon_steps`` = 3750 steps of 0.1 s (375 s, Flow's 750 steps of 0.5 s) |
| warm-up | 300 steps of 0.1 s on IDM before the episode starts |
| humans | SUMO's own IDM (v₀ 30, s₀ 2, T 1, a 1, b 1.5, δ 4; ``human_driver="sumo"``, which yields at the merge) + the acceleration noise of every scene |
| augmented | a₀ is that IDM on the real leader; SUMO's guard off (``sumo_guard=False``, as on the loops: with it, floor it at α = 0.7 never collides and beats IDM, 2252.6 against 2204.4 on seeds 0–2 when this scene was added; the agents drive on the highway, which has the right of way) |
| perturbations, safety layer, cost | as every scene (see :mod:`udssc_bench.envs.circle`'s card) |

Where it differs from Flow's: Flow steps SUMO every 0.5 s, here every 0.1 s with a decision every
1 s (the suite's); Flow's inflows are evenly spaced, here they are seeded Poisson arrivals (each
seed its own traffic); Flow starts the highway empty, here it starts filled and warms up 30 s;
Flow's controlled vehicles take the accelerations of one central policy, here each is an agent
with its own observation and the shared policy.

Scored: protocol-v6's track ``merge-state-v0`` (merge0, the state vector, seeds 0–9, the open
twin: sensor and actuation faults).

Version history: v0 — first release (``max_travel_time_s`` added to the infos later; the episodes are the same).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from udssc_bench.envs.base import HUMAN_TYPE
from udssc_bench.envs.open_road import OpenRoadConfig, OpenRoadEnv
from udssc_bench.sim.merge_net import (
    HIGHWAY,
    INFLOW_EDGE_M,
    PRE_MERGE_M,
    RAMP,
    SPEED_LIMIT_MPS,
    merge_sources,
)
from udssc_bench.sim.plain import PlainNetwork

LAYOUTS: dict[str, dict[str, float | int]] = {
    "merge0": {"controlled_share": 0.1, "n_agents": 32},
    "merge1": {"controlled_share": 0.25, "n_agents": 72},
    "merge2": {"controlled_share": 1 / 3, "n_agents": 96},
}
"""Flow's three merge benchmarks as config overrides (the agent cap about 1.5 × the expected
number of controlled arrivals in 375 s)"""
DEPART_SPEED_MPS = {"highway": "10", "ramp": "7.5"}
"""entry speeds [m/s], Flow's merge inflows' (SUMO inserts a vehicle once that speed is safe)"""
START_SPACING_M = 45.0
"""the highway's initial humans' spacing: 2000 veh/h at ≈ 25 m/s"""


@dataclass(frozen=True)
class MergeConfig(OpenRoadConfig):
    """On-ramp merge settings (defaults: Flow's merge0)."""

    n_agents: int = field(
        default=32, metadata={"help": "agent ids: the most controlled vehicles in an episode"}
    )
    horizon_steps: int = field(default=3750, metadata={"help": "simulated steps per episode"})
    warmup_steps: int = field(default=300, metadata={"help": "IDM-only steps before the episode"})
    speed_limit_mps: float = field(
        default=SPEED_LIMIT_MPS, metadata={"help": "road speed limit [m/s]"}
    )
    highway_inflow_veh_per_h: float = field(
        default=2000.0, metadata={"help": "arrivals at the highway's start [veh/h]"}
    )
    ramp_inflow_veh_per_h: float = field(
        default=100.0, metadata={"help": "arrivals at the ramp's start, all human [veh/h]"}
    )
    controlled_share: float = field(
        default=0.1, metadata={"help": "share of highway arrivals that are agents (0 … 1)"}
    )

    humans_need_sumo: ClassVar[str] = (
        "the merge's humans must yield at the junction, which SUMO's own IDM does"
    )

    def __post_init__(self) -> None:
        self.check_share("controlled_share")
        for name in ("highway_inflow_veh_per_h", "ramp_inflow_veh_per_h"):
            self.check_rate(name)
        super().__post_init__()


class MergeEnv(OpenRoadEnv):
    """The on-ramp merge; see the module's env card."""

    metadata: ClassVar[dict] = {"name": "merge-v0", "render_modes": ["rgb_array"]}
    config_class = MergeConfig
    network_name = "merge"
    first_route = "highway"
    depart_speeds = DEPART_SPEED_MPS
    entry_name = "the highway's start"

    @classmethod
    def network_sources(cls) -> PlainNetwork:
        return merge_sources()

    def place_vehicles(self, rng: np.random.Generator) -> list[str]:
        cfg = self.config
        self.sim.add_route("highway", list(HIGHWAY))
        self.sim.add_route("ramp", list(RAMP))
        ids = []
        for k, edge in enumerate(HIGHWAY[:2]):  # the highway starts filled, up to the merge
            self.sim.add_route(f"highway_{k}", list(HIGHWAY[k:]))
            length = self.sim.edge_length(edge)
            for pos in np.arange(cfg.vehicle_length_m + 1.0, length - 1.0, START_SPACING_M):
                vid = f"human_{len(ids)}"
                self.sim.add_vehicle(vid, f"highway_{k}", HUMAN_TYPE, float(pos))
                ids.append(vid)
        self._highway = self._arrival_steps(rng, cfg.highway_inflow_veh_per_h)
        self._ramp = self._arrival_steps(rng, cfg.ramp_inflow_veh_per_h)
        self._controlled = self._controlled_steps(rng, cfg.controlled_share)
        self._start_trips()
        return ids

    def _before_sim_step(self) -> None:
        t = self.view.clock
        if t >= len(self._highway):
            return
        if self._highway[t]:
            self._arrive("highway", bool(self._controlled[t]))
        if self._ramp[t]:
            self._arrive("ramp", False)  # the ramp's arrivals are all human

    road_marks_m: ClassVar[tuple[float, ...]] = (INFLOW_EDGE_M + PRE_MERGE_M,)
    """the merge point along the highway [m] (the pictures mark it)"""

    def highway_position_m(self) -> np.ndarray:
        """Every vehicle's position along the highway from its start [m] (N,), NaN for one on
        the ramp (the highway runs along y = 0 from x = −100 m; the pictures read this)."""
        xy = self.sim.positions(self.vehicle_ids)
        on = np.abs(xy[:, 1]) < 1.0
        return np.where(on, xy[:, 0] + INFLOW_EDGE_M, np.nan)
