"""The one ParallelEnv that implements ``reset``/``step``; scenes override a few small hooks.

Per simulated step (``step_length_s``): read every speed and leader, compute the IDM acceleration
a₀ (+ noise) of every driver, blend a = (1 − α)·a₀ + α·a₊ for augmented vehicles, command the
resulting speeds, step SUMO, score the step with the seed's reward. One env step holds the agents'
corrections a₊ for ``action_interval_s``; a raster frame is drawn every ``frame_interval_s``.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.drivers import (
    IDMParams,
    JunctionFoe,
    acceleration_noise,
    blend,
    clip,
    idm_acceleration,
    next_speed,
    yield_gap,
)
from udssc_bench.raster import EgoRasterizer, FrameHistory, RoadMap, footprints
from udssc_bench.rewards import speed_stats, step_reward
from udssc_bench.sim.connection import (
    SPEED_MODE_FREE,
    SPEED_MODE_SAFE,
    SumoSim,
    VehicleType,
    native_idm_types,
)

HUMAN_TYPE = "human"
AUGMENTED_TYPE = "augmented"


class ActionError(ValueError):
    """An action is missing, of the wrong shape, or not a finite number."""


class TrafficEnv(ParallelEnv):
    """Base of every udssc-bench env (see the env card of each scene module)."""

    metadata: ClassVar[dict[str, Any]] = {"name": "udssc_traffic", "render_modes": []}
    config_class: ClassVar[type[EnvConfig]] = EnvConfig
    lane_change_mode: ClassVar[int | None] = 0  # single-lane scenes: no lane changes at all
    has_junctions: ClassVar[bool] = True  # False skips the junction-foe query (a plain ring)
    native_humans: ClassVar[bool] = False  # True: SUMO's own IDM drives the humans (no noise)

    # Scene hooks ------------------------------------------------------------------------------
    def net_file(self) -> Path:
        """The .net.xml this scene runs on."""
        raise NotImplementedError

    def place_vehicles(self, rng: np.random.Generator) -> list[str]:
        """Add routes and vehicles to the fresh simulation; return vehicle ids in a fixed order.

        Augmented vehicles must use the ids in ``self.possible_agents`` and ``AUGMENTED_TYPE``.
        """
        raise NotImplementedError

    # Construction -----------------------------------------------------------------------------
    def __init__(self, config: EnvConfig | None = None, **kwargs: Any) -> None:
        if config is None:
            config = self.config_class.from_kwargs(**kwargs)
        elif kwargs:
            config = config.replace(**kwargs)
        if not isinstance(config, self.config_class):
            raise ConfigError(f"{type(self).__name__} needs a {self.config_class.__name__}")
        self.config = cfg = config
        self.render_mode = None
        self.possible_agents = [f"av_{i}" for i in range(cfg.n_agents)]
        self.agents: list[str] = []
        self.idm = IDMParams.from_config(cfg)
        size = cfg.obs_size_px
        self._obs_space = spaces.Box(0, 255, (size, size, cfg.obs_frames), np.uint8)
        self._act_space = spaces.Box(
            np.float32(cfg.accel_min_mps2), np.float32(cfg.accel_max_mps2), (1,), np.float32
        )
        extra = (native_idm_types(cfg, HUMAN_TYPE),) if self.native_humans else ()
        self.sim = SumoSim(self.net_file(), cfg.step_length_s, extra)
        self._raster: EgoRasterizer | None = None  # built lazily: the map needs the net only
        self._types = (
            VehicleType(HUMAN_TYPE, cfg.vehicle_length_m, cfg.vehicle_width_m, cfg.idm_s0_m,
                        cfg.speed_limit_mps, -cfg.accel_min_mps2, (200, 200, 200, 255)),
            VehicleType(AUGMENTED_TYPE, cfg.vehicle_length_m, cfg.vehicle_width_m, cfg.idm_s0_m,
                        cfg.speed_limit_mps, -cfg.accel_min_mps2, (255, 60, 60, 255)),
        )  # fmt: skip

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

    def vehicle_states(self) -> tuple[list[str], np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Every vehicle now: ids, is-augmented flags (N,), body centres (N, 2) [m], footprint
        corners (N, 4, 2) [m] and headings (N,) [rad, clockwise from north]."""
        pos, heading = self.sim.poses(self._ids)
        cfg = self.config
        centres, corners = footprints(pos, heading, cfg.vehicle_length_m, cfg.vehicle_width_m)
        agents = set(self.possible_agents)
        aug = np.array([v in agents for v in self._ids], dtype=bool)
        return list(self._ids), aug, centres, corners, heading

    @property
    def rasterizer(self) -> EgoRasterizer:
        """The scene's ego rasterizer (the road map is drawn on first use)."""
        if self._raster is None:
            cfg = self.config
            road = RoadMap.from_net(self.net_file(), cfg.obs_px_per_m, cfg.obs_radius_m + 5.0)
            self._raster = EgoRasterizer(
                road, cfg.obs_radius_m, cfg.vehicle_length_m, cfg.vehicle_width_m
            )
        return self._raster

    # Episode ----------------------------------------------------------------------------------
    def reset(
        self, seed: int | None = None, options: dict | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, dict]]:
        """Start an episode. ``options={"alpha": a}`` overrides α for this episode only."""
        cfg = self.config
        self.alpha = cfg.alpha
        if options and "alpha" in options:  # evaluation tools run IDM (α = 0) in the same env
            self.alpha = float(options["alpha"])
            if not 0.0 <= self.alpha <= 1.0:
                raise ConfigError(f"options['alpha']={self.alpha} is outside [0, 1]")
        if seed is None:
            seed = int(np.random.SeedSequence().generate_state(1)[0])
        self.seed_used = int(seed)
        self._rng = np.random.default_rng(seed)
        self._last_follow = None
        self.sim.start(seed)
        for vt in self._types:
            if not (self.native_humans and vt.id == HUMAN_TYPE):  # that one comes from a file
                self.sim.add_type(vt)
        self._ids = self.place_vehicles(self._rng)
        self._index = {vid: i for i, vid in enumerate(self._ids)}
        self._agent_idx = np.array([self._index[a] for a in self.possible_agents], dtype=np.int64)
        self._insert(len(self._ids))
        self._configure_driving()
        self._speeds = self.sim.speeds(self._ids)
        self._after_insert()
        self.teleports = 0
        for _ in range(cfg.warmup_steps):
            self._advance(None)
        self._after_warmup()
        self.agents = list(self.possible_agents)
        self.sim_steps = 0
        self._history = FrameHistory(len(self.agents), cfg.obs_frames, cfg.obs_size_px)
        self._history.fill(self._draw_frames())
        self._obs = self._observations()
        zero = np.zeros(len(self.agents))
        return dict(self._obs), self._infos(zero, zero, zero, [])

    def _configure_driving(self) -> None:
        """Who is driven from here (``_drv``) and the SUMO speed modes of everyone."""
        if self.native_humans:  # SUMO drives the humans; Python drives the agents only
            self._drv = self._agent_idx
            self._agent_drv = np.arange(len(self._agent_idx))
            self._drv_ids = [self._ids[i] for i in self._agent_idx]
        else:
            self._drv = slice(None)  # a view: every vehicle, no copy on the hot path
            self._agent_drv = self._agent_idx
            self._drv_ids = self._ids
            agents = set(self.possible_agents)
            humans = [v for v in self._ids if v not in agents]
            self.sim.configure(humans, SPEED_MODE_SAFE, self.lane_change_mode)
        guard = SPEED_MODE_SAFE if self.config.sumo_guard else SPEED_MODE_FREE
        self.sim.configure(self.possible_agents, guard, self.lane_change_mode)

    def step(self, actions: dict[str, Any]) -> tuple[dict, dict, dict, dict, dict]:
        if not self.agents:
            raise RuntimeError("step() called on a finished episode: call reset() first")
        cfg = self.config
        a_plus = self._parse_actions(actions)
        reward, collisions = 0.0, []
        new_frame = False
        for _ in range(cfg.sim_steps_per_action):
            r, collisions, a0, a = self._advance(a_plus)
            self.sim_steps += 1
            reward += r
            if collisions:
                reward += cfg.collision_penalty
                break
            if self.sim_steps % cfg.sim_steps_per_frame == 0:
                self._history.push(self._draw_frames())
                new_frame = True
            if self.sim_steps >= cfg.horizon_steps:
                break
        if new_frame:
            self._obs = self._observations()
        terminated = bool(collisions)
        truncated = not terminated and self.sim_steps >= cfg.horizon_steps
        agents = self.agents
        infos = self._infos(a0, a_plus, a, collisions)
        rewards = dict.fromkeys(agents, reward)
        terms = dict.fromkeys(agents, terminated)
        truncs = dict.fromkeys(agents, truncated)
        obs = dict(self._obs)  # a fresh dict: wrappers may edit it; arrays change only per frame
        if terminated or truncated:
            self.agents = []
        return obs, rewards, terms, truncs, infos

    def close(self) -> None:
        self.sim.close()
        self.agents = []

    def render(self) -> None:
        """No window rendering in this release; observations are the agents' own view."""
        return None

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

    def _advance(self, a_plus: np.ndarray | None) -> tuple[float, list, np.ndarray, np.ndarray]:
        """One SUMO step. ``a_plus`` (A,) holds the agents' corrections; None: all drive IDM.

        The vehicles driven from here (``_drv``: every vehicle, or only the agents when SUMO
        drives the humans natively) get IDM + noise; the agents among them the α-blend.
        """
        cfg = self.config
        v_all = self._speeds
        v = v_all[self._drv]
        v_lead, gap = self._leaders(v_all)
        self._last_follow = (v, v_lead, gap)  # for the time-to-collision figure of the infos
        idx = self._agent_drv
        if self.has_junctions and not cfg.sumo_guard:  # with the guard, SUMO's rule applies
            self._apply_junction_rule(v_all, v_lead, gap)
        a0 = idm_acceleration(v, v_lead, gap, self.idm)
        a0 += acceleration_noise(self._rng, v.size, cfg.noise_std, cfg.step_length_s)
        acc = clip(a0, cfg.accel_min_mps2, cfg.accel_max_mps2)
        if a_plus is not None:
            acc[idx] = blend(a0[idx], a_plus, self.alpha, cfg.accel_min_mps2, cfg.accel_max_mps2)
        v_next = next_speed(v, acc, cfg.step_length_s, cfg.speed_limit_mps)
        self.sim.set_speeds(self._drv_ids, v_next)
        self.sim.step()
        self._speeds = self.sim.speeds(self._ids)
        self._after_step(self._speeds)
        self.teleports += self.sim.teleports()
        r = step_reward(self._speeds, cfg.reward_beta, cfg.reward_v_max_mps)
        a0_agents = clip(a0[idx], cfg.accel_min_mps2, cfg.accel_max_mps2)
        return r, self.sim.colliding(), a0_agents, acc[idx]

    # Hooks for scenes -------------------------------------------------------------------------
    def _after_insert(self) -> None:
        """Run once all vehicles are in the simulation, before the warm-up."""

    def _after_warmup(self) -> None:
        """Run once the warm-up is over, right before the episode's first frame."""

    def _extra_infos(self) -> dict[str, Any]:
        """Scene-specific entries added to every agent's infos."""
        return {}

    def _after_step(self, speeds: np.ndarray) -> None:
        """Run after each SUMO step with the new speeds [m/s] (N,)."""

    def _after_frame_read(self) -> None:
        """Run whenever a raster frame reads the poses (once per ``frame_interval_s``)."""

    def _leaders(self, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Leader speed [m/s] and bumper-to-bumper gap [m] (inf: none) of every driven vehicle,
        aligned with ``_drv``; ``v`` holds every vehicle's speed (N,).

        Default: SUMO's leader search along each route. Scenes with a fixed order override it.
        """
        cfg = self.config
        lead, gap = self.sim.leaders(self._drv_ids, self._index, cfg.leader_lookahead_m,
                                     cfg.idm_s0_m)  # fmt: skip
        return np.where(lead >= 0, v[lead], 0.0), gap

    def _apply_junction_rule(self, v: np.ndarray, v_lead: np.ndarray, gap: np.ndarray) -> None:
        """Augmented drivers' a₀ yields at junctions like a human would (humans get SUMO's rule).

        ``v`` holds every vehicle's speed; ``gap``/``v_lead`` (aligned with ``_drv``) change in
        place where a virtual stop before a conflict is nearer than the leader.
        """
        look = self.config.leader_lookahead_m
        for k, i in zip(self._agent_drv, self._agent_idx, strict=True):
            raw = self.sim.junction_foes(self._ids[i], min(look, 50.0))
            if not raw:
                continue
            foes = [
                JunctionFoe(f[1], f[3], f[2], f[4], bool(f[7]), float(v[self._index[f[0]]]))
                for f in raw
                if f[0] in self._index
            ]
            g = yield_gap(foes, float(v[i]))
            if g < gap[k]:
                gap[k], v_lead[k] = g, 0.0

    def _draw_frames(self) -> np.ndarray:
        """One raster per agent, (A, S, S) uint8."""
        pos, heading = self.sim.poses(self._ids)
        self._after_frame_read()
        centres, corners = footprints(
            pos, heading, self.config.vehicle_length_m, self.config.vehicle_width_m
        )
        ras = self.rasterizer
        out = np.empty((len(self._agent_idx), ras.size, ras.size), dtype=np.uint8)
        for k, i in enumerate(self._agent_idx):
            ras.render_into(out[k], int(i), centres, corners, heading)
        return out

    def _observations(self) -> dict[str, np.ndarray]:
        return {a: self._history.observation(k) for k, a in enumerate(self.possible_agents)}

    def _parse_actions(self, actions: dict[str, Any]) -> np.ndarray:
        cfg = self.config
        out = np.empty(len(self.possible_agents))
        for k, agent in enumerate(self.possible_agents):
            if agent not in actions:
                raise ActionError(f"no action for live agent {agent!r}; give one for each of "
                                  f"{self.agents}")  # fmt: skip
            arr = np.asarray(actions[agent], dtype=float).reshape(-1)
            if arr.size != 1:
                raise ActionError(f"action of {agent!r} has {arr.size} values; expected one "
                                  "acceleration correction a₊ [m/s²] (shape (1,))")  # fmt: skip
            if not math.isfinite(arr[0]):
                raise ActionError(f"action of {agent!r} is {arr[0]}: a₊ must be a finite "
                                  "acceleration in m/s² (check the policy for NaN/inf)")  # fmt: skip
            out[k] = arr[0]
        return np.clip(out, cfg.accel_min_mps2, cfg.accel_max_mps2)

    def follow_state(self) -> dict[str, tuple[float, float, float]]:
        """Privileged state per live agent now: (own speed, leader speed [m/s], bumper gap [m])
        (gap inf: no leader). For reference controllers, never for policies."""
        v_all = self._speeds
        v_lead, gap = self._leaders(v_all)
        v = v_all[self._drv]
        return {a: (float(v[k]), float(v_lead[k]), float(gap[k]))
                for a, k in zip(self.possible_agents, self._agent_drv, strict=True)
                if a in self.agents}  # fmt: skip

    def _ttc_min(self) -> float:
        """Smallest time to collision gap / (v − v_lead) over closing followers at the last SUMO
        step [s]; inf when nobody closes in. Sampled once per env step."""
        follow = getattr(self, "_last_follow", None)
        if follow is None:
            return float("inf")
        v, v_lead, gap = follow
        closing = v - v_lead
        mask = (closing > 1e-6) & np.isfinite(gap)
        return float((gap[mask] / closing[mask]).min()) if mask.any() else float("inf")

    def _infos(self, a0, a_plus, a, collisions) -> dict[str, dict]:
        v_avg, v_std = speed_stats(self._speeds)
        ttc = self._ttc_min()
        crashed = {c[0] for c in collisions} | {c[1] for c in collisions}
        extra = self._extra_infos()
        coll = [{"collider": c[0], "victim": c[1], "type": c[2]} for c in collisions]
        return {
            agent: {
                "v_avg": v_avg,
                "v_std": v_std,
                "speed": float(self._speeds[self._agent_idx[k]]),
                "a0": float(a0[k]),
                "a_plus": float(a_plus[k]),
                "a": float(a[k]),
                "collisions": coll,
                "collided": agent in crashed,
                "sim_step": getattr(self, "sim_steps", 0),
                "teleports": self.teleports,
                "ttc_min_s": ttc,
                **extra,
            }
            for k, agent in enumerate(self.agents)
        }
