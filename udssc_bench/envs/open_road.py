"""What the open-road scenes share (the merge, the roundabout, the bottleneck): vehicles arrive on
routes as seeded Poisson streams, an arrival after the episode starts is an agent with the
stream's controlled share while agent ids last, ``av_0`` enters on the first route when the
episode starts, and the episode reports the trips (:class:`~udssc_bench.envs.trips.TripLog`).

A scene subclasses :class:`OpenRoadConfig` and :class:`OpenRoadEnv`, draws its streams in
``place_vehicles`` (ending with :meth:`OpenRoadEnv._start_trips`) and calls
:meth:`OpenRoadEnv._arrive` from ``_before_sim_step``; everything else here is the scene
protocol's hooks (:mod:`udssc_bench.envs.scene`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.envs.base import AUGMENTED_TYPE, HUMAN_TYPE, TrafficEnv
from udssc_bench.envs.city_traffic import arrivals
from udssc_bench.envs.trips import TripLog

AGENT_ENTRY_LIMIT_STEPS = 600
"""steps ``av_0`` may wait for room at its entry before the episode gives up"""


@dataclass(frozen=True)
class OpenRoadConfig(EnvConfig):
    """The settings every open-road scene shares (each scene sets its own defaults)."""

    n_humans: int = field(
        default=0, metadata={"help": "derived: humans come with the inflows", "derived": True}
    )
    human_driver: str = field(
        default="sumo",
        metadata={"help": "sumo: SUMO's own IDM drives the humans (it yields at junctions)"},
    )
    sumo_guard: bool = field(
        default=False,
        metadata={
            "help": "SUMO's safe speed caps augmented vehicles (off, as on the loops: with it, "
            "flooring it never collides)"
        },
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

    humans_need_sumo: ClassVar[str] = "the scene's humans need SUMO's own driver model"
    """why ``human_driver="python"`` is refused (the scene's card says it too)"""
    traffic: ClassVar[str] = "open"
    """always open traffic (the city's config has it as a field): the robustness twin of an
    open scene leaves out heterogeneous humans, whose vehicles come and go"""

    def check_share(self, name: str) -> None:
        """A share field within [0, 1], else a ConfigError naming it."""
        share = getattr(self, name)
        if not 0.0 <= share <= 1.0:
            raise ConfigError(f"{name}={share} is outside [0, 1]")

    def check_rate(self, name: str) -> None:
        """An inflow field ≥ 0 [veh/h], else a ConfigError naming it."""
        rate = getattr(self, name)
        if rate < 0:
            raise ConfigError(f"{name}={rate} must be ≥ 0")

    def __post_init__(self) -> None:
        if self.human_driver != "sumo":
            raise ConfigError(f"human_driver='python': {self.humans_need_sumo} ('sumo')")
        object.__setattr__(self, "n_humans", 0)
        super().__post_init__()


class OpenRoadEnv(TrafficEnv):
    """An open-road scene: see the module docstring."""

    first_route: ClassVar[str] = ""
    """the route ``av_0`` enters on"""
    depart_speeds: ClassVar[dict[str, str]] = {}
    """per route, SUMO's ``departSpeed`` (a speed [m/s] or "max"; "max" when absent)"""
    entry_name: ClassVar[str] = "its entry"
    """where ``av_0`` waits, for the error when it finds no room"""

    def open_traffic(self) -> bool:
        return True

    def _arrival_steps(self, rng, rate_veh_per_h: float) -> np.ndarray:
        """A stream's seeded Poisson arrivals: per SUMO step of the warm-up, av_0's entry wait
        and the horizon, whether a vehicle arrives (bool, (n,))."""
        cfg = self.config
        return arrivals(rng, self._stream_steps(), 1, rate_veh_per_h, cfg.step_length_s)[:, 0]

    def _controlled_steps(self, rng, share: float) -> np.ndarray:
        """Per SUMO step of the same span, whether an arrival then is controlled (bool, (n,))."""
        return rng.random(self._stream_steps()) < share

    def _stream_steps(self) -> int:
        cfg = self.config
        return cfg.warmup_steps + AGENT_ENTRY_LIMIT_STEPS + 1 + cfg.horizon_steps

    def _start_trips(self) -> None:
        """A new episode's counters (``place_vehicles`` calls it)."""
        self._n_inflow = 0
        self._queued_agents = 0
        self._episode_clock0: int | None = None
        self._log = TripLog()

    def _enter(self, vid: str, vtype: str, route: str) -> None:
        self.sim.add_arrival(vid, route, vtype, self.depart_speeds.get(route, "max"))
        self._log.request(vid, self.view.clock)

    def _queue_agent(self, route: str) -> None:
        self._enter(self.possible_agents[self._queued_agents], AUGMENTED_TYPE, route)
        self._queued_agents += 1

    def _arrive(self, route: str, controlled: bool) -> None:
        """One arrival on ``route``: an agent when ``controlled``, the episode has started and
        ids are left, else a human."""
        started = self._episode_clock0 is not None
        if started and controlled and self._queued_agents < len(self.possible_agents):
            self._queue_agent(route)
        else:
            self._enter(f"in_{self._n_inflow}", HUMAN_TYPE, route)
            self._n_inflow += 1

    def _after_warmup(self) -> None:
        self._queue_agent(self.first_route)  # av_0 enters before the episode's first frame
        self._idle_until_an_agent(AGENT_ENTRY_LIMIT_STEPS, self.entry_name)
        self._episode_clock0 = self.view.clock

    def _traffic_events(self, departed: tuple[str, ...], arrived: tuple[str, ...]) -> None:
        # trips count from the episode's start, from the request at the entry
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
            # 0 until a trip completes (trips_completed says so): None would reach the infos as
            # NaN, which no two resets compare equal on (PettingZoo's seed test)
            "mean_travel_time_s": self._log.mean_travel_time_s(dt) or 0.0,
            "max_travel_time_s": self._log.max_travel_time_s(dt),
            "waiting_at_entries": len(self._log.pending),
        }
