"""Privileged reference controllers: the field-tested hand-designed wave dampers of Stern et al.
(2018), driven by the true gap and speeds rather than by the raster.

They are *not* pixel policies: they read the env's state (``TrafficEnv.follow_state``) and so
cannot be leaderboard submissions, which see only rasters. They answer "how good is a known,
field-tested controller here?" and are evaluated with ``udssc-bench evaluate --policy
followerstopper|pi`` at α = 1, deciding every 0.1 s. A command speed becomes an acceleration
a₊ = (v_cmd − v)/dt through the same [−5, 3] m/s² bounds as every other controller.
"""

from __future__ import annotations

import numpy as np

from udssc_bench.drivers import PIWithSaturation, follower_stopper_speed
from udssc_bench.envs.base import TrafficEnv

REFERENCES = ("followerstopper", "pi")


class ReferenceController:
    """A policy function over the env's privileged state; create one per env."""

    def __init__(self, env: TrafficEnv, kind: str, u_mps: float = 4.5) -> None:
        if kind not in REFERENCES:
            raise ValueError(f"unknown reference {kind!r}; known: {', '.join(REFERENCES)}")
        self.env, self.kind, self.u_mps = env, kind, u_mps
        self._pi: dict[str, PIWithSaturation] = {}
        self._episode = None

    def __call__(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        env = self.env
        if self._episode != env.seed_used or env.sim_steps == 0:
            self._pi, self._episode = {}, env.seed_used
        dt = env.config.step_length_s
        out = {}
        for agent, (v, v_lead, gap) in env.follow_state().items():
            if self.kind == "followerstopper":
                v_cmd = follower_stopper_speed(gap, v_lead, v, self.u_mps)
            else:
                pi = self._pi.setdefault(agent, PIWithSaturation(dt_s=dt))
                v_cmd = pi.step(gap, v_lead, v)
            out[agent] = np.array([(v_cmd - v) / dt], dtype=np.float32)
        return out
