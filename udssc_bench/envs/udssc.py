"""UDSSC: the University of Delaware Scaled Smart City (MiniCity replica), several augmented drivers.

| | |
|---|---|
| id | ``udssc-v1`` (short name ``udssc``); ``udssc-v0`` keeps v0's defaults |
| network | MiniCity replica: 95 edges (43 two-lane), ≈ 2.27 km of road, two two-lane roundabouts, nine priority intersections, three lane drops, merges; no traffic lights; 15 m/s limit everywhere (see ``networks/udssc/README.md``) |
| vehicles | ``n_vehicles_total`` = 60, of which ``n_agents`` = 4 augmented (any 1 … 60), the rest IDM humans; spread over every lane at ≥ 10 m spacing, seeded |
| routes | ``traffic="closed"`` (default): each vehicle follows a seeded random walk (a random next edge at every junction), long enough for the episode, so the agent set is fixed. ``traffic="open"``: see below |
| agents | ``av_0`` … ``av_{n_agents-1}``, one shared reward; closed: fixed for the episode |
| observation | Box(0, 255, (100, 100, 5), uint8) per agent: ego raster, 25 m radius, 2 px/m, heading up, 5 frames 1 s apart, newest last (``observation="raster"``, default); ``"raster-marked"``, ``"state"`` (float32 (21,)) and ``"grid"`` (float32 (25, 25, 3)) are the other types, with the same dynamics (``udssc_bench.observations``) |
| global | ``state()``: float32 (N, 6) per vehicle (present, augmented, x, y, speed, heading); ``render_mode="rgb_array"``: the scene from above, agents red |
| action | Box(−5, 3, (1,), float32) per agent: correction a₊ [m/s²]; a = (1 − α)·a₀ + α·a₊, clipped to [−5, 3]; augmented vehicles control acceleration only and keep SUMO's lane choice |
| reward | ``reward="flow"``: Σ over the env step's 0.1 s steps of 1 − mean((15 − vᵢ)²)/15² over every vehicle in the city (and, with open traffic, every vehicle waiting at a gate, at 0 m/s), split as ``speed`` = 1 − ((15 − v̄)/15)² and ``dispersion`` = −Var(v)/15², minus ``conflict`` = 5 × the share of agents whose time to collision with their leader is below 1.5 s; + ``collision_penalty`` on a collision. Each term is in the infos as ``reward_<term>``. ``reward="seed"``: the seed's (0.8·v_avg − 0.2·v_std)/15 with v_std = sqrt(Σ(vᵢ − v̄)²) |
| termination | a collision involving an augmented vehicle ends the episode for every agent (``collision_scope="augmented"``); humans touching inside SUMO's junction model are counted as ``human_contacts`` and drive on; truncation after 3000 steps of 0.1 s |
| warm-up | 100 steps of 0.1 s of IDM for everyone |
| humans | SUMO's own IDM with the seed's parameters (v₀ 15 = the limit, s₀ 2, T 1, a 1, b 1.5, δ 4) and SUMO's junction, stop-sign, roundabout and lane-change models (``human_driver="sumo"``; humans driven by speed commands gridlock at all-way stops), plus the seed's acceleration noise: SUMO's IDM has none, so σ·√dt·N(0,1)·dt (σ = ``noise_std`` = 0.2) is added to each human's speed after every step. On Circle this driver matches the numpy IDM: noise-free, the same speeds to 1e-3 m/s; with noise, 10 seeds, return 236.1 vs 245.0 (−3.6 %) and v_std 6.14 vs 5.88 m/s (+4.4 %). In the city (IDM, 4 agents, seeds 0–15) noise-free → noisy: mean speed 3.41 → 3.41 m/s, standing 11.9 → 11.0 %, junction passages 22.0k → 22.0k per hour, no teleports and no gridlock on any seed |
| augmented | a₀ = the same IDM on the real leader, computed here; ``sumo_guard`` is **on** by default in the city: SUMO's safe speed, right of way and stop signs cap the blended speed (an unguarded a₀ cannot follow the all-way stops; ``sumo_guard=False`` adds the ``drivers.yield_gap`` rule and lets corrections crash); SUMO's lane-change model |
| perturbations | off by default: heterogeneous humans (``human_spread``), SUMO's Krauss/EIDM humans (``human_model``), sensor faults (``obs_noise_std``, ``obs_drop_prob``, ``obs_latency_frames``, ``obs_pose_noise_m``), actuation faults (``act_delay_steps``, ``act_lag_s``, ``act_noise_std_mps2``); units and rules in :mod:`udssc_bench.perturbations`, the presets in :mod:`udssc_bench.perturbations.presets`, the leaderboard's twin of this scene's tracks in :data:`udssc_bench.scoring.protocol.TWINS` |
| safety layer | ``shield="none"`` (default, off); ``"gipps"``: the executed acceleration is capped so that the next speed v' meets v'·0.1 + v'²/(2·4.5) ≤ gap − 0.5 + max(v_lead²/(2·5) − 0.1·v_lead, 0) [m, m/s], i.e. the vehicle can stop 0.5 m behind a leader braking at 5 m/s² (the junction rule's virtual stop counts as a leader at rest: the host's right of way); ``"ttc"``: that, plus the barrier h = gap − 0.5 − 1.5·(v − v_lead) ≥ 0 on the real leader, kept by h' ≥ 0.8·h per step (τ = ``reward_conflict_ttc_s``, raised by twice the actuation lag ``act_lag_s`` where there is one); ``"defensive"``: ``"ttc"``, plus a stop before a junction conflict for any foe under way (> 0.5 m/s) that would reach it first, whatever its priority (``drivers.yield_gap``'s arrival test), a foe counting as in the conflict until its rear is out, and inside the junction holding the agent while it moves faster than 0.05 m/s (creeping included); every junction stop kept as a leader at rest, also one beyond a moving leader; a gap under s₀ across a lane's end measured along the route; near a junction where a foe that yields to the agent waits at the conflict, no harder acceleration than the host's; no lane change of the agent's own inside a junction; the barrier takes the real leader's braking over the last step (its speed change, the same leader) as going on over the next. Never below −5 m/s²; before the actuation faults, which it allows for; off in an episode at α = 0 (the host alone); from the true state, never the observation (:mod:`udssc_bench.shields`) |
| cost | ``infos[a]["cost"]`` (Safety-Gymnasium's convention): the seconds of the env step in which the agent closed on its real leader with time to collision below ``reward_conflict_ttc_s`` = 1.5 s, + 10 on the step it collides; ``episode_metrics()`` adds ``conflict_agent_s``, ``agent_s`` and ``shield_interventions`` (agent-steps the shield lowered) |
| junctions | the nine intersections and the lane-drop junctions are all-way stops; roundabouts and merges are priority junctions (see ``networks/udssc/README.md``) |
| infos | as Circle/Cross (``reward_speed`` … ``reward_collision``, ``mean_speed_mps``, ``mean_v_std_mps``, ``delay_veh_s``: vehicle-seconds below 10 % of the limit, sampled once per second), plus ``throughput_veh_per_h``: junction passages (edge changes) of all vehicles per hour since the episode began, ``vehicles_in_city``, ``human_contacts``; open traffic adds ``trips_completed``, ``mean_travel_time_s`` (from the request at a gate to the exit; None before the first, NaN in the infos) and ``waiting_at_gates`` |

Open traffic (``traffic="open"``): the replica has no roads out of the city, so ten perimeter
edges (``city_traffic.GATES``) are its gates. ``n_vehicles_total`` humans start spread over the
city as in the closed city; more humans enter at the gates as seeded Poisson arrivals
(``inflow_veh_per_h`` over all gates); every vehicle drives a trip (shortest path to a random via
edge, then to a random exit gate) and leaves the simulation at its exit. The ``n_agents`` agents
also enter at gates: ``av_0`` when the episode starts, the others at seeded times in the first
half of the horizon, each once (ids are never reused; all are in ``possible_agents``). An agent
that reaches its exit is ``terminated`` with ``infos["left_city"] = True``; an agent that entered
during a step shows up in that step's dicts and in ``agents`` and drives plain IDM until its first
action. When no agent is in the city, a step runs on until one enters or the horizon comes, so
each episode covers the whole horizon and returns stay comparable. An agent whose gate stays
blocked until the horizon never enters (SUMO inserts a vehicle only where it fits).

Why this objective (measured on seeds 0–9, 4 agents, closed city; ``baselines/objective/``):
under v0's seed reward v_std grows with √N, so the dispersion term outweighs the mean speed and a
still city scores near 0 while a moving one scores −442: the four agents parking beat IDM on 4 of
10 seeds, and all 60 vehicles braking to a stop scored −22 against IDM's −514. The flow reward is
a mean over vehicles, 0 for a still city and increasing in every vehicle's speed. Speed alone does
not suffice: with SUMO's guard a car that floors it (α = 0.7, a₊ = +3) never crashes and ties IDM
on speed (mean speed 3.39 vs 3.37 m/s, speed-only return +0.5 %), while spending 1.2 % of its time
closing on its leader with a time to collision under 1.5 s, against IDM's 0.04 %; the conflict
term prices that. The degenerate-policy test (``tests/test_degenerate.py``) plays park, crawl,
floor it, random and every vehicle braking, and fails on the seed reward.

SUMO's own junction model occasionally lets two humans touch inside an all-way stop when a queue
backs up into the junction (1 of 10 IDM episodes on the evaluation seeds, seed 5): no policy
causes that, so in v1 it no longer ends the episode or sinks an entry; it is counted as
``human_contacts``.

Version history: v0 — first release (closed city; open traffic as an option), the seed's reward,
every collision ends the episode, noise-free humans. v1 — the flow reward (``reward="seed"``
restores v0's), only collisions involving an augmented vehicle end the episode, traffic metrics
in infos, the seed's human noise (σ = 0.2); with ``noise_std=0``, ``reward="seed"`` and
``collision_scope="any"`` v1 is v0 bit for bit. Observation types, ``state()`` and
``render()`` are options that leave the defaults as they were.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

import numpy as np

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.envs.base import AUGMENTED_TYPE, HUMAN_TYPE, TrafficEnv
from udssc_bench.envs.city_routes import (
    PLACEMENTS,
    ROUTE_KINDS,
    choose_places,
    loop_offsets,
    loop_route,
    n_on_loop,
    random_walk,
    spaced,
)
from udssc_bench.envs.city_traffic import GATES, agent_entry_steps, arrivals, trip
from udssc_bench.envs.trips import TripLog
from udssc_bench.sim.plain import PlainNetwork
from udssc_bench.sim.udssc_net import (
    CITY_LOOP,
    JUNCTION_CONTROLS,
    UDSSC_SPEED_LIMIT_MPS,
    udssc_net,
)

MIN_SPACING_M = 10.0
AGENT_ENTRY_LIMIT_STEPS = 600
"""how long the first agent may wait for room at its gate before reset gives up"""
TRAFFIC_MODES = ("closed", "open")


@dataclass(frozen=True)
class UDSSCConfig(EnvConfig):
    """UDSSC settings. ``n_humans`` follows from ``n_vehicles_total − n_agents``."""

    n_vehicles_total: int = field(default=60, metadata={"help": "vehicles in the city (N)"})
    n_agents: int = field(default=4, metadata={"help": "number of augmented (controlled) vehicles"})
    n_humans: int = field(
        default=-1, metadata={"help": "derived: n_vehicles_total − n_agents", "derived": True}
    )
    warmup_steps: int = field(default=100, metadata={"help": "IDM-only steps before the episode"})
    speed_limit_mps: float = field(
        default=UDSSC_SPEED_LIMIT_MPS, metadata={"help": "road speed limit [m/s]"}
    )
    idm_v0_mps: float = field(
        default=UDSSC_SPEED_LIMIT_MPS, metadata={"help": "IDM desired speed v0 [m/s]"}
    )
    reward_v_max_mps: float = field(
        default=UDSSC_SPEED_LIMIT_MPS, metadata={"help": "reward normaliser v_max [m/s]"}
    )
    noise_std: float = field(
        default=0.2,
        metadata={
            "help": "human acceleration noise σ, the seed's: added to the speeds SUMO's "
            "IDM computes, σ·√dt·N(0,1) per step; 0 off"
        },
    )
    human_driver: str = field(
        default="sumo",
        metadata={
            "help": "sumo: SUMO's own IDM drives the humans (the only one that follows "
            "the all-way stops)"
        },
    )
    sumo_guard: bool = field(
        default=True,
        metadata={"help": "SUMO's safe speed, right of way and stop signs cap augmented vehicles"},
    )
    traffic: str = field(
        default="closed",
        metadata={
            "help": "closed (fixed vehicles and agents) or open (gates: vehicles and "
            "agents enter and leave)"
        },
    )
    inflow_veh_per_h: float = field(
        default=600.0,
        metadata={"help": "open traffic: humans entering at the gates, all gates together [veh/h]"},
    )
    reward: str = field(
        default="flow",
        metadata={
            "help": "reward form: flow (the city's objective, default) or seed (the seed "
            "paper's; it rewards a still city); see udssc_bench.rewards"
        },
    )
    junctions: str = field(
        default="allway",
        metadata={
            "help": "control of the nine intersections and the lane drops: allway (stops), "
            "stop (main road first, stop signs on the minor approaches), priority (the same "
            "with yield), signals (fixed-time lights) or actuated (gap-actuated lights)"
        },
    )
    routes: str = field(
        default="random",
        metadata={
            "help": "closed city: random (a random walk each), loop (every vehicle on the "
            "fixed city loop through both roundabouts and a lane drop) or mix"
        },
    )
    loop_share: float = field(
        default=0.5, metadata={"help": "routes=mix: the share of vehicles on the loop (0 … 1)"}
    )
    agent_placement: str = field(
        default="random",
        metadata={
            "help": "random (any of the vehicles) or spaced (evenly along the loop; needs "
            "routes loop or mix)"
        },
    )
    collision_scope: str = field(
        default="augmented",
        metadata={
            "help": "collisions that end the episode: augmented (default: those involving "
            "an augmented vehicle; humans touching in SUMO's junction model are counted "
            "as human_contacts) or any"
        },
    )

    def __post_init__(self) -> None:
        if self.n_agents > self.n_vehicles_total:
            raise ConfigError(
                f"n_agents={self.n_agents} is more than the {self.n_vehicles_total} vehicles in "
                "the city: raise n_vehicles_total or control fewer vehicles"
            )
        derived = self.n_vehicles_total - self.n_agents
        if self.n_humans not in (-1, derived):
            raise ConfigError(
                f"n_humans={self.n_humans} contradicts n_vehicles_total − n_agents = {derived}; "
                "set n_vehicles_total instead"
            )
        if self.traffic not in TRAFFIC_MODES:
            raise ConfigError(f"traffic={self.traffic!r}: choose one of {', '.join(TRAFFIC_MODES)}")
        if self.inflow_veh_per_h < 0:
            raise ConfigError(f"inflow_veh_per_h={self.inflow_veh_per_h} must be ≥ 0")
        object.__setattr__(self, "n_humans", derived)
        self._check_layout()
        if self.human_driver != "sumo":
            raise ConfigError(
                "human_driver='python' gridlocks the city: humans driven by speed commands do not "
                "follow SUMO's all-way stops; the city's humans are SUMO's own IDM ('sumo')"
            )
        super().__post_init__()

    def _check_layout(self) -> None:
        for name, value, choices in (
            ("junctions", self.junctions, JUNCTION_CONTROLS),
            ("routes", self.routes, ROUTE_KINDS),
            ("agent_placement", self.agent_placement, PLACEMENTS),
        ):
            if value not in choices:
                raise ConfigError(f"{name}={value!r}: choose one of {', '.join(choices)}")
        if not 0.0 <= self.loop_share <= 1.0:
            raise ConfigError(f"loop_share={self.loop_share} is outside [0, 1]")
        if self.traffic == "open" and self.routes != "random":
            raise ConfigError("traffic='open' drives trips between gates: use routes='random'")
        if self.agent_placement == "spaced" and self.routes == "random":
            raise ConfigError(
                "agent_placement='spaced' spreads agents along the loop: use routes='loop' or 'mix'"
            )
        n_loop = n_on_loop(self.routes, self.loop_share, self.n_vehicles_total)
        if self.agent_placement == "spaced" and self.n_agents > n_loop:
            raise ConfigError(
                f"n_agents={self.n_agents} is more than the {n_loop} vehicles on the "
                "loop: raise loop_share or control fewer vehicles"
            )


@functools.lru_cache(maxsize=4)
def _graph(
    net_file: str,
) -> tuple[dict[str, tuple[str, ...]], list[tuple[str, int, float]], dict[str, float]]:
    """Successor edges of every normal edge, every lane as (edge, lane index, length [m]) and
    every edge's length [m]."""
    from udssc_bench.sim.net_file import read_net

    net = read_net(net_file, internal=False)
    succ = {e.getID(): tuple(sorted(o.getID() for o in e.getOutgoing())) for e in net.getEdges()}
    lanes = [
        (e.getID(), ln.getIndex(), ln.getLength()) for e in net.getEdges() for ln in e.getLanes()
    ]
    lengths = {e.getID(): e.getLength() for e in net.getEdges()}
    return succ, sorted(lanes), lengths


