"""Privileged reference controllers: the field-tested hand-designed wave dampers of Stern et al.
(2018), driven by the true gap and speeds rather than by the raster, and a speed harmoniser
written for the city's bottlenecks.

``harmonize`` is a FollowerStopper whose set speed U follows the traffic ahead instead of being
fixed: U is the mean speed of the vehicles within ``HARMONIZE_RADIUS_M`` in front of the ego
(within ±60° of its heading, read from the global state as a connected vehicle would hear it),
smoothed over ``HARMONIZE_TAU_S`` and capped at ``u_mps``. Approaching a queue at a junction or
lane drop it slows early and rolls up as the queue discharges (jam-absorption driving, Nishi et
al. 2013), instead of closing in at full speed and stopping behind it.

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

REFERENCES = ("followerstopper", "pi", "harmonize")
HARMONIZE_RADIUS_M = 80.0
HARMONIZE_TAU_S = 10.0
HARMONIZE_MIN_U_MPS = 1.0
_COS_60 = 0.5


class ReferenceController:
    """A policy function over the env's privileged state; create one per env."""

    def __init__(self, env: TrafficEnv, kind: str, u_mps: float = 4.5) -> None:
        if kind not in REFERENCES:
            raise ValueError(f"unknown reference {kind!r}; known: {', '.join(REFERENCES)}")
        self.env, self.kind, self.u_mps = env, kind, u_mps
        self._pi: dict[str, PIWithSaturation] = {}
        self._u: dict[str, float] = {}  # harmonize: the smoothed set speed per agent [m/s]
        self._episode = None

    def __call__(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        env = self.env
        if self._episode != env.seed_used or env.sim_steps == 0:
            self._pi, self._u, self._episode = {}, {}, env.seed_used
        dt = env.config.step_length_s
        ahead = self._traffic_ahead() if self.kind == "harmonize" else {}
        out = {}
        for agent, (v, v_lead, gap) in env.follow_state().items():
            if self.kind == "followerstopper":
                v_cmd = follower_stopper_speed(gap, v_lead, v, self.u_mps)
            elif self.kind == "harmonize":
                target = min(ahead.get(agent, self.u_mps), self.u_mps)
                u = self._u.get(agent, target)
                u += (target - u) * min(dt / HARMONIZE_TAU_S, 1.0)
                self._u[agent] = u
                v_cmd = follower_stopper_speed(gap, v_lead, v, max(u, HARMONIZE_MIN_U_MPS))
            else:
                pi = self._pi.setdefault(agent, PIWithSaturation(dt_s=dt))
                v_cmd = pi.step(gap, v_lead, v)
            out[agent] = np.array([(v_cmd - v) / dt], dtype=np.float32)
        return out

    def _traffic_ahead(self) -> dict[str, float]:
        """Mean speed [m/s] of the vehicles in front of each agent (see the module docstring);
        agents with nobody in front are left out."""
        env = self.env
        ids, aug, centres, _, heading = env.vehicle_states()
        speeds = env.speeds
        out = {}
        for k in np.flatnonzero(aug).tolist():
            d = centres - centres[k]
            dist = np.hypot(d[:, 0], d[:, 1])
            # heading is clockwise from north: the unit vector (sin h, cos h)
            along = d[:, 0] * np.sin(heading[k]) + d[:, 1] * np.cos(heading[k])
            front = (dist > 0.0) & (dist < HARMONIZE_RADIUS_M) & (along > _COS_60 * dist)
            if front.any():
                out[ids[k]] = float(speeds[front].mean())
        return out
