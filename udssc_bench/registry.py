"""Env ids → scene classes. ``make("circle-v0", alpha=0.7)`` builds a configured env."""

from __future__ import annotations

from typing import Any

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.envs.base import TrafficEnv
from udssc_bench.envs.circle import CircleEnv
from udssc_bench.envs.cross import CrossEnv
from udssc_bench.envs.udssc import UDSSCEnv, UDSSCEnvV0

ENVS: dict[str, type[TrafficEnv]] = {
    "circle-v0": CircleEnv,
    "cross-v0": CrossEnv,
    "udssc-v0": UDSSCEnvV0,
    "udssc-v1": UDSSCEnv,
}
ALIASES = {name.split("-v")[0]: name for name in ENVS}  # the short name takes the newest version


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
