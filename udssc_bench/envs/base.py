"""The one ParallelEnv that implements ``reset``/``step``; scenes override the hooks of the scene
protocol (:mod:`udssc_bench.envs.scene`) and nothing else.

Per simulated step (``step_length_s``): read every speed and leader, compute the IDM acceleration
a₀ (+ noise) of every driver, blend a = (1 − α)·a₀ + α·a₊ for augmented vehicles, command the
resulting speeds, step SUMO, score the step with the config's reward form (:mod:`udssc_bench.rewards`,
named terms). One env step holds the agents' corrections a₊ for ``action_interval_s``; an
observation frame (of the config's observation type) is drawn every ``frame_interval_s``.

Closed scenes set the vehicle roster once per episode. With open traffic (``open_traffic()``)
SUMO inserts and removes vehicles as they come and go; after every SUMO step the roster
(:mod:`udssc_bench.envs.roster`) and every array that follows it are updated, agents join and
leave ``agents`` (see :meth:`TrafficEnv.step`), and :class:`~udssc_bench.envs.roster.Turnover`
keeps who came and went. Per-agent state lives in fixed slots (the index in
``possible_agents``), so ids are never reused.

The env owns and writes its inside; observations, the agent views, references and tools read it
through ``env.view`` (:mod:`udssc_bench.envs.view`), never through its private attributes.
"""

from __future__ import annotations

import functools
import operator
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.drivers import (
    Driver,
    IDMParams,
    acceleration_noise,
    clip,
    next_speed,
    noise_scale,
    yield_gap,
)
from udssc_bench.envs.actions import parse_actions
from udssc_bench.envs.agent_view import AgentViews
from udssc_bench.envs.meter import TrafficMeter
from udssc_bench.envs.roster import Roster, Turnover
from udssc_bench.envs.scene import SceneHooks
from udssc_bench.envs.view import EnvView
from udssc_bench.observations import make_observation
from udssc_bench.observations.base import FrameHistory
from udssc_bench.perturbations import Perturbation
from udssc_bench.perturbations.episode import draw_humans, episode_faults, sumo_parameters
from udssc_bench.perturbations.sensor import SensorFaults
from udssc_bench.rewards import FORMS, NO_TERMS, TERMS, StepTerms, conflicts_into
from udssc_bench.shields import (
    defensive_foes,
    moving_foe_holds,
    shield_for,
    waits_for_ego,
)
from udssc_bench.sim.connection import (
    SPEED_MODE_FREE,
    SPEED_MODE_SAFE,
    SumoSim,
    VehicleType,
    native_idm_types,
)

_NO_AGENTS, _NO_CORRECTIONS = np.zeros(0, dtype=np.int64), np.zeros(0)
HUMAN_TYPE = "human"
SUMO_DEFAULT_LC_MODE = 1621
"""SUMO's default lane-change mode (every change kind, safety respected)"""
AUGMENTED_TYPE = "augmented"


