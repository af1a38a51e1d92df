"""A Gymnasium face for the single-agent scenes, so single-agent libraries (SB3, CleanRL) take
them as they are.

``import udssc_bench`` registers ``udssc_bench/Circle-v0`` and ``udssc_bench/Cross-v0``
(:data:`GYM_IDS`); ``gymnasium.make("udssc_bench/Circle-v0", observation="state", alpha=0.7)``
passes any env config field as a keyword. (``gymnasium.make("udssc_bench:udssc_bench/Circle-v0")``
imports the package first.) The episodes are the PettingZoo env's, bit for bit: the same seed
gives the same observations, rewards and infos; an unseeded reset continues the last seeded one.
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium
import numpy as np

from udssc_bench.config import ConfigError
from udssc_bench.registry import make

GYM_IDS = {"udssc_bench/Circle-v0": "circle-v0", "udssc_bench/Cross-v0": "cross-v0"}
"""Gymnasium id → the PettingZoo env id it wraps"""


class SingleAgentEnv(gymnasium.Env):
    """One augmented vehicle's view of a scene (``n_agents`` = 1) as a ``gymnasium.Env``.

    Observation and action spaces are the agent's (see the scene's env card); ``step`` takes
    a₊ as an array of shape (1,) [m/s²] and returns the agent's observation, reward,
    terminated, truncated and infos.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 1}

    def __init__(self, env_id: str, render_mode: str | None = None, **config: Any) -> None:
        self.parallel = make(env_id, render_mode=render_mode, **config)
        if len(self.parallel.possible_agents) != 1:
            raise ConfigError(
                f"the Gymnasium face drives one agent; {env_id} has "
                f"{len(self.parallel.possible_agents)}: use the PettingZoo env for several"
            )
        self.agent = self.parallel.possible_agents[0]
        self.observation_space = self.parallel.observation_space(self.agent)
        self.action_space = self.parallel.action_space(self.agent)
        self.render_mode = render_mode

    def reset(
        self, *, seed: int | None = None, options: dict | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        obs, infos = self.parallel.reset(seed=seed, options=options)
        return obs[self.agent], infos[self.agent]

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        a = self.agent
        obs, rewards, terms, truncs, infos = self.parallel.step({a: action})
        return obs[a], float(rewards[a]), bool(terms[a]), bool(truncs[a]), infos[a]

    def render(self) -> np.ndarray | None:
        return self.parallel.render()

    def close(self) -> None:
        self.parallel.close()


def register_gymnasium() -> None:
    """Register :data:`GYM_IDS` with Gymnasium (once; ``import udssc_bench`` does it)."""
    for gym_id, env_id in GYM_IDS.items():
        if gym_id not in gymnasium.registry:
            gymnasium.register(gym_id, entry_point=SingleAgentEnv, kwargs={"env_id": env_id})
