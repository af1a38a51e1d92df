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

Version history: v0 — first release.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.envs.base import AUGMENTED_TYPE, HUMAN_TYPE, TrafficEnv
from udssc_bench.envs.city_traffic import arrivals
from udssc_bench.envs.trips import TripLog
from udssc_bench.sim.plain import PlainNetwork
from udssc_bench.sim.roundabout_net import NORTH, RING_SPEED_MPS, WEST, roundabout_sources

AGENT_ENTRY_LIMIT_STEPS = 600
"""steps ``av_0`` may wait for room at the north entry before the episode gives up"""
ENTRIES = ("north", "west")


@dataclass(frozen=True)
class RoundaboutConfig(EnvConfig):
    """Roundabout merge settings (defaults: Jang et al.'s inflows)."""

    n_agents: int = field(
        default=24, metadata={"help": "agent ids: the most controlled vehicles in an episode"}
    )
    n_humans: int = field(
        default=0, metadata={"help": "derived: humans come with the inflows", "derived": True}
    )
    horizon_steps: int = field(default=5000, metadata={"help": "simulated steps per episode"})
    warmup_steps: int = field(default=300, metadata={"help": "IDM-only steps before the episode"})
    speed_limit_mps: float = field(
        default=RING_SPEED_MPS, metadata={"help": "road speed limit [m/s]"}
    )
    idm_v0_mps: float = field(
        default=RING_SPEED_MPS, metadata={"help": "IDM desired speed v0 [m/s]"}
    )
    human_driver: str = field(
        default="sumo",
        metadata={"help": "sumo: SUMO's own IDM drives the humans (it yields at the merges)"},
    )
    sumo_guard: bool = field(
        default=False,
        metadata={"help": "SUMO's safe speed caps augmented vehicles (off, as on the merge)"},
    )
    reward: str = field(
        default="flow",
        metadata={"help": "reward form: flow (default) or seed; see udssc_bench.rewards"},
    )
    collision_scope: str = field(
        default="augmented",
        metadata={
            "help": "collisions that end the episode: augmented (those involving an agent) or any"
        },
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

    def __post_init__(self) -> None:
        for entry in ENTRIES:
            share = getattr(self, f"{entry}_controlled_share")
            if not 0.0 <= share <= 1.0:
                raise ConfigError(f"{entry}_controlled_share={share} is outside [0, 1]")
            rate = getattr(self, f"{entry}_inflow_veh_per_h")
            if rate < 0:
                raise ConfigError(f"{entry}_inflow_veh_per_h={rate} must be ≥ 0")
        if self.human_driver != "sumo":
            raise ConfigError(
                "human_driver='python': the roundabout's humans must yield at the merges, which "
                "SUMO's own IDM does ('sumo')"
            )
        object.__setattr__(self, "n_humans", 0)
        super().__post_init__()


class RoundaboutEnv(TrafficEnv):
    """The UDSSC roundabout merge; see the module's env card."""

    metadata: ClassVar[dict] = {"name": "udssc-roundabout-v0", "render_modes": ["rgb_array"]}
    config_class = RoundaboutConfig
    network_name = "roundabout"

    @classmethod
    def network_sources(cls) -> PlainNetwork:
        return roundabout_sources()

    def open_traffic(self) -> bool:
        return True

    def place_vehicles(self, rng: np.random.Generator) -> list[str]:
        cfg = self.config
        self.sim.add_route("north", list(NORTH))
        self.sim.add_route("west", list(WEST))
        n_steps = cfg.warmup_steps + AGENT_ENTRY_LIMIT_STEPS + 1 + cfg.horizon_steps
        dt = cfg.step_length_s
        self._arrivals = {
            e: arrivals(rng, n_steps, 1, getattr(cfg, f"{e}_inflow_veh_per_h"), dt)[:, 0]
            for e in ENTRIES
        }
        self._controlled = {
            e: rng.random(n_steps) < getattr(cfg, f"{e}_controlled_share") for e in ENTRIES
        }
        self._n_inflow = 0
        self._queued_agents = 0
        self._episode_clock0: int | None = None
        self._log = TripLog()
        return []

    def _enter(self, vid: str, vtype: str, route: str) -> None:
        self.sim.add_arrival(vid, route, vtype)
        self._log.request(vid, self.view.clock)

    def _queue_agent(self, route: str) -> None:
        self._enter(self.possible_agents[self._queued_agents], AUGMENTED_TYPE, route)
        self._queued_agents += 1

    def _before_sim_step(self) -> None:
        t = self.view.clock
        for entry in ENTRIES:
            if t >= len(self._arrivals[entry]) or not self._arrivals[entry][t]:
                continue
            started = self._episode_clock0 is not None
            ids_left = self._queued_agents < len(self.possible_agents)
            if started and ids_left and self._controlled[entry][t]:
                self._queue_agent(entry)
            else:
                self._enter(f"in_{self._n_inflow}", HUMAN_TYPE, entry)
                self._n_inflow += 1

    def _after_warmup(self) -> None:
        self._queue_agent("north")  # av_0 enters before the episode's first frame
        self._idle_until_an_agent(AGENT_ENTRY_LIMIT_STEPS, "the north entry")
        self._episode_clock0 = self.view.clock

    def _traffic_events(self, departed: tuple[str, ...], arrived: tuple[str, ...]) -> None:
        self._log.events(departed, arrived, self.view.clock, self._episode_clock0 is not None)

    def _n_waiting(self) -> int:
        return len(self._log.pending)

    def _extra_infos(self) -> dict[str, float | None]:
        dt = self.config.step_length_s
        start = self._episode_clock0 if self._episode_clock0 is not None else self.view.clock
        hours = max(self.view.clock - start, 1) * dt / 3600.0
        return {
            "outflow_veh_per_h": self._log.trips / hours,
            "trips_completed": self._log.trips,
            # 0 until a trip completes (trips_completed says so), as the merge's
            "mean_travel_time_s": self._log.mean_travel_time_s(dt) or 0.0,
            "max_travel_time_s": self._log.max_travel_time_s(dt),
            "waiting_at_entries": len(self._log.pending),
        }
