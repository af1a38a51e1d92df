"""Interval estimates for episode returns. Pure Python/numpy: no SUMO here."""

from __future__ import annotations

import math
from statistics import NormalDist

import numpy as np

# Two-sided 95 % Student-t quantiles t_{0.975, df} for df = 1 … 30.
_T975 = (
    12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
    2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
    2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042,
)  # fmt: skip


def t_quantile_975(df: int) -> float:
    """The 97.5 % quantile of Student's t with ``df`` degrees of freedom (normal beyond 30)."""
    if df < 1:
        raise ValueError("need at least 2 samples for an interval")
    if df <= 30:
        return _T975[df - 1]
    z = NormalDist().inv_cdf(0.975)
    return z + (z**3 + z) / (4 * df)  # Cornish-Fisher first-order correction


def mean_ci95(values: np.ndarray | list[float]) -> tuple[float, float, float]:
    """Mean and the two-sided 95 % t-interval (lo, hi) of i.i.d. samples.

    With a single sample the interval is (nan, nan): one episode says nothing about the spread.
    """
    x = np.asarray(values, dtype=float)
    if x.size == 0:
        raise ValueError("no samples")
    m = float(x.mean())
    if x.size == 1:
        return m, math.nan, math.nan
    half = t_quantile_975(x.size - 1) * float(x.std(ddof=1)) / math.sqrt(x.size)
    return m, m - half, m + half


def improvement(value: float, baseline: float) -> float | None:
    """Relative improvement (value − baseline) / |baseline|; valid for negative returns too."""
    return (value - baseline) / abs(baseline) if baseline else None


def bootstrap_ci95(values, resamples: int = 10_000, seed: int = 0) -> tuple[float, float]:
    """Percentile bootstrap 95 % interval of the mean (seeded: the same data, the same interval)."""
    x = np.asarray(values, dtype=float)
    if x.size < 2:
        return math.nan, math.nan
    idx = np.random.default_rng(seed).integers(0, x.size, size=(resamples, x.size))
    means = x[idx].mean(axis=1)
    lo, hi = np.percentile(means, [2.5, 97.5])
    return float(lo), float(hi)


def paired_difference(a, b) -> dict[str, float | list[float]]:
    """The per-seed difference a − b of two paired runs (N,): its mean and 95 % bootstrap
    interval, as ``{"mean": m, "ci95": [lo, hi]}``."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    lo, hi = bootstrap_ci95(d)
    return {"mean": float(d.mean()), "ci95": [lo, hi]}


def conflict_rate(metrics: list[dict]) -> float | None:
    """Agent-seconds below the conflict TTC per agent-hour [s/h] over episodes, from each
    episode's ``conflict_agent_s`` and ``agent_s`` (``TrafficEnv.episode_metrics``); None
    when no episode recorded them (a result of an earlier version)."""
    rows = [m for m in metrics if m.get("agent_s") is not None]
    hours = sum(m["agent_s"] for m in rows) / 3600.0
    return sum(m["conflict_agent_s"] for m in rows) / hours if hours else None


def paired_text(p: dict | None) -> str:
    """A :func:`paired_difference` as ``+m [+lo, +hi]`` (– when absent)."""
    if not p:
        return "–"
    return f"{p['mean']:+.1f} [{p['ci95'][0]:+.1f}, {p['ci95'][1]:+.1f}]"


def sign_flip_p(diffs, max_exact: int = 16, n_random: int = 20_000, seed: int = 0) -> float:
    """Two-sided p-value of mean(diffs) = 0 under random sign flips (exact up to 2^16 runs)."""
    import itertools

    d = np.asarray(diffs, dtype=float)
    obs = abs(d.mean())
    if d.size <= max_exact:
        signs = np.array(list(itertools.product((1.0, -1.0), repeat=d.size)))
    else:
        signs = np.random.default_rng(seed).choice((1.0, -1.0), size=(n_random, d.size))
    stats = np.abs((signs * d).mean(axis=1))
    return float((stats >= obs - 1e-12).mean())
