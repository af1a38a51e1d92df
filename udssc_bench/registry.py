"""The scenes, by env id: each entry is an env class and the tracks the scoring protocol plays on
it. Tests, ``udssc-bench networks`` (every scene's network), ``bench`` and the leaderboard all
read this table, so a new scene is its env module, its ``networks/<name>/`` folder and one entry
here. ``make("circle-v0", alpha=0.7)`` builds a configured env.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.envs.base import TrafficEnv
from udssc_bench.envs.circle import CircleEnv
from udssc_bench.envs.cross import CrossEnv
from udssc_bench.envs.udssc import UDSSCEnv, UDSSCEnvV0
from udssc_bench.envs.udssc_v2 import UDSSCEnvV2
from udssc_bench.sim.plain import PlainNetwork


@dataclass(frozen=True)
class TrackSpec:
    """A scored track: an env id at its defaults plus these config overrides."""

    id: str
    env_id: str
    title: str
    config: dict[str, Any] = field(default_factory=dict)
    observation: str = "raster"
    """the observation type a submission to this track must take"""
    composite: bool = True
    """counted in the composite score (the pixel tracks); the state tracks are listed apart"""


@dataclass(frozen=True)
class Scene:
    """One registered env id."""

    env_class: type[TrafficEnv]
    tracks: tuple[TrackSpec, ...] = ()
    """the tracks the current scoring protocol plays on this env (adding one is a new protocol)"""


SCENES: dict[str, Scene] = {
    "circle-v0": Scene(CircleEnv, (
        TrackSpec("circle-v0", "circle-v0", "Circle: ring road, 21 humans + 1 agent"),
        TrackSpec("circle-state-v0", "circle-v0", "Circle on the state vector",
                  {"observation": "state"}, "state", False))),
    "cross-v0": Scene(CrossEnv, (
        TrackSpec("cross-v0", "cross-v0", "Cross: figure eight, 13 humans + 1 agent"),
        TrackSpec("cross-state-v0", "cross-v0", "Cross on the state vector",
                  {"observation": "state"}, "state", False))),
    "udssc-v0": Scene(UDSSCEnvV0),
    "udssc-v1": Scene(UDSSCEnv, (
        TrackSpec("udssc-v1", "udssc-v1", "UDSSC city, 4 agents among 60, closed traffic"),
        TrackSpec("udssc-open-v1", "udssc-v1", "UDSSC city, 4 agents, open traffic (gates, trips)",
                  {"traffic": "open"}),
        TrackSpec("udssc-state-v1", "udssc-v1", "UDSSC city, closed, on the state vector",
                  {"observation": "state"}, "state", False))),
    "udssc-v2": Scene(UDSSCEnvV2),  # scored from protocol-v3 on (not yet)
}  # fmt: skip
ENVS: dict[str, type[TrafficEnv]] = {env_id: s.env_class for env_id, s in SCENES.items()}
ALIASES = {name.split("-v")[0]: name for name in ENVS}  # the short name takes the newest version


def tracks() -> dict[str, TrackSpec]:
    """Every registered track by id, in registry order."""
    return {t.id: t for s in SCENES.values() for t in s.tracks}


def networks() -> dict[str, Callable[[], PlainNetwork]]:
    """The committed network of every registered scene: folder name → its sources."""
    return {cls.network_name: cls.network_sources for cls in ENVS.values()}


def resolve(env_id: str) -> str:
    """The full env id of ``env_id`` ("circle" → "circle-v0"); unknown ids raise with the list."""
    full = ALIASES.get(env_id, env_id)
    if full not in ENVS:
        raise ConfigError(
            f"unknown env id {env_id!r}; registered: {', '.join(ENVS)} "
            f"(short names: {', '.join(ALIASES)})"
        )
    return full


def config_class(env_id: str) -> type[EnvConfig]:
    """The config dataclass of an env id."""
    return ENVS[resolve(env_id)].config_class


def make(env_id: str, **config: Any) -> TrafficEnv:
    """A new env (SUMO starts at ``reset``). Unknown config keys raise :class:`ConfigError`."""
    return ENVS[resolve(env_id)](**config)


def parallel_env(env_id: str = "circle-v0", **config: Any) -> TrafficEnv:
    """PettingZoo-style constructor alias of :func:`make`."""
    return make(env_id, **config)
