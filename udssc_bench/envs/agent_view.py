"""What the agents and the tools see of a running env: rasters, observations, infos, states.

A mixin of :class:`udssc_bench.envs.base.TrafficEnv`, kept apart from the dynamics: it reads the
roster, the speeds, the car following and the per-agent records through the env's read-only
view (``self.view``, :mod:`udssc_bench.envs.view`), and never changes the simulation. Its own
state is the agents' senses: the frame histories (``_history``), the sensor faults
(``_sensor``) and the slots still waiting for a first frame (``_turnover.pending``).
"""

from __future__ import annotations

import math

import numpy as np

from udssc_bench.raster import EgoRasterizer, footprints
from udssc_bench.rewards import COLLISION_COST, INFO_KEYS, speed_stats, ttc_min


class AgentViews:
    """Rasters, observations and infos of :class:`~udssc_bench.envs.base.TrafficEnv`."""

    def vehicle_states(self) -> tuple[list[str], np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Every vehicle now: ids, is-augmented flags (N,), body centres (N, 2) [m], footprint
        corners (N, 4, 2) [m] and headings (N,) [rad, clockwise from north]."""
        view = self.view
        ids = view.ids
        pos, heading = self.sim.poses(ids)
        cfg = self.config
        centres, corners = footprints(pos, heading, cfg.vehicle_length_m, cfg.vehicle_width_m)
        slots = view.roster.slot
        aug = np.array([v in slots for v in ids], dtype=bool)
        return list(ids), aug, centres, corners, heading

    @property
    def rasterizer(self) -> EgoRasterizer:
        """The scene's ego rasterizer (the agents' own when they observe rasters; the road map
        is drawn on first use)."""
        from udssc_bench.observations.raster import Raster

        ot = self.observation_type
        if not isinstance(ot, Raster):
            self._raster = self._raster or Raster(self.config)
            ot = self._raster
        return ot.rasterizer(self.net_file())

    @property
    def speeds(self) -> np.ndarray:
        """Speed of every vehicle now, in :attr:`vehicle_ids` order, (N,) [m/s] (read-only)."""
        return self.view.speeds

    def _first_frames(self, rows: np.ndarray | None = None, slots: np.ndarray | None = None):
        """The first frames agents receive (their histories start with them), drawn for roster
        ``rows`` and their agent ``slots`` (default: every agent in the simulation)."""
        frames = self.view.draw_frames(rows)
        return self._received_first(frames, self.view.agent_slots if slots is None else slots)

    def _received_first(self, frames: np.ndarray, slots: np.ndarray) -> np.ndarray:
        """The true first frames of the agents in ``slots`` through the sensor faults, if any."""
        return frames if self._sensor is None else self._sensor.first(frames, slots)

    def _received(self, frames: np.ndarray, slots: np.ndarray) -> np.ndarray:
        """The frames the agents in ``slots`` receive for these new true frames."""
        return frames if self._sensor is None else self._sensor.next(frames, slots)

    def _record_frames(self, only_new: bool = False) -> None:
        """Draw the agents' rasters into their histories; an agent's first frame fills its
        whole history. ``only_new``: draw only for agents without a frame yet."""
        view = self.view
        slots = view.agent_slots
        pending = self._turnover.pending
        fresh = np.isin(slots, list(pending)) if pending else None
        if only_new:
            if fresh is not None and fresh.any():
                rows = view.agent_rows[fresh]
                self._history.fill_rows(slots[fresh], self._first_frames(rows, slots[fresh]))
        elif fresh is None:  # (every slot in order: the history's cheaper whole-buffer push)
            frames = self._received(view.draw_frames(), slots)
            self._history.push(frames, None if view.roster.all_slots else slots)
        else:
            frames = view.draw_frames()
            self._history.push(self._received(frames[~fresh], slots[~fresh]), slots[~fresh])
            first = self._received_first(frames[fresh], slots[fresh])
            self._history.fill_rows(slots[fresh], first)
        pending.clear()

    def _observations(self) -> dict[str, np.ndarray]:
        h, view = self._history, self.view
        return {
            a: h.observation(k) for a, k in zip(view.agents, view.agent_slots.tolist(), strict=True)
        }

    def follow_state(self) -> dict[str, tuple[float, float, float]]:
        """Privileged state per live agent now: (own speed, leader speed [m/s], bumper gap [m])
        (gap inf: no leader). For reference controllers, never for policies."""
        view = self.view
        v, v_lead, gap = view.follow(view.agent_rows)
        return {
            a: (float(v[k]), float(v_lead[k]), float(gap[k]))
            for k, a in enumerate(view.agents)
            if a in self.agents
        }

    def queue_ahead(
        self, reach_m: float, stopped_mps: float = 1.0, max_vehicles: int = 15
    ) -> dict[str, tuple[float, int]]:
        """Privileged state per live agent now: the queue ahead on its route, as (distance to the
        queue's tail [m], vehicles in it), the queue being the first run of vehicles slower than
        ``stopped_mps`` within ``reach_m`` ((inf, 0): none). For reference controllers."""
        cfg, index, speeds = self.config, self.view.index, self.view.speeds
        out = {}
        for a in self.agents:
            tail, n = math.inf, 0
            chain = self.sim.leader_chain(
                a, reach_m, max_vehicles, cfg.idm_s0_m, cfg.vehicle_length_m
            )
            for vid, dist in chain:
                i = index.get(vid)
                if i is not None and speeds[i] < stopped_mps:
                    tail = dist if n == 0 else tail  # the chain runs nearest first
                    n += 1
                elif n:
                    break  # the queue ends here
            out[a] = (tail, n)
        return out

    def _ttc_min(self) -> float:
        """Smallest time to collision gap / (v − v_lead) over closing followers at the last SUMO
        step [s]; inf when nobody closes in. Sampled once per env step."""
        follow = self.view.last_follow
        if follow is None:
            return float("inf")
        return ttc_min(*follow)

    def _infos(self, agents: list[str], collisions: list) -> dict[str, dict]:
        view = self.view
        speeds, rec = view.speeds, view.records
        v_avg, v_std = speed_stats(speeds)
        ttc = self._ttc_min()
        crashed = {c[0] for c in collisions} | {c[1] for c in collisions}
        # numbers only (libraries turn infos into tensors): a figure not known yet is NaN
        extra = {k: math.nan if v is None else v for k, v in self.episode_metrics().items()}
        terms = view.terms
        coll = [{"collider": c[0], "victim": c[1], "type": c[2]} for c in collisions]
        self.last_collisions = coll
        term_infos = {INFO_KEYS[name]: value for name, value in terms.items()}
        slot, index, left = view.roster.slot, view.index, set(view.turnover.left)
        dt = self.config.step_length_s
        out = {}
        for agent in agents:
            k, i = slot[agent], index.get(agent)
            a_plus = rec.a_plus[k]
            collided = agent in crashed
            out[agent] = {
                "v_avg": v_avg,
                "v_std": v_std,
                "speed": float(speeds[i] if i is not None else rec.exit_speed[k]),
                "a0": float(rec.a0[k]),
                "a_plus": 0.0 if np.isnan(a_plus) else float(a_plus),
                "a": float(rec.a[k]),
                "n_collisions": len(coll),
                "collided": collided,
                # Safety-Gymnasium's convention: seconds below the conflict TTC, plus collisions
                "cost": float(self._step_conflicts[k]) * dt + (COLLISION_COST if collided else 0.0),
                "left_city": agent in left,
                "sim_step": self.sim_steps,
                "ttc_min_s": ttc,
                **term_infos,
                **extra,
            }
        return out
