"""Privileged reference controllers: the field-tested hand-designed wave dampers of Stern et al.
(2018), driven by the true gap and speeds rather than by the raster, and jam absorption
written for the city's queues.

They are *not* learned policies: they read the env's privileged state
(``TrafficEnv.follow_state``, ``TrafficEnv.queue_ahead``) and so cannot be leaderboard
submissions, whose policies see only their observation. They answer "how good is a known
controller here?" and are evaluated with ``udssc-bench evaluate --policy
followerstopper|pi|absorb`` at α = 1, deciding every 0.1 s. A command speed becomes an
acceleration a₊ = (v_cmd − v)/dt through the same [−5, 3] m/s² bounds as every other controller.

``absorb`` (jam-absorption driving, Nishi et al. 2013, "Theory of jam-absorption driving",
Transportation Research Part B 50) is a FollowerStopper whose set speed U is chosen so that the
agent reaches the queue ahead on its route (a junction, the lane drop) just as it has cleared,
instead of closing in at full speed and stopping behind it: with the tail ``d`` metres ahead and
``n`` vehicles queued, U = min(``u_mps``, (d − 2 m) / (n · ``ABSORB_HEADWAY_S``)), smoothed over
``ABSORB_TAU_S``. It reads the vehicles ahead along the route (SUMO's leader chain,
:meth:`~udssc_bench.envs.base.TrafficEnv.queue_ahead`), which a raster-only policy cannot.
"""

from __future__ import annotations

import numpy as np

from udssc_bench.drivers import PIWithSaturation, follower_stopper_speed
from udssc_bench.envs.base import TrafficEnv

REFERENCES = ("followerstopper", "pi", "absorb")
ABSORB_REACH_M = 150.0
"""how far ahead along its route the absorbing agent looks for a queue [m]"""
ABSORB_HEADWAY_S = 1.6
"""time a queue takes to discharge one vehicle [s]"""
ABSORB_TAU_S = 0.5
ABSORB_MIN_U_MPS = 0.5


class ReferenceController:
    """A policy function over the env's privileged state; create one per env."""

    def __init__(self, env: TrafficEnv, kind: str, u_mps: float = 4.5) -> None:
        if kind not in REFERENCES:
            raise ValueError(f"unknown reference {kind!r}; known: {', '.join(REFERENCES)}")
        self.env, self.kind, self.u_mps = env, kind, u_mps
        self._pi: dict[str, PIWithSaturation] = {}
        self._u: dict[str, float] = {}  # absorb: the smoothed set speed per agent [m/s]
        self._episode = None

    def __call__(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        env = self.env
        if self._episode != env.seed_used or env.sim_steps == 0:
            self._pi, self._u, self._episode = {}, {}, env.seed_used
        dt = env.config.step_length_s
        queues = env.queue_ahead(ABSORB_REACH_M) if self.kind == "absorb" else {}
        out = {}
        for agent, (v, v_lead, gap) in env.follow_state().items():
            if self.kind == "followerstopper":
                v_cmd = follower_stopper_speed(gap, v_lead, v, self.u_mps)
            elif self.kind == "absorb":
                tail, n = queues.get(agent, (float("inf"), 0))
                target = self.u_mps
                if n:
                    target = min(target, max(tail - 2.0, 0.0) / (n * ABSORB_HEADWAY_S))
                u = self._u.get(agent, target)
                u += (target - u) * min(dt / ABSORB_TAU_S, 1.0)
                self._u[agent] = u
                v_cmd = follower_stopper_speed(gap, v_lead, v, max(u, ABSORB_MIN_U_MPS))
            else:
                pi = self._pi.setdefault(agent, PIWithSaturation(dt_s=dt))
                v_cmd = pi.step(gap, v_lead, v)
            out[agent] = np.array([(v_cmd - v) / dt], dtype=np.float32)
        return out