class TrafficEnv(SceneHooks, AgentViews, ParallelEnv):
    """Base of every udssc-bench env (see the env card of each scene module); a scene overrides
    the hooks of :mod:`udssc_bench.envs.scene` and nothing else."""

    metadata: ClassVar[dict[str, Any]] = {"name": "udssc_traffic", "render_modes": ["rgb_array"]}
    config_class: ClassVar[type[EnvConfig]] = EnvConfig

    # Construction -----------------------------------------------------------------------------
    def __init__(
        self, config: EnvConfig | None = None, render_mode: str | None = None, **kwargs: Any
    ) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ConfigError(f"render_mode={render_mode!r}: the envs render 'rgb_array' only")
        if config is None:
            config = self.config_class.from_kwargs(**kwargs)
        elif kwargs:
            config = config.replace(**kwargs)
        if not isinstance(config, self.config_class):
            raise ConfigError(f"{type(self).__name__} needs a {self.config_class.__name__}")
        self.config = cfg = config
        # SUMO drives the humans: its own IDM, or another of its car-following models
        self.native_humans = cfg.human_driver == "sumo" or cfg.human_model != "idm"
        self._perturbation = Perturbation.from_config(cfg)
        self._sensor: SensorFaults | None = None
        self.render_mode = render_mode
        self._renderer = None
        self.possible_agents = [f"av_{i}" for i in range(cfg.n_agents)]
        self.agents: list[str] = []
        self.sim_steps = 0  # SUMO steps of the running episode since its warm-up
        self.idm = IDMParams.from_config(cfg)
        self._form = FORMS[cfg.reward]
        self._shield = shield_for(cfg.shield)
        self.observation_type = make_observation(cfg)
        self._obs_space = self.observation_type.space()
        self._act_space = spaces.Box(
            np.float32(cfg.accel_min_mps2), np.float32(cfg.accel_max_mps2), (1,), np.float32
        )
        extra = (native_idm_types(cfg, HUMAN_TYPE),) if self.native_humans else ()
        self.sim = SumoSim(self.net_file(), cfg.step_length_s, extra, cfg.sumo_backend)
        self._raster = None  # a raster for tools when the agents observe something else
        self._seed_stream: np.random.Generator | None = None  # see reset
        self._types = (
            VehicleType(
                HUMAN_TYPE,
                cfg.vehicle_length_m,
                cfg.vehicle_width_m,
                cfg.idm_s0_m,
                cfg.speed_limit_mps,
                -cfg.accel_min_mps2,
                (200, 200, 200, 255),
            ),
            VehicleType(
                AUGMENTED_TYPE,
                cfg.vehicle_length_m,
                cfg.vehicle_width_m,
                cfg.idm_s0_m,
                cfg.speed_limit_mps,
                -cfg.accel_min_mps2,
                (255, 60, 60, 255),
            ),
        )

    @functools.cache  # noqa: B019 - PettingZoo wants the identical object
    def observation_space(self, agent: str) -> spaces.Box:
        return self._obs_space

    @functools.cache  # noqa: B019
    def action_space(self, agent: str) -> spaces.Box:
        return self._act_space

    @property
    def vehicle_ids(self) -> tuple[str, ...]:
        """Every vehicle of the running episode, in the env's fixed internal order."""
        return tuple(self._ids)

    @functools.cached_property
    def view(self) -> EnvView:
        """The read-only view of the running episode's inside (:mod:`udssc_bench.envs.view`):
        what observations, the agent views, references and tools read."""
        return EnvView(self)

    def follow(self, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Own speed, leader speed [m/s] and bumper-to-bumper gap [m] (inf: none) of the driven
        vehicles in roster ``rows``, now, each (A,) (asks SUMO for the leaders)."""
        v_all = self._speeds
        v_lead, gap = self._leaders(v_all)  # aligned with the driven vehicles
        if isinstance(self._drv, slice):
            at = np.asarray(rows, dtype=np.int64)
        else:
            where = {int(r): j for j, r in enumerate(self._agent_idx)}
            at = np.array([where[int(r)] for r in rows], dtype=np.int64)
        return v_all[np.asarray(rows, dtype=np.int64)], v_lead[at], gap[at]

    # Episode ----------------------------------------------------------------------------------
    def reset(
        self, seed: int | None = None, options: dict | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, dict]]:
        """Start an episode. ``options={"alpha": a}`` overrides α for this episode only, and
        ``options={"perturb": {field: level}}`` the perturbation levels
        (:mod:`udssc_bench.perturbations`; every field but ``human_model``).

        ``seed`` (an int) fixes the episode; without one, the episode's seed is the next draw of
        a stream seeded by the last seeded reset (as Gymnasium's envs do), or fresh entropy before
        any seeded reset, so a vector env seeded once plays the same episodes every time.
        """
        cfg = self.config
        self.alpha = cfg.alpha
        if options and "alpha" in options:  # evaluation tools run IDM (α = 0) in the same env
            self.alpha = float(options["alpha"])
            if not 0.0 <= self.alpha <= 1.0:
                raise ConfigError(f"options['alpha']={self.alpha} is outside [0, 1]")
        self._driver = self._driver_for(self.idm)
        self._junction_rule = self.has_junctions and not cfg.sumo_guard  # else SUMO's rule
        self._noise_block: np.ndarray | None = None  # see _draw_noise_block
        if seed is None:  # Gymnasium's rule: an unseeded reset continues the last seeded one
            stream = self._seed_stream
            seed = int(
                stream.integers(2**32)
                if stream is not None
                else np.random.SeedSequence().generate_state(1)[0]
            )
        else:
            self._seed_stream = np.random.default_rng(int(seed))
        self.seed_used = int(seed)
        self._rng = np.random.default_rng(seed)
        self._start_perturbations(options)
        self._last_follow = None
        self._merge_pairs: dict[str, dict[str, str]] = {}  # see _follow_merges
        self._lanes_held: set[str] = set()  # see _hold_lanes
        self.sim.start(seed)
        for vt in self._types:
            if not (self.native_humans and vt.id == HUMAN_TYPE):  # that one comes from a file
                self.sim.add_type(vt)
        self._dynamic = self.open_traffic()
        n_slots = len(self.possible_agents)
        self._a_plus = np.full(n_slots, np.nan)  # held correction per agent slot; nan: none yet
        self._a0_slot, self._a_slot = np.zeros(n_slots), np.zeros(n_slots)
        self._step_conflicts = np.zeros(n_slots, dtype=np.int64)  # SUMO steps, this env step
        self._lead_seen = np.full((n_slots, 3), np.nan)  # see _lead_braking
        self._lead_seen_at = np.full(n_slots, -2, dtype=np.int64)
        self._safety = dict.fromkeys(("conflict_steps", "agent_steps", "shield_steps"), 0)
        self._held: tuple | None = None  # see _hold
        self._last_acc: tuple | None = None
        self._history: FrameHistory | None = None
        self._turnover = Turnover(n_slots)  # who came and went (open traffic)
        self._contacts: set[tuple[str, str]] = set()  # human–human collisions (scope "augmented")
        self._terms = dict.fromkeys((*TERMS, "collision"), 0.0)
        self._clock = 0  # SUMO steps driven since the vehicles were inserted (warm-up included)
        ids = self.place_vehicles(self._rng)
        self._insert(len(ids))
        self._roster = Roster(self.possible_agents, ids)
        self._sync_arrays()
        if self.perturbation.human_spread:
            self._draw_humans()
        self._configure_driving()
        self._speeds = self.sim.speeds(self._ids)
        self._after_insert()
        self.teleports = 0
        for _ in range(cfg.warmup_steps):
            self._advance(False)
        self._after_warmup()
        self._once_per_frame()
        self._meter = TrafficMeter(
            cfg.frame_interval_s, cfg.delay_speed_fraction * cfg.speed_limit_mps
        )
        self.agents = list(self._roster.agents)
        self.sim_steps = 0
        self._turnover.new_step()
        ot = self.observation_type
        self._history = FrameHistory(n_slots, ot.frame_shape, ot.history, ot.dtype)
        self._history.fill_rows(self._agent_slots, self._first_frames())
        self._turnover.pending.clear()
        self._obs = self._observations()
        return dict(self._obs), self._infos(self.agents, [])

    def _start_perturbations(self, options: dict | None) -> None:
        """This episode's perturbation levels and the faults they switch on."""
        p = self._perturbation.with_episode((options or {}).get("perturb"))
        self.perturbation = p
        n_slots = len(self.possible_agents)
        f = episode_faults(p, self.config, self.observation_type, n_slots, self.seed_used)
        self._delay, self._actuator, self._sensor = f.delay, f.actuator, f.sensor
        self._sent = np.full(n_slots, np.nan)  # the corrections sent, before the delay

    def _draw_humans(self) -> None:
        """Heterogeneous humans: this episode's IDM parameters per vehicle (the agents' a₀
        keeps the nominal ones). Humans driven from here use them in the numpy IDM; humans on
        SUMO's car following get them as their own SUMO parameters (T, a, b, v₀); either way
        the safe-speed guard keeps each human's own s₀."""
        if self._dynamic:
            raise ConfigError(
                "human_spread needs a closed scene: with open traffic the vehicles come and go"
            )
        cfg, r = self.config, self._roster
        spread = self.perturbation.human_spread
        params, rows = draw_humans(self.idm, len(r.ids), r.agent_idx, spread, self.seed_used)
        self.human_params = params
        native = sumo_parameters(params, rows, cfg.speed_limit_mps) if self.native_humans else None
        self.sim.set_drivers([r.ids[i] for i in rows], params.s0_m[rows], native)
        if not self.native_humans:  # else the agents' a₀ stays the nominal IDM's
            self._driver = self._driver_for(params)

    def _driver_for(self, params: IDMParams) -> Driver:
        """The episode's driver of everyone driven from here, on ``params`` and this α."""
        cfg = self.config
        return Driver(
            params,
            self.alpha,
            cfg.accel_min_mps2,
            cfg.accel_max_mps2,
            cfg.step_length_s,
            cfg.speed_limit_mps,
        )

    def _sync_arrays(self) -> None:
        """Point the hot-path arrays at the roster: who is driven from here (``_drv``)."""
        r = self._roster
        self._ids, self._index = r.ids, r.index
        self._agent_idx, self._agent_slots = r.agent_idx, r.agent_slots
        if self.native_humans:  # SUMO drives the humans; Python drives the agents only
            self._drv = r.agent_idx
            self._agent_drv = np.arange(len(r.agent_idx))
            self._drv_ids = r.agents
            human = np.ones(len(r.ids), dtype=bool)
            human[r.agent_idx] = False
            self._human_idx = np.flatnonzero(human)
            self._human_ids = [r.ids[i] for i in self._human_idx]
        else:
            self._drv = slice(None)  # a view: every vehicle, no copy on the hot path
            self._agent_drv = r.agent_idx
            self._drv_ids = r.ids
        self._drv_all = not self.native_humans

    def _configure_driving(self, vids: list[str] | None = None) -> None:
        """SUMO speed (and lane-change) modes of vehicles (default: everyone in the roster)."""
        vids = self._ids if vids is None else vids
        slots = self._roster.slot
        if not self.native_humans:
            humans = [v for v in vids if v not in slots]
            self.sim.configure(humans, SPEED_MODE_SAFE, self.lane_change_mode)
        guard = SPEED_MODE_SAFE if self.config.sumo_guard else SPEED_MODE_FREE
        self.sim.configure([v for v in vids if v in slots], guard, self.lane_change_mode)

    def step(self, actions: dict[str, Any]) -> tuple[dict, dict, dict, dict, dict]:
        """Advance ``action_interval_s`` with each live agent's correction held.

        Open traffic: an agent that reaches its exit leaves (``terminated``, ``infos["left_city"]``);
        one that enters appears in this step's dicts and in ``agents``, and drives plain IDM until
        its first action. While no agent is in the city the simulation runs on (the step lasts
        longer) until one enters or the horizon comes, so every episode spans the horizon.
        """
        if not self.agents:
            raise RuntimeError("step() called on a finished episode: call reset() first")
        cfg = self.config
        start = self.agents
        sent = parse_actions(actions, start, cfg.accel_min_mps2, cfg.accel_max_mps2)
        slots = [self._roster.slot[a] for a in start]
        if self._delay is None:
            self._a_plus[slots] = sent
        else:  # the corrections that arrive now were sent act_delay_steps env steps ago
            self._sent[slots] = sent
            self._a_plus[:] = self._delay(self._sent)
        self._hold()
        self._draw_noise_block()
        self._step_conflicts[:] = 0
        turnover = self._turnover
        turnover.new_step()
        sums = NO_TERMS  # each reward term summed over the env step
        collisions, n = [], 0
        new_frame = False
        advance, per_frame = self._advance, cfg.sim_steps_per_frame
        while True:
            terms, collisions = advance(True)
            self.sim_steps += 1
            n += 1
            sums = [s + t for s, t in zip(sums, terms, strict=True)]
            if collisions:
                break
            if self.sim_steps % per_frame == 0:
                self._once_per_frame()
                self._meter.sample(self._speeds, self._n_waiting(), self.sim.fuel_rates(self._ids))
                self._record_frames()
                new_frame = True
            if self.sim_steps >= cfg.horizon_steps:
                break
            if n >= cfg.sim_steps_per_action and self._roster.agents:
                break
        self._noise_block = None
        if turnover.pending:  # entered since the last frame
            self._record_frames(only_new=True)
        if new_frame or turnover.entered or turnover.left:
            self._obs = self._observations()
        terminated = bool(collisions)
        truncated = not terminated and self.sim_steps >= cfg.horizon_steps
        keys = start + [a for a in turnover.entered if a not in start]
        left = set(turnover.left)
        obs = {a: self._obs[a] if a in self._obs else turnover.final_obs[a] for a in keys}
        penalty = cfg.collision_penalty if collisions else 0.0
        self._terms = {**dict(zip(TERMS, sums, strict=True)), "collision": penalty}
        infos = self._infos(keys, collisions)
        rewards = dict.fromkeys(keys, functools.reduce(operator.add, sums) + penalty)  # in order
        terms = {a: terminated or a in left for a in keys}
        truncs = {a: truncated and not terms[a] for a in keys}
        self.agents = [] if terminated or truncated else list(self._roster.agents)
        return obs, rewards, terms, truncs, infos

    def close(self) -> None:
        self.sim.close()
        self.agents = []

    def render(self) -> np.ndarray | None:
        """With ``render_mode="rgb_array"``: the scene from above, (H, W, 3) uint8, agents red
        (:mod:`udssc_bench.envs.scene_view`); else None."""
        if self.render_mode != "rgb_array" or not self.sim.running:
            return None
        from udssc_bench.envs.scene_view import SceneRenderer

        self._renderer = self._renderer or SceneRenderer(self.net_file())
        return self._renderer.render(self)

    @functools.cached_property
    def state_space(self) -> spaces.Box:
        """The global state's space (:mod:`udssc_bench.envs.scene_view`)."""
        from udssc_bench.envs.scene_view import state_space

        return state_space(self)

    def state(self) -> np.ndarray:
        """Every vehicle now: present, augmented, x, y [m], speed [m/s], heading [rad]."""
        from udssc_bench.envs.scene_view import state

        return state(self)

    # Internals --------------------------------------------------------------------------------
    def _insert(self, expected: int) -> None:
        for _ in range(20):  # SUMO inserts queued vehicles on the next step(s)
            self.sim.step()
            if len(self.sim.vehicle_ids()) == expected:
                return
        missing = expected - len(self.sim.vehicle_ids())
        raise ConfigError(
            f"SUMO could not place {missing} of {expected} vehicles: the scene is too dense. "
            "Use fewer vehicles, a longer road, or less jitter_m."
        )

    def _advance(self, acting: bool) -> tuple[StepTerms, list]:
        """One SUMO step; ``acting``: the agents blend in their held corrections (``_held``),
        else everyone drives IDM (warm-up: no reward). Returns the step's reward terms
        (:data:`udssc_bench.rewards.TERMS`) and the collisions that end the episode.

        The vehicles driven from here (``_drv``: every vehicle, or only the agents when SUMO
        drives the humans natively) get IDM + noise; the agents among them the α-blend.
        """
        cfg, sim = self.config, self.sim
        v_all = self._speeds
        v = v_all if self._drv_all else v_all[self._drv]
        v_lead, gap = self._leaders(v_all)
        self._last_follow = (v, v_lead, gap)  # real leaders: time to collision, conflicts
        idx = self._agent_drv
        # the slots of the agents at idx: with open traffic the roster update after the SUMO
        # step replaces self._agent_slots, whose agents then need not be those at idx
        idx_slots = self._agent_slots
        if self._junction_rule:
            v_lead, gap = v_lead.copy(), gap.copy()  # a₀ sees virtual stops, TTC does not
            self._apply_junction_rule(v_all, v_lead, gap)
        block = self._noise_block
        if block is None:
            noise, human_noise = self._draw_noise(v.size), None
        else:  # this step's row: the driven vehicles' noise, then the SUMO humans'
            row = block[self._noise_row]
            self._noise_row += 1
            noise, human_noise = row[: v.size], row[v.size :]
        agents, ap, acted = _NO_AGENTS, _NO_CORRECTIONS, None
        if acting and idx.size:
            ap, acted = self._held
            agents = idx if acted is None else idx[acted]  # newcomers drive plain IDM
        a0, acc, v_next = self._driver(v, v_lead, gap, noise, agents, ap)
        # before the actuation faults (it knows them); at α = 0 there is no correction to bound:
        # the vehicle is its host alone, the baseline a shielded policy is paired against
        if self._shield is not None and idx.size and self.alpha > 0:
            self._apply_shield(v, v_lead, gap, acc, v_next, acted, a0)
            if self._shield.yield_to_moving and self.lane_change_mode is None:
                self._hold_lanes()
        if self._actuator is not None and agents.size:  # what the agents execute
            slots = self._agent_slots if acted is None else self._agent_slots[acted]
            acc[agents] = self._actuator(acc[agents], slots)
            v_next[agents] = next_speed(
                v[agents], acc[agents], cfg.step_length_s, cfg.speed_limit_mps
            )
        self._last_acc = (a0, acc, idx, self._agent_slots)  # per-slot records: when needed
        sim.set_speeds(self._drv_ids, v_next)
        if self._dynamic:
            self._before_sim_step()
        sim.step()
        self._clock += 1
        if self._dynamic:
            self._update_roster()
        self._speeds = speeds = sim.speeds(self._ids)
        if self.native_humans and cfg.noise_std and self._human_idx.size:
            self._shake_humans(human_noise)
        self._after_step(speeds)
        self.teleports += sim.teleports()
        collisions = sim.colliding()
        if collisions and cfg.collision_scope == "augmented":
            collisions = self._agent_collisions(collisions)
        if not acting:
            return NO_TERMS, collisions
        form = self._form
        share = 0.0
        if idx.size:  # each agent's conflicts with its real leader: its cost, the flow term
            _, real_lead, real_gap = self._last_follow
            ttc, safety = cfg.reward_conflict_ttc_s, self._safety
            n = conflicts_into(v, real_lead, real_gap, ttc, idx, self._step_conflicts, idx_slots)
            safety["conflict_steps"] += n
            safety["agent_steps"] += idx.size
            share = n / idx.size
        terms = form.terms(
            speeds,
            cfg.reward_beta,
            cfg.reward_v_max_mps,
            self._n_waiting(),
            share,
            cfg.reward_conflict_weight,
        )
        return terms, collisions

    def _apply_shield(
        self,
        v: np.ndarray,
        v_lead: np.ndarray,
        gap: np.ndarray,
        acc: np.ndarray,
        v_next: np.ndarray,
        acted: np.ndarray | None,
        a0: np.ndarray,
    ) -> None:
        """Bound the augmented vehicles' commanded accelerations ``acc`` and next speeds
        ``v_next`` in place by the config's shield (:mod:`udssc_bench.shields`), from the host's
        perception: speeds ``v`` and the leaders as a₀ sees them (``v_lead``, ``gap``, junction
        stops included) and the real leaders (``_last_follow``), all aligned with ``_drv``. A
        junction stop binds inside the junction only while a foe the agent must yield to is still
        moving (:meth:`_clear_to_go`).

        The bound holds for the executed acceleration: an agent whose command goes through the
        actuation faults (``acted``: which agents did, None: all) gets the command that the lag
        turns into the bound. Behind ``"defensive"`` an agent near a junction where a foe that
        yields to it waits at the conflict accelerates no harder than its host (``a0``, aligned
        with ``_drv``)."""
        cfg, idx, act = self.config, self._agent_drv, self._actuator
        _, real_lead, real_gap = self._last_follow
        lag = act.lag_s if act is not None else 0.0
        host_lead, host_gap = v_lead[idx], gap[idx]
        stop = np.flatnonzero(host_gap < real_gap[idx])  # a junction stop ahead of the leader
        if stop.size:
            inside = self._clear_to_go(stop)
            host_lead[inside], host_gap[inside] = real_lead[idx][inside], real_gap[idx][inside]
        real_gap, stops, merge, waited = real_gap[idx], None, None, None
        if self._shield.yield_to_moving:
            # SUMO's leader search says "s0" for any gap under s0 across a lane's end
            ids = self._ids
            for k in np.flatnonzero(real_gap == cfg.idm_s0_m).tolist():
                g = self.sim.route_gap(
                    ids[self._agent_idx[k]], cfg.leader_lookahead_m, cfg.idm_s0_m
                )
                real_gap[k], host_gap[k] = g, min(host_gap[k], g)
            if self._junction_rule:
                stops = self._defensive_gap[idx]
                merge = (self._merge_gap[idx], self._merge_lead[idx])
                waited = self._waited_for[idx]
        braking = None
        if self._shield.lead_decel:
            braking = self._lead_braking(v[idx], real_lead[idx], real_gap)
        a_max = self._shield.limit(
            v[idx],
            host_lead,
            host_gap,
            real_lead[idx],
            real_gap,
            cfg.step_length_s,
            cfg.accel_min_mps2,
            cfg.reward_conflict_ttc_s,
            lag,
            cfg.idm_s0_m,
            stops,
            merge,
            braking,
        )
        if waited is not None and waited.any():  # as predictable as the host for that foe
            a_max[waited] = np.minimum(a_max[waited], a0[idx][waited])
        lo = cfg.accel_min_mps2
        want = acc[idx]
        executed = want
        through = None
        if act is not None:
            through = np.ones(idx.size, dtype=bool) if acted is None else acted
            slots = self._agent_slots[through]
            executed = want.copy()
            executed[through] = act.lagged(want[through], slots)
        lowered = executed > np.maximum(a_max, lo)
        if not lowered.any():
            return
        self._safety["shield_steps"] += int(np.count_nonzero(lowered))
        safe = np.maximum(a_max, lo)
        command = np.where(lowered, safe, want)
        if through is not None:
            inv = lowered & through
            if inv.any():
                k = np.flatnonzero(inv)
                command[k] = act.command_for(safe[k], self._agent_slots[k])
            command = np.maximum(command, lo)
        acc[idx] = command
        v_next[idx] = next_speed(v[idx], command, cfg.step_length_s, cfg.speed_limit_mps)

    def _lead_braking(self, v: np.ndarray, v_lead: np.ndarray, gap: np.ndarray) -> np.ndarray:
        """Each agent's real leader's acceleration over the last SUMO step where it braked, else
        0 [m/s²] (A,), from what the host perceives: the agents' speeds ``v``, their leaders'
        ``v_lead`` [m/s] and gaps ``gap`` [m] (A,, aligned with the agents), against this
        method's record of the step before. It counts only where the leader is the same: the
        gap moved as the two speeds say (within 0.5 m), not a leader that just cut in or came
        into the search, and the record is one step old."""
        slots, dt = self._agent_slots, self.config.step_length_s
        seen = self._lead_seen[slots]
        fresh = self._lead_seen_at[slots] == self._clock - 1
        with np.errstate(invalid="ignore"):
            expected = seen[:, 2] + (v_lead - v) * dt
            same = fresh & np.isfinite(gap) & (np.abs(gap - expected) < 0.5)
            out = np.where(same, np.minimum((v_lead - seen[:, 1]) / dt, 0.0), 0.0)
        self._lead_seen[slots] = np.stack([v, v_lead, gap], axis=1)
        self._lead_seen_at[slots] = self._clock
        return out

    def _clear_to_go(self, rows: np.ndarray) -> np.ndarray:
        """Of the agents at ``rows`` (indices into the agents, each held by a junction stop),
        those already inside the junction with no moving foe they must yield to: SUMO's humans
        wait for a vehicle in the junction, and one that waited for them as well would lock it.
        A foe still moving keeps the stop (proceeding would meet it in the conflict area): faster
        than the shield's ``inside_hold_mps`` (0.5 m/s; behind ``"defensive"`` 0.05 m/s,
        creeping included)."""
        ids, index, v = self._ids, self._index, self._speeds
        moves = self._shield.inside_hold_mps
        out = []
        for k in rows.tolist():
            vid = ids[self._agent_idx[k]]
            if not self.sim.road_ids([vid])[0].startswith(":"):
                continue
            foes = self.sim.junction_foes(vid, min(self.config.leader_lookahead_m, 50.0))
            moving = any(
                f[7] and f[4] > 0.0 and f[0] in index and v[index[f[0]]] > moves for f in foes
            )
            if not moving:
                out.append(k)
        return np.array(out, dtype=np.int64)

    def _idle_step(self) -> None:
        """One SUMO step with everyone on IDM and no reward (the warm-up's step): for a scene
        that waits for something in ``_after_warmup``."""
        self._advance(False)

    def _idle_until_an_agent(self, limit_steps: int, where: str) -> None:
        """Idle steps (:meth:`_idle_step`) until an agent is in the simulation: for an open
        scene whose first agent was just queued. A RuntimeError names ``where`` it waited when
        none came within ``limit_steps``."""
        for _ in range(limit_steps):
            if self.view.agents:
                return
            self._idle_step()
        raise RuntimeError(
            f"{self.possible_agents[0]} found no room at {where} within {limit_steps} steps "
            f"(seed {self.seed_used}): the scene is jammed; lower its inflows or vehicles"
        )

    def _draw_noise(self, n: int) -> np.ndarray:
        """Acceleration noise of ``n`` vehicles for one step [m/s²], (n,)."""
        cfg = self.config
        return acceleration_noise(self._rng, n, cfg.noise_std, cfg.step_length_s)

    def _draw_noise_block(self) -> None:
        """Closed scenes: the noise of every step of the coming env step in one draw.

        The rows hold, step after step, what :meth:`_draw_noise` and :meth:`_shake_humans` would
        draw one by one (numpy's generator fills an array in the same order as successive
        draws, so the episode is the same bit for bit). An env step of a closed scene runs its
        full number of steps unless the episode ends (then the rest of the block is never used);
        open traffic changes the numbers of vehicles mid-step and draws step by step.
        """
        cfg = self.config
        if self._dynamic or not cfg.noise_std:
            return
        n = len(self._drv_ids) + (self._human_idx.size if self.native_humans else 0)
        steps = min(cfg.sim_steps_per_action, cfg.horizon_steps - self.sim_steps)
        z = self._rng.standard_normal((steps, n))
        z *= noise_scale(cfg.noise_std, cfg.step_length_s)
        self._noise_block, self._noise_row = z, 0

    def _shake_humans(self, dv: np.ndarray | None = None) -> None:
        """SUMO-side humans: the seed's acceleration noise σ·√dt·N(0, 1) (``dv``, else drawn
        now), integrated over the step just taken and added to the speeds SUMO computed (SUMO's
        IDM has none)."""
        cfg, idx = self.config, self._human_idx
        if dv is None:
            dv = self._draw_noise(idx.size)
        v = clip(self._speeds[idx] + dv * cfg.step_length_s, 0.0, cfg.speed_limit_mps)
        self._speeds[idx] = v
        self.sim.set_previous_speeds(self._human_ids, v)

    def _agent_collisions(self, collisions: list[tuple[str, str, str]]) -> list:
        """The collisions that involve an augmented vehicle; the others (humans touching inside
        SUMO's junction model) are counted once per pair in ``human_contacts`` and go on."""
        slot = self._roster.slot
        mine = [c for c in collisions if c[0] in slot or c[1] in slot]
        self._contacts.update((c[0], c[1]) for c in collisions if c not in mine)
        return mine

    def _hold(self) -> None:
        """The corrections the agents in the simulation hold now (aligned with the roster), and
        which of them have acted yet (None: all)."""
        ap = self._a_plus[self._agent_slots]
        acted = ~np.isnan(ap)
        self._held = (ap, None) if acted.all() else (ap[acted], acted)

    def _flush_accelerations(self) -> None:
        """Write the last step's a₀ and a of the agents into their slots (for infos)."""
        if self._last_acc is None:
            return
        a0, acc, idx, slots = self._last_acc
        cfg = self.config
        self._a0_slot[slots] = clip(a0[idx], cfg.accel_min_mps2, cfg.accel_max_mps2)
        self._a_slot[slots] = acc[idx]
        self._last_acc = None

    def _update_roster(self) -> None:
        """Open traffic: apply SUMO's insertions and removals of the last step."""
        departed, arrived = self.sim.departed_ids(), self.sim.arrived_ids()
        if not departed and not arrived:
            return
        self._traffic_events(departed, arrived)
        self._flush_accelerations()
        r, turnover = self._roster, self._turnover
        for a in arrived:
            if a in r.slot and a in r.index:  # an agent leaves: keep what it saw last
                k = r.slot[a]
                if self._history is not None and k not in turnover.pending:
                    seen = self._history.observation(k)
                else:
                    seen = np.zeros(self._obs_space.shape, self._obs_space.dtype)
                turnover.leaving(a, k, float(self._speeds[r.index[a]]), seen)
        entered, left = r.update(departed, arrived)
        self._sync_arrays()
        if self._held is not None:
            self._hold()
        new = [v for v in departed if v in r.index]
        if new:
            self._configure_driving(new)
        turnover.moved(entered, left, r.slot)

    # Defaults of the scene protocol that need the env's inside ----------------------------
    def episode_metrics(self) -> dict[str, float]:
        """Traffic figures since the episode began: mean speed, the seed's v_std, delay, human
        contacts, plus the scene's own (:meth:`_extra_infos`)."""
        dt, safety = self.config.step_length_s, self._safety
        return {
            **self._meter.summary(),
            "conflict_agent_s": safety["conflict_steps"] * dt,
            "agent_s": safety["agent_steps"] * dt,
            "shield_interventions": safety["shield_steps"],
            "human_contacts": len(self._contacts),
            "teleports": self.teleports,
            **self._extra_infos(),
        }

    def _leaders(self, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Leader speed [m/s] and bumper-to-bumper gap [m] (inf: none) of every driven vehicle,
        aligned with ``_drv``; ``v`` holds every vehicle's speed (N,).

        Default: SUMO's leader search along each route. Scenes with a fixed order override it.
        """
        cfg = self.config
        lead, gap = self.sim.leaders(
            self._drv_ids, self._index, cfg.leader_lookahead_m, cfg.idm_s0_m
        )
        return np.where(lead >= 0, v[lead], 0.0), gap

    def _must_yield(self, foe: tuple) -> bool:
        """Whether the ego yields to a SUMO junction foe: its link's lower priority; at a zipper
        merge (both must respond, ``zipper_junctions``) the one nearer the merge goes first, as
        SUMO's zipper humans take turns (by arrival time instead, an ego stopped at the line
        yields to every moving foe of a queue beside it, for ever: measured)."""
        if not (self.zipper_junctions and foe[7] and foe[8]):
            return bool(foe[7])
        return foe[2] < foe[1]

    def _apply_junction_rule(self, v: np.ndarray, v_lead: np.ndarray, gap: np.ndarray) -> None:
        """Augmented drivers' a₀ yields at junctions like a human would (humans get SUMO's rule).

        ``v`` holds every vehicle's speed; ``gap``/``v_lead`` (aligned with ``_drv``) change in
        place where a virtual stop before a conflict is nearer than the leader. Behind a shield
        that yields to moving foes (``"defensive"``), the stops it keeps go to ``_defensive_gap``
        (each agent's nearest, whether or not it is nearer than the leader).
        """
        dist = min(self.config.leader_lookahead_m, 50.0)
        defensive = None
        if self._shield is not None and self._shield.yield_to_moving:
            defensive = self._defensive_gap = np.full(gap.shape, np.inf)
            waited = self._waited_for = np.zeros(gap.shape, dtype=bool)
            length = self.config.vehicle_length_m
        for k, i in zip(self._agent_drv.tolist(), self._agent_idx.tolist(), strict=True):
            fetched = None  # the same query as below, where the stopping reach is dist
            if defensive is not None and self.zipper_junctions:
                fetched = self._note_merges(i, float(v[i]), dist)
            if not self._may_meet_foes(i, dist):
                continue
            raw = self.sim.junction_foes(self._ids[i], dist) if fetched is None else fetched
            if not raw:
                continue
            index = self._index
            # JunctionFoe fields in order, as a plain tuple (yield_gap unpacks either)
            foes = [
                (f[1], f[3], f[2], f[4], self._must_yield(f), float(v[index[f[0]]]))
                for f in raw
                if f[0] in index
            ]
            g = yield_gap(foes, float(v[i]))
            if g < gap[k]:
                gap[k], v_lead[k] = g, 0.0
            if defensive is not None:  # the shield also yields to a foe already under way
                zippers = self._zippers(raw, index)
                waited[k] = waits_for_ego(foes, zippers, length)
                going = defensive_foes(foes, zippers, length)
                inside = self.sim.road_ids([self._ids[i]])[0].startswith(":")
                if moving_foe_holds(going, self._shield.inside_hold_mps) or not inside:
                    # inside the junction only a moving foe holds it (see _clear_to_go)
                    defensive[k] = yield_gap(going, float(v[i]))
        if defensive is not None:
            self._follow_merges(v, gap.shape)

    def _hold_lanes(self) -> None:
        """Behind ``"defensive"``, where SUMO changes lanes: no agent changes lanes of its own
        inside a junction (lane-change mode 0 there, SUMO's default 1621 again once out). On
        the bottleneck SUMO moved an agent standing in a zipper sideways onto the next
        internal lane, into the path of a human on a converging one that its safety check
        did not look at, and the human drove into it."""
        ids = [self._ids[i] for i in self._agent_idx.tolist()]
        inside = {v for v, road in zip(ids, self.sim.road_ids(ids), strict=True) if road[:1] == ":"}
        held, live = self._lanes_held, set(ids)
        self.sim.set_lane_change_modes(sorted(inside - held), 0)
        self.sim.set_lane_change_modes(sorted((held - inside) & live), SUMO_DEFAULT_LC_MODE)
        self._lanes_held = inside

    def _note_merges(self, i: int, speed: float, dist_m: float) -> list[tuple] | None:
        """Remember the zipper foes of the agent at roster row ``i`` (speed [m/s]) for
        :meth:`_follow_merges`, from SUMO's junction foes within its stopping reach (at least
        ``dist_m``, the junction rule's): the distance it needs to stop from ``speed`` at the
        shield's braking after a SUMO step and the actuation lag, plus s₀ and a vehicle
        length. Within the rule's 50 m alone, an agent at 20 m/s met a merge leader braking to a
        stop 19.7 m ahead, with 50 m needed to stop (the bottleneck's twin, stop-and-go).

        Returns SUMO's foes as queried where the reach is ``dist_m`` (the junction rule's own
        query then), else None."""
        cfg = self.config
        brake = self._shield.b_ego_frac * -cfg.accel_min_mps2
        lag = self._actuator.lag_s if self._actuator is not None else 0.0
        reach = speed * speed / (2.0 * brake) + speed * (cfg.step_length_s + lag)
        reach = max(dist_m, reach + cfg.idm_s0_m + cfg.vehicle_length_m)
        if not self._may_meet_foes(i, reach):
            return None
        fetched = self.sim.junction_foes(self._ids[i], reach)
        raw = [f for f in fetched if f[0] in self._index]
        pairs = self._merge_pairs.setdefault(self._ids[i], {})
        for r, zipper in zip(raw, self._zippers(raw, self._index), strict=True):
            if zipper and r[5].startswith(":"):  # the ego's lane into the merge
                pairs[r[0]] = self.sim.exit_edge(r[5])
        return fetched if reach == dist_m else None

    def _follow_merges(self, v: np.ndarray, shape: tuple[int, ...]) -> None:
        """Behind ``"defensive"``: each agent's leader through the zipper merges it is about to
        share, into ``_merge_gap``/``_merge_lead`` (aligned with ``_drv``; inf gap: none).

        A pair (ego, zipper foe) is remembered from the step SUMO first lists the foe until the
        ego is on the edge beyond the merge: SUMO drops the foe from the junction foes once it
        clears its conflict area, a few metres past the merge point, while the two are still
        on converging lanes, and its leader search from the ego's junction lane understates
        the gap to a foe just onto the shared edge (1 m where it was 0.3 m, and the two touched
        at an angle). The foe leads while its front is nearer the start of the shared edge, by
        the gap between their driving distances to it less a vehicle length (negative: side by
        side, the ego behind)."""
        gap = self._merge_gap = np.full(shape, np.inf)
        lead = self._merge_lead = np.zeros(shape)
        index, length, sim = self._index, self.config.vehicle_length_m, self.sim
        agents = {self._ids[i]: k for k, i in zip(self._agent_drv.tolist(),
                                                  self._agent_idx.tolist(), strict=True)}  # fmt: skip
        for ego in list(self._merge_pairs):
            pairs = self._merge_pairs[ego]
            k = agents.get(ego)
            for foe, edge in list(pairs.items()):
                d_ego = sim.distance_to_edge(ego, edge) if k is not None else np.nan
                d_foe = sim.distance_to_edge(foe, edge) if foe in index else np.nan
                if not d_ego > 0.0 or np.isnan(d_foe):  # the ego is through (or gone)
                    del pairs[foe]
                elif d_foe < d_ego and d_ego - d_foe - length < gap[k]:
                    gap[k], lead[k] = d_ego - d_foe - length, v[index[foe]]
            if not pairs:
                del self._merge_pairs[ego]

    def _zippers(self, raw: list[tuple], index: dict) -> list[bool]:
        """For each raw junction foe in ``index`` (the order :meth:`_apply_junction_rule` keeps),
        whether it meets the ego at a zipper merge, where both take turns (:meth:`_must_yield`)
        and yielding to every moving foe would starve an ego stopped at the line."""
        return [bool(self.zipper_junctions and f[7] and f[8]) for f in raw if f[0] in index]
