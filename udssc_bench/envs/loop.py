"""Closed-loop scenes (Circle, Cross): every vehicle drives the same loop of edges forever."""

from __future__ import annotations

import math

import numpy as np

from udssc_bench.config import ConfigError
from udssc_bench.envs.base import AUGMENTED_TYPE, HUMAN_TYPE, TrafficEnv
from udssc_bench.kernels import ring_kernel


class LoopEnv(TrafficEnv):
    """A scene whose vehicles all circulate on one loop, evenly spread at reset."""

    def loop_edges(self) -> tuple[str, ...]:
        """Edge ids of the loop in driving order."""
        raise NotImplementedError

    junction_exits: tuple[str, ...] = ()
    """loop edges that leave a conflict junction (Cross: both passes through the centre)"""

    def arc_positions(self) -> np.ndarray:
        """Every vehicle's position along the loop now, in [0, loop length) [m], (N,)."""
        return np.mod(self._arc_m, self._loop_length_m)

    @property
    def loop_length_m(self) -> float:
        """Length of the loop, junction lanes included [m] (known after ``reset``)."""
        return self._loop_length_m

    def junction_arcs(self) -> list[float]:
        """Positions along the loop where it leaves a conflict junction [m] (known after
        ``reset``)."""
        return [exit_m for exit_m, _ in self._junction_windows]

    def loop_layout(self) -> tuple[np.ndarray, np.ndarray, float]:
        """Start offset (E,) and length (E,) of each loop edge along the loop, and its length [m].

        Offsets include the internal junction lanes between edges (measured by SUMO).
        """
        edges = self.loop_edges()
        lengths = np.array([self.sim.edge_length(e) for e in edges])
        starts = np.zeros(len(edges))
        for k in range(1, len(edges)):
            starts[k] = starts[k - 1] + self.sim.distance_along(edges[k - 1], 0.0, edges[k], 0.0)
        closing = self.sim.distance_along(edges[-1], 0.0, edges[0], 0.0)
        return starts, lengths, float(starts[-1] + closing)

    def place_vehicles(self, rng: np.random.Generator) -> list[str]:
        cfg = self.config
        edges = self.loop_edges()
        starts, lengths, total = self._layout = self.loop_layout()
        n = cfg.n_vehicles
        spacing = total / n
        if spacing < cfg.vehicle_length_m + cfg.idm_s0_m + 2 * cfg.jitter_m:
            raise ConfigError(
                f"{n} vehicles do not fit on a {total:.0f} m loop with {cfg.jitter_m} m jitter "
                f"(spacing {spacing:.1f} m < length + s0 + 2·jitter); use fewer vehicles"
            )
        s = np.arange(n) * spacing + rng.uniform(-cfg.jitter_m, cfg.jitter_m, n)
        s = np.mod(s, total)
        agent_slots = {int(round(k * n / cfg.n_agents)) % n: k for k in range(cfg.n_agents)}
        laps = (
            math.ceil(
                cfg.speed_limit_mps
                * (cfg.horizon_steps + cfg.warmup_steps + 20)
                * cfg.step_length_s
                / total
            )
            + 2
        )
        for k in range(len(edges)):
            self.sim.add_route(f"loop_{k}", (edges[k:] + edges[:k]) * laps)
        ids, arcs = [], []
        for i, si in enumerate(s):
            k = int(np.searchsorted(starts, si, side="right") - 1)
            pos = si - starts[k]
            if pos > lengths[k] - 0.1:  # inside a junction: move to the start of the next edge
                k, pos = (k + 1) % len(edges), 0.0
            if i in agent_slots:
                vid, vtype = self.possible_agents[agent_slots[i]], AUGMENTED_TYPE
            else:
                vid, vtype = f"human_{i}", HUMAN_TYPE
            self.sim.add_vehicle(vid, f"loop_{k}", vtype, pos)
            ids.append(vid)
            arcs.append(starts[k] + pos)
        self._loop_length_m = total
        self._start_arc_m = np.array(arcs)
        return ids

    # On a single-lane loop nobody overtakes: vehicle i's leader is always vehicle i + 1, and the
    # gap follows from arc positions. That replaces N leader searches per step with array maths;
    # the arc positions integrate the speeds (SUMO's Euler update) and resync to SUMO's odometers
    # once per frame interval.
    def _after_insert(self) -> None:
        self._next = np.roll(np.arange(len(self.view.ids)), -1)
        self._once_per_frame()
        starts, lengths, _ = self._layout  # measured by place_vehicles
        edges = self.loop_edges()
        self._junction_windows = []  # (exit position, entry-to-exit length) per conflict junction
        for e in self.junction_exits:
            k = edges.index(e)
            entry = starts[k - 1] + lengths[k - 1]
            span = (starts[k] - entry) % self._loop_length_m
            self._junction_windows.append((float(starts[k]), float(span)))

    # SUMO reports junction foes only from the junction's entry minus the query distance up to
    # its exit; the loop's conflict junctions are known, so the query is skipped elsewhere.
    # (The margin covers the drift of the integrated arc positions between resyncs.)
    _FOE_MARGIN_M = 5.0

    def _may_meet_foes(self, i: int, dist_m: float) -> bool:
        if not self._junction_windows:  # no conflict junction named: always ask SUMO
            return True
        arc, length = float(self._arc_m[i]), self._loop_length_m
        reach = dist_m + self._FOE_MARGIN_M
        return any(
            (exit_m - arc) % length <= span + reach for exit_m, span in self._junction_windows
        )

    def _once_per_frame(self) -> None:
        self._arc_m = self._start_arc_m + self.sim.odometers(self.view.ids)

    def _after_step(self, speeds: np.ndarray) -> None:
        kernels = ring_kernel()
        if kernels is not None:
            kernels[1](self._arc_m, speeds, self.config.step_length_s)
        else:
            self._arc_m += speeds * self.config.step_length_s

    def _leaders(self, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        drv = self.view.driven  # every vehicle, or the agents when SUMO drives the humans
        if len(self.view.ids) == 1:
            return np.zeros(1), np.full(1, np.inf)
        kernels = ring_kernel()
        if kernels is not None and isinstance(drv, slice):  # the same numbers, compiled
            out = np.empty((2, v.size))
            kernels[0](
                v, self._arc_m, self._next, self._loop_length_m, self.config.vehicle_length_m, out
            )
            return out[0], out[1]
        ahead = np.mod(self._arc_m[self._next] - self._arc_m, self._loop_length_m)
        return v[self._next][drv], (ahead - self.config.vehicle_length_m)[drv]
