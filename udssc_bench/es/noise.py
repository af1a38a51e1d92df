"""ES's seeded parameter noise: a candidate's perturbation is regenerated from counters, so a
pool ships θ once per iteration (with a :class:`CandidateNoise`) and never the noise."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def noise(seed: int, iteration: int, index: int, dim: int) -> np.ndarray:
    """The standard-normal vector ε (dim,) float32 of (seed, iteration, index), reproducibly."""
    return np.random.default_rng([seed, iteration, index]).standard_normal(dim, dtype=np.float32)


@dataclass(frozen=True)
class CandidateNoise:
    """How a worker turns an iteration's θ into candidate (index, sign): θ + sign·σ·ε(index).

    Shipped inside :class:`udssc_bench.evaluation.pool.ThetaMsg`; the pool calls it without
    knowing what ES is.
    """

    seed: int
    iteration: int
    sigma: float

    def __call__(self, theta: np.ndarray, index: int, sign: float) -> np.ndarray:
        """Candidate parameters (dim,) float32."""
        eps = noise(self.seed, self.iteration, index, theta.size)
        return theta + np.float32(sign * self.sigma) * eps
