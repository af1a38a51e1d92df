"""UDSSC roundabout merge: the roundabout of Jang et al. (ICCPS 2019) in the scaled city, open
traffic from two entries into a single-lane ring.

| | |
|---|---|
| id | ``udssc-roundabout-v0`` (short name ``udssc-roundabout``) |
| network | a single-lane ring of radius 15 m; a north and a west entry, each 55 m of approach plus a 15 m merge, joining it at priority junctions (the ring has the right of way), and an exit beside each; 8 m/s everywhere, Jang's experiment's limits (``udssc_bench.sim.roundabout_net``, ``networks/roundabout/``) |
| traffic | open: Jang's inflows, 50 veh/h per stream as seeded Poisson arrivals: at the north entry one controlled and two human streams (``north_inflow_veh_per_h`` = 150, ``north_controlled_share`` = ⅓), at the west entry one controlled and three human streams (``west_inflow_veh_per_h`` = 200, ``west_controlled_share`` = ¼), controlled as long as agent ids are left (``n_agents`` = 24, the cap: ids are never reused); ``av_0`` enters at the north entry when the episode starts. Routes as Jang's: from the north a quarter of the ring, from the west three quarters, both out at the west exit. An agent that leaves is ``terminated`` with ``infos["left_city"] = True`` |
| observation | as every scene: ego raster (default), ``"raster-marked"``, ``"state"``, ``"grid"`` (``udssc_bench.observations``) |
| action | Box(−5, 3, (1,), float32): correction a₊ [m/s²]; applied a = (1 − α)·a₀ + α·a₊, clipped to [−5, 3] |
| reward | ``reward="flow"`` (default): Σ over the env step's 0.1 s steps of 1 − mean((8 − vᵢ)²)/8² over every vehicle on the road and every vehicle waiting to enter (at 0 m/s), split into ``speed`` and ``dispersion``, minus ``conflict`` = 5 × the share of agents whose time to collision with their leader is below 1.5 s; + ``collision_penalty`` on a collision |
| infos | as the merge: ``mean_speed_mps``, ``delay_veh_s``, ``outflow_veh_per_h``, ``trips_completed``, ``mean_travel_time_s`` and ``max_travel_time_s`` (Jang's two figures: from the request at an entry to the exit; 0 until a trip completes), ``waiting_at_entries`` |
| termination | a collision involving an agent ends the episode (``collision_scope="augmented"``); truncation after ``horizon_steps`` = 5000 steps of 0.1 s (500 s, Jang's 500 steps of 1 s) |
| warm-up | 300 steps of 0.1 s on IDM before the episode starts |
| humans | SUMO's own IDM (v₀ 8, s₀ 2, T 1, a 1, b 1.5, δ 4; ``human_driver="sumo"``, which yields at the merges) + the acceleration noise of every scene |
| augmented | a₀ is that IDM on the real leader, v₀ 8 m/s; SUMO's guard off (``sumo_guard=False``, as on the loops and the merge) |
| perturbations, safety layer, cost | as every scene (see :mod:`udssc_bench.envs.circle`'s card) |

Where it differs from Jang's: Jang's SUMO steps every 1 s, here every 0.1 s with a decision
every 1 s (the suite's); Jang's inflows are evenly spaced streams, here each entry's streams are
one seeded Poisson process with its controlled share (each seed its own traffic); Jang's
controlled vehicles see their leader, follower and six merging vehicles, here each agent has the
suite's observations; SUMO 1.28's junction model, not 2018's.

Scored: protocol-v6's track ``udssc-roundabout-state-v0`` (the state vector, seeds 0–9, the open
twin: sensor and actuation faults).

Version history: v0 — first release.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from udssc_bench.envs.open_road import OpenRoadConfig, OpenRoadEnv
from udssc_bench.sim.plain import PlainNetwork
from udssc_bench.sim.roundabout_net import NORTH, RING_SPEED_MPS, WEST, roundabout_sources

ENTRIES = ("north", "west")


@dataclass(frozen=True)
class RoundaboutConfig(OpenRoadConfig):
    """Roundabout merge settings (defaults: Jang et al.'s inflows)."""

    n_agents: int = field(
        default=24, metadata={"help": "agent ids: the most controlled vehicles in an episode"}
    )
    horizon_steps: int = field(default=5000, metadata={"help": "simulated steps per episode"})
    warmup_steps: int = field(default=300, metadata={"help": "IDM-only steps before the episode"})
    speed_limit_mps: float = field(
        default=RING_SPEED_MPS, metadata={"help": "road speed limit [m/s]"}
    )
    idm_v0_mps: float = field(
        default=RING_SPEED_MPS, metadata={"help": "IDM desired speed v0 [m/s]"}
    )
    north_inflow_veh_per_h: float = field(
        default=150.0, metadata={"help": "arrivals at the north entry [veh/h]"}
    )
    west_inflow_veh_per_h: float = field(
        default=200.0, metadata={"help": "arrivals at the west entry [veh/h]"}
    )
    north_controlled_share: float = field(
        default=1 / 3, metadata={"help": "share of north arrivals that are agents (0 … 1)"}
    )
    west_controlled_share: float = field(
        default=0.25, metadata={"help": "share of west arrivals that are agents (0 … 1)"}
    )

    humans_need_sumo: ClassVar[str] = (
        "the roundabout's humans must yield at the merges, which SUMO's own IDM does"
    )

    def __post_init__(self) -> None:
        for entry in ENTRIES:
            self.check_share(f"{entry}_controlled_share")
            self.check_rate(f"{entry}_inflow_veh_per_h")
        super().__post_init__()


class RoundaboutEnv(OpenRoadEnv):
    """The UDSSC roundabout merge; see the module's env card."""

    metadata: ClassVar[dict] = {"name": "udssc-roundabout-v0", "render_modes": ["rgb_array"]}
    config_class = RoundaboutConfig
    network_name = "roundabout"
    first_route = "north"
    entry_name = "the north entry"

    @classmethod
    def network_sources(cls) -> PlainNetwork:
        return roundabout_sources()

    def place_vehicles(self, rng: np.random.Generator) -> list[str]:
        cfg = self.config
        self.sim.add_route("north", list(NORTH))
        self.sim.add_route("west", list(WEST))
        self._arrivals = {
            e: self._arrival_steps(rng, getattr(cfg, f"{e}_inflow_veh_per_h")) for e in ENTRIES
        }
        self._controlled = {
            e: self._controlled_steps(rng, getattr(cfg, f"{e}_controlled_share")) for e in ENTRIES
        }
        self._start_trips()
        return []

    def _before_sim_step(self) -> None:
        t = self.view.clock
        for entry in ENTRIES:
            if t < len(self._arrivals[entry]) and self._arrivals[entry][t]:
                self._arrive(entry, bool(self._controlled[entry][t]))

    road_mark_label: ClassVar[str] = "merge"
    road_axis_label: ClassVar[str] = "position along the west entry's route [m]"

    def _route_offsets(self) -> dict[str, float]:
        """Each edge of the west entry's route → its start's distance from that route's start
        [m] (SUMO's driving distance, the junctions' internal lanes included)."""
        if getattr(self, "_offsets", None) is None:
            self._offsets = {e: self.sim.distance_along(WEST[0], 0.0, e, 0.0) for e in WEST}
        return self._offsets

    @property
    def road_marks_m(self) -> tuple[float, ...]:
        """Where the two entries join the ring along the west entry's route [m]: the west
        merge, then the north one (the pictures mark them)."""
        off = self._route_offsets()
        return (off[WEST[2]], off[NORTH[2]])

    def highway_position_m(self) -> np.ndarray:
        """Every vehicle's position along the west entry's route [m] (N,): the route the
        pictures draw, from its entry three quarters round the ring to the west exit. A north
        vehicle is on it once it joins the ring; NaN for one still on the north entry, and for
        one inside a junction (its internal lane is a few metres long)."""
        off = self._route_offsets()
        vids = self.vehicle_ids
        base = np.array([off.get(r, np.nan) for r in self.sim.road_ids(vids)], dtype=float)
        return base + self.sim.lane_positions(vids)
