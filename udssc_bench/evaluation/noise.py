"""Seeded parameter noise: a candidate's perturbation is regenerated from counters, so a pool
ships θ once per iteration and never the noise."""

from __future__ import annotations

import numpy as np


def noise(seed: int, iteration: int, index: int, dim: int) -> np.ndarray:
    """The standard-normal vector ε (dim,) float32 of (seed, iteration, index), reproducibly."""
    return np.random.default_rng([seed, iteration, index]).standard_normal(dim, dtype=np.float32)