class UDSSCEnv(TrafficEnv):
    """The UDSSC scene; see the module's env card."""

    metadata: ClassVar[dict] = {"name": "udssc-v1", "render_modes": ["rgb_array"]}
    config_class = UDSSCConfig
    lane_change_mode = None  # keep SUMO's lane-change model for humans and augmented vehicles

    network_name = "udssc"

    @classmethod
    def network_sources(cls) -> PlainNetwork:
        from udssc_bench.sim.udssc_net import udssc_sources

        return udssc_sources(junctions=cls.config_class().junctions)

    def open_traffic(self) -> bool:
        return self.config.traffic == "open"

    def net_file(self) -> Path:
        return udssc_net(self.config.junctions)

    def place_vehicles(self, rng: np.random.Generator) -> list[str]:
        self._trip_rng = rng  # open traffic draws its trips and gates from it as vehicles come
        cfg = self.config
        succ, lanes, lengths = _graph(str(self.net_file()))
        slots = [
            (e, k, pos)
            for e, k, length in lanes
            for pos in np.arange(cfg.vehicle_length_m + 1.0, length - 1.0, MIN_SPACING_M)
        ]
        n = cfg.n_vehicles_total
        if n > len(slots):
            raise ConfigError(
                f"{n} vehicles do not fit: the city has {len(slots)} places at "
                f"{MIN_SPACING_M:.0f} m spacing; use fewer vehicles"
            )
        try:
            places, looping = choose_places(rng, slots, CITY_LOOP, n, cfg.routes, cfg.loop_share)
        except ValueError as err:
            raise ConfigError(f"{err}: use fewer vehicles or routes='random'") from None
        if self.open_traffic():  # agents come in through the gates
            return self._place_open(rng, places)
        if cfg.agent_placement == "spaced":
            offsets = loop_offsets(CITY_LOOP, lengths)
            loopers = [i for i in range(n) if looping[i]]
            arc = np.array([offsets[places[i][0]] + places[i][2] for i in loopers])
            agents = {loopers[j] for j in spaced(arc, cfg.n_agents)}
        else:
            agents = set(rng.choice(n, size=cfg.n_agents, replace=False).tolist())
        # route length: enough road for the whole episode at the limit (edges ≥ ~5 m)
        horizon_m = (
            cfg.speed_limit_mps * (cfg.horizon_steps + cfg.warmup_steps + 50) * cfg.step_length_s
        )
        ids, k_agent = [], 0
        for i, (edge, lane, pos) in enumerate(places):
            if looping[i]:
                route = loop_route(CITY_LOOP, edge, lengths, horizon_m)
            else:
                route = random_walk(rng, succ, edge, int(horizon_m / 5.0) + 2)
            if i in agents:
                vid, vtype = self.possible_agents[k_agent], AUGMENTED_TYPE
                k_agent += 1
            else:
                vid, vtype = f"human_{i}", HUMAN_TYPE
            self.sim.add_route(f"route_{vid}", route)
            self.sim.add_vehicle(vid, f"route_{vid}", vtype, float(pos), lane=lane)
            ids.append(vid)
        return ids

    # Open traffic: humans on trips, seeded arrivals at the gates, agents entering one by one.
    def _place_open(self, rng: np.random.Generator, places: list[tuple[str, int, float]]) -> list:
        cfg = self.config
        succ, _, lengths = _graph(str(self.net_file()))
        ids = []
        for i, (edge, lane, pos) in enumerate(places):
            vid = f"human_{i}"
            self.sim.add_route(f"route_{vid}", trip(rng, succ, lengths, edge))
            self.sim.add_vehicle(vid, f"route_{vid}", HUMAN_TYPE, float(pos), lane=lane)
            ids.append(vid)
        extra = AGENT_ENTRY_LIMIT_STEPS + 1
        n_steps = cfg.warmup_steps + extra + cfg.horizon_steps
        self._arrivals = arrivals(rng, n_steps, len(GATES), cfg.inflow_veh_per_h, cfg.step_length_s)
        self._agent_steps = agent_entry_steps(rng, cfg.n_agents, cfg.horizon_steps)
        self._queued_agents = 0
        self._episode_clock0: int | None = None
        self._n_inflow = 0
        self._log = TripLog()
        return ids

    def _enter(self, vid: str, vtype: str, gate: str) -> None:
        succ, _, lengths = _graph(str(self.net_file()))
        self.sim.add_route(f"route_{vid}", trip(self._trip_rng, succ, lengths, gate))
        self.sim.add_arrival(vid, f"route_{vid}", vtype)
        self._log.request(vid, self.view.clock)

    def _queue_agent(self) -> None:
        gate = GATES[int(self._trip_rng.integers(len(GATES)))]
        self._enter(self.possible_agents[self._queued_agents], AUGMENTED_TYPE, gate)
        self._queued_agents += 1

    def _before_sim_step(self) -> None:
        t = self.view.clock
        if t < len(self._arrivals):
            for g in np.flatnonzero(self._arrivals[t]).tolist():
                self._enter(f"in_{self._n_inflow}", HUMAN_TYPE, GATES[g])
                self._n_inflow += 1
        if self._episode_clock0 is not None:
            due = self._agent_steps[self._queued_agents :] <= t - self._episode_clock0
            for _ in range(int(due.sum())):  # entry steps ascend: the due ones come first
                self._queue_agent()

    def _after_warmup(self) -> None:
        if self.open_traffic():  # the first agent enters before the episode's first frame
            self._queue_agent()
            self._idle_until_an_agent(AGENT_ENTRY_LIMIT_STEPS, "its gate")
            self._episode_clock0 = self.view.clock
        ids = self.view.ids
        self._route_idx = dict(zip(ids, self.sim.route_indices(ids).tolist(), strict=True))
        self._passages = 0

    # Throughput: junction passages counted from route indices once per frame (a vehicle that
    # entered since the last frame started at index 0).
    def _once_per_frame(self) -> None:
        ids = self.view.ids
        now = self.sim.route_indices(ids).tolist()
        prev = self._route_idx
        self._passages += sum(n - prev.get(v, 0) for v, n in zip(ids, now, strict=True))
        self._route_idx = dict(zip(ids, now, strict=True))

    def _traffic_events(self, departed: tuple[str, ...], arrived: tuple[str, ...]) -> None:
        # trips count from the episode's start, from the request at the gate
        self._log.events(departed, arrived, self.view.clock, self._episode_clock0 is not None)

    def _n_waiting(self) -> int:
        return len(self._log.pending) if self.open_traffic() else 0

    def _extra_infos(self) -> dict[str, float]:
        hours = max(self.sim_steps, 1) * self.config.step_length_s / 3600.0
        n_in = len(self.view.ids)
        out = {"throughput_veh_per_h": self._passages / hours, "vehicles_in_city": n_in}
        if self.open_traffic():
            out["trips_completed"] = self._log.trips
            out["mean_travel_time_s"] = self._log.mean_travel_time_s(self.config.step_length_s)
            out["waiting_at_gates"] = len(self._log.pending)
        return out


@dataclass(frozen=True)
class UDSSCConfigV0(UDSSCConfig):
    """udssc-v0 (kept to reproduce protocol-v1 results): the seed's reward, every collision ends
    the episode."""

    reward: str = field(default="seed", metadata={"help": "reward form: seed (v0) or flow"})
    noise_std: float = field(
        default=0.0, metadata={"help": "human acceleration noise σ (v0: none, SUMO's IDM as is)"}
    )
    collision_scope: str = field(
        default="any", metadata={"help": "collisions that end the episode: any (v0) or augmented"}
    )


class UDSSCEnvV0(UDSSCEnv):
    """udssc-v0: the city with v0's defaults (see the version history in the env card)."""

    metadata: ClassVar[dict] = {"name": "udssc-v0", "render_modes": ["rgb_array"]}
    config_class = UDSSCConfigV0
