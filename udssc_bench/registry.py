"""The scenes, by env id: each entry is an env class. Tests, ``udssc-bench networks`` (every
scene's network) and ``bench`` read this table, so a new scene is its env module, its
``networks/<name>/`` folder and one entry here; the tracks scored on a scene are the scoring
protocol's (:mod:`udssc_bench.scoring.protocol`). ``make("circle-v0", alpha=0.7)`` builds a
configured env.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.envs.base import TrafficEnv
from udssc_bench.envs.bottleneck import BottleneckEnv
from udssc_bench.envs.circle import CircleEnv
from udssc_bench.envs.cross import CrossEnv
from udssc_bench.envs.merge import MergeEnv
from udssc_bench.envs.roundabout import RoundaboutEnv
from udssc_bench.envs.udssc import UDSSCEnv, UDSSCEnvV0
from udssc_bench.envs.udssc_v2 import UDSSCEnvV2
from udssc_bench.sim.plain import PlainNetwork

ENVS: dict[str, type[TrafficEnv]] = {
    "circle-v0": CircleEnv,
    "cross-v0": CrossEnv,
    "udssc-v0": UDSSCEnvV0,
    "udssc-v1": UDSSCEnv,
    "udssc-v2": UDSSCEnvV2,
    "merge-v0": MergeEnv,
    "udssc-roundabout-v0": RoundaboutEnv,
    "bottleneck-v0": BottleneckEnv,
}
"""every registered env id → its env class (the scoring protocol's tracks name these ids)"""
ALIASES = {name.split("-v")[0]: name for name in ENVS}  # the short name takes the newest version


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
