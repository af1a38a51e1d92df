"""Traffic figures of an episode, sampled once per ``frame_interval_s`` (1 s by default) from the
speeds the env already holds, and the same whatever the agents observe. Fuel is the one figure
that asks SUMO (its emission model's rate at the sampled step, one call per vehicle per sample);
it reads the simulation and changes nothing in it."""

from __future__ import annotations

import numpy as np

from udssc_bench.rewards import speed_stats

STANDING_MPS = 0.1
"""a vehicle slower than this counts as standing"""


class TrafficMeter:
    """Running means and totals since the episode began (the warm-up is not counted).

    ``delay_veh_s`` counts vehicle-seconds spent slower than ``slow_mps`` (stopped or crawling),
    vehicles waiting to enter an open city included.
    """

    def __init__(self, interval_s: float, slow_mps: float) -> None:
        self.interval_s, self.slow_mps = interval_s, slow_mps
        self.samples = 0
        self._speed_sum = self._v_std_sum = self._delay_veh_s = self._standing = 0.0
        self._fuel_mg = self._distance_m = 0.0

    def sample(
        self, speeds: np.ndarray, n_waiting: int = 0, fuel_mg_s: np.ndarray | None = None
    ) -> None:
        """Record one sample: speeds of the vehicles in the simulation (N,) [m/s] and their fuel
        rates (N,) [mg/s], each held for the sample's interval."""
        if fuel_mg_s is not None:
            self._fuel_mg += float(fuel_mg_s.sum()) * self.interval_s
        self._distance_m += float(speeds.sum()) * self.interval_s
        v_avg, v_std = speed_stats(speeds)
        self.samples += 1
        self._speed_sum += v_avg
        self._v_std_sum += v_std
        slow = int(np.count_nonzero(speeds < self.slow_mps)) + n_waiting
        self._delay_veh_s += slow * self.interval_s
        if speeds.size:
            self._standing += np.count_nonzero(speeds < STANDING_MPS) / speeds.size

    def summary(self) -> dict[str, float]:
        """``mean_speed_mps`` (of the vehicles in the simulation), ``mean_v_std_mps`` (the seed's
        dispersion, sqrt of the sum), ``delay_veh_s``, ``standing_share`` (the mean share of
        vehicles below 0.1 m/s) and ``fuel_g_per_km`` (fuel over distance, every vehicle; g/km
        = mg/m)."""
        n = max(self.samples, 1)
        return {
            "fuel_g_per_km": self._fuel_mg / self._distance_m if self._distance_m else 0.0,
            "mean_speed_mps": self._speed_sum / n,
            "mean_v_std_mps": self._v_std_sum / n,
            "delay_veh_s": self._delay_veh_s,
            "standing_share": self._standing / n,
        }
