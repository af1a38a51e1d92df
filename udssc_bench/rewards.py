"""The seed's reward, per simulated step, shared by every agent."""

from __future__ import annotations

import numpy as np


def speed_stats(speeds: np.ndarray) -> tuple[float, float]:
    """Mean speed v_avg and the seed's v_std = sqrt(Σ(vᵢ − v̄)²) (no 1/N, as printed) [m/s]."""
    if speeds.size == 0:
        return 0.0, 0.0
    mean = float(np.add.reduce(speeds)) / speeds.size  # ndarray.mean's dispatch is slow here
    dev = speeds - mean
    return mean, float(np.sqrt(dev @ dev))


def step_reward(speeds: np.ndarray, beta: float, v_max: float) -> float:
    """r = (β·v_avg − (1 − β)·v_std) / v_max for the speeds of all vehicles, shape (N,) [m/s]."""
    v_avg, v_std = speed_stats(speeds)
    return (beta * v_avg - (1.0 - beta) * v_std) / v_max
