"""Wrappers for RL libraries (the envs need none for TorchRL, RLlib or SuperSuit/SB3: their infos
are numbers, their spaces fixed).

- :func:`pad_agents`: a fixed agent set (e.g. SuperSuit's vector envs). Open traffic lets agents
  enter and leave mid-episode, which PettingZoo allows but SuperSuit's
  ``pettingzoo_env_to_vec_env_v1`` does not: it wants an observation of every possible agent at
  every step (its ``black_death`` only covers agents that leave, not ones that arrive later).
  :func:`pad_agents` presents every possible agent for the whole episode instead.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from pettingzoo.utils.wrappers import BaseParallelWrapper


class PadAgents(BaseParallelWrapper):
    """Every possible agent is live from reset to the episode's end.

    An agent that is not in the city (not yet entered, or left in this step or before) gets an
    all-zero observation, reward 0 (the step it leaves: that step's reward),
    infos with every key of a present agent's set to zero and ``present = False``, and its
    action is ignored; agents in the city get the wrapped env's values and ``present = True``.
    The episode ends for everyone when the wrapped env's episode ends (absent agents are then
    ``truncated``).
    """

    _blank: dict[str, Any]

    def reset(
        self, seed: int | None = None, options: dict | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, dict]]:
        obs, infos = self.env.reset(seed=seed, options=options)
        self.agents = list(self.possible_agents)
        return self._pad_obs(obs), self._pad_infos(infos)

    def step(self, actions: dict[str, Any]) -> tuple[dict, dict, dict, dict, dict]:
        live = {a: actions[a] for a in self.env.agents}
        obs, rewards, terms, truncs, infos = self.env.step(live)
        done = not self.env.agents
        pad_rew = {a: float(rewards.get(a, 0.0)) for a in self.possible_agents}
        pad_terms = {a: done and bool(terms.get(a, False)) for a in self.possible_agents}
        pad_truncs = {a: done and not pad_terms[a] for a in self.possible_agents}
        # an agent that left is absent from the next step on: show it as such right away
        shown = {a: o for a, o in obs.items() if a in self.env.agents or done}
        if done:
            self.agents = []
        return (
            self._pad_obs(shown),
            pad_rew,
            pad_terms,
            pad_truncs,
            self._pad_infos({a: infos[a] for a in shown}),
        )

    def _pad_obs(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        out = {}
        for a in self.possible_agents:
            o = obs.get(a)
            out[a] = o if o is not None else np.zeros_like(self.observation_space(a).low)
        return out

    def _pad_infos(self, infos: dict[str, dict]) -> dict[str, dict]:
        if infos:  # an absent agent's infos: the same keys, zeros (libraries want fixed keys)
            self._blank = {k: type(v)() for k, v in next(iter(infos.values())).items()}
        blank = {**self._blank, "present": False}
        return {
            a: {**infos[a], "present": True} if a in infos else dict(blank)
            for a in self.possible_agents
        }


def pad_agents(env) -> PadAgents:
    """Wrap a parallel env so every possible agent is live for the whole episode."""
    return PadAgents(env)
