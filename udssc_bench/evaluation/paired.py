"""A trained θ and IDM on the same evaluation seeds, with 95 % intervals (the trainers' final
evaluation)."""

from __future__ import annotations

from typing import Any

import numpy as np

from udssc_bench.evaluation.pool import Task, ThetaMsg
from udssc_bench.evaluation.stats import conflict_rate, improvement, mean_ci95


def evaluate_theta(pool, theta: np.ndarray, seeds: list[int]) -> dict[str, Any]:
    """θ (deterministic) and IDM on ``seeds`` (paired) on ``pool``."""
    if not seeds:
        return {}
    pool.set_theta(ThetaMsg(-1, theta))
    res = pool.run([Task("theta", s) for s in seeds] + [Task("idm", s) for s in seeds])
    pol = np.array([r.episode_return for r in res[: len(seeds)]])
    idm = np.array([r.episode_return for r in res[len(seeds) :]])
    m, lo, hi = mean_ci95(pol)
    mi, loi, hii = mean_ci95(idm)
    return {
        "seeds": list(seeds),
        "policy_returns": pol.tolist(),
        "idm_returns": idm.tolist(),
        "policy_mean": m,
        "policy_ci95": [lo, hi],
        "idm_mean": mi,
        "idm_ci95": [loi, hii],
        "improvement_over_idm": improvement(m, mi),
        "collisions": int(sum(r.collided for r in res[: len(seeds)])),
        "conflict_rate_s_per_agent_h": conflict_rate(
            [r.extra["metrics"] for r in res[: len(seeds)]]
        ),
        "idm_conflict_rate_s_per_agent_h": conflict_rate(
            [r.extra["metrics"] for r in res[len(seeds) :]]
        ),
    }
