"""Driver models on arrays: the IDM every human (and every augmented vehicle's a₀) follows, the
α-blend of an augmented driver, and the bounds every controller passes through.

All functions are vectorised over vehicles: inputs are float arrays of shape (N,), outputs too.
Units: metres, seconds, m/s, m/s².
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from udssc_bench.config import EnvConfig


@dataclass(frozen=True)
class IDMParams:
    """Intelligent Driver Model parameters (Treiber, Hennecke & Helbing, 2000)."""

    v0_mps: float = 30.0
    """desired speed [m/s]"""
    s0_m: float = 2.0
    """minimum bumper-to-bumper gap [m]"""
    T_s: float = 1.0
    """desired time headway [s]"""
    a_mps2: float = 1.0
    """maximum acceleration [m/s²]"""
    b_mps2: float = 1.5
    """comfortable deceleration [m/s²]"""
    delta: float = 4.0
    """acceleration exponent"""

    @classmethod
    def from_config(cls, cfg: EnvConfig) -> IDMParams:
        """The IDM parameters of an env config's ``idm_*`` fields."""
        return cls(
            v0_mps=cfg.idm_v0_mps,
            s0_m=cfg.idm_s0_m,
            T_s=cfg.idm_T_s,
            a_mps2=cfg.idm_a_mps2,
            b_mps2=cfg.idm_b_mps2,
            delta=cfg.idm_delta,
        )


def idm_acceleration(
    speed: np.ndarray, leader_speed: np.ndarray, gap: np.ndarray, p: IDMParams
) -> np.ndarray:
    """IDM acceleration [m/s²], shape (N,).

    ``gap`` is the bumper-to-bumper distance to the leader [m]; ``np.inf`` means no leader (free
    road: the interaction term is then exactly 0). Gaps are floored at 1 cm so a touching leader
    gives a large finite braking demand instead of a division by zero.
    """
    k = 1.0 / (2.0 * np.sqrt(p.a_mps2 * p.b_mps2))
    s_star = speed * (p.T_s + k * (speed - leader_speed))
    np.maximum(s_star, 0.0, out=s_star)
    s_star += p.s0_m
    ratio = s_star / np.maximum(gap, 0.01)  # inf gap → 0
    x = speed / p.v0_mps
    if p.delta == 4.0:  # the default: two multiplications instead of a float power
        x *= x
        x *= x
    else:
        x **= p.delta
    return p.a_mps2 * (1.0 - x - ratio * ratio)


def acceleration_noise(rng: np.random.Generator, n: int, std: float, dt_s: float) -> np.ndarray:
    """Gaussian acceleration noise σ·√dt·N(0, 1) [m/s²], shape (n,), as in the seed's code."""
    if std == 0.0:
        return np.zeros(n)
    return std * np.sqrt(dt_s) * rng.standard_normal(n)


def blend(a0: np.ndarray, a_plus: np.ndarray, alpha: float, lo: float, hi: float) -> np.ndarray:
    """Augmented acceleration a = (1 − α)·a₀ + α·a₊ with a₀, a₊ and a each clipped to [lo, hi].

    (A convex combination of values in [lo, hi] stays there: a needs no clip of its own.)
    """
    return (1.0 - alpha) * clip(a0, lo, hi) + alpha * clip(a_plus, lo, hi)


def clip(x: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """``np.clip`` for the hot path: two ufuncs cost less than ``np.clip``'s dispatch."""
    return np.minimum(np.maximum(x, lo), hi)


def next_speed(speed: np.ndarray, accel: np.ndarray, dt_s: float, v_max: float) -> np.ndarray:
    """Euler speed update v + a·dt, kept in [0, v_max] [m/s]."""
    return clip(speed + accel * dt_s, 0.0, v_max)


@dataclass(frozen=True)
class JunctionFoe:
    """A vehicle on a conflicting junction link, as SUMO reports it (distances along each route)."""

    ego_dist_m: float
    """ego's distance to the start of the conflict area (< 0: already inside)"""
    ego_exit_m: float
    """ego's distance to the end of the conflict area"""
    foe_dist_m: float
    """foe's distance to the start of the conflict area (≤ 0: already inside)"""
    foe_exit_m: float
    """foe's distance to the end of the conflict area (≤ 0: cleared)"""
    ego_must_yield: bool
    """the ego's link has lower priority than the foe's"""
    foe_speed_mps: float


def yield_gap(
    foes: list[JunctionFoe],
    ego_speed_mps: float,
    stop_margin_m: float = 1.0,
    time_margin_s: float = 2.0,
) -> float:
    """Distance [m] to a virtual standing obstacle before a junction conflict, inf if none.

    The junction rule a human driver follows (and so an augmented vehicle's a₀): stop before the
    conflict area if a foe is inside it, or if the ego must yield and the foe would arrive before
    the ego has cleared the area plus ``time_margin_s``. The IDM then brakes for that obstacle.
    """
    gap = np.inf
    for f in foes:
        if f.ego_dist_m < 0.0 or f.foe_exit_m <= 0.0:
            continue  # ego is committed, or the foe has cleared the conflict
        foe_inside = f.foe_dist_m <= 0.0
        foe_first = f.foe_dist_m / max(f.foe_speed_mps, 0.5) < (
            f.ego_exit_m / max(ego_speed_mps, 0.5) + time_margin_s
        )
        if foe_inside or (f.ego_must_yield and foe_first):
            gap = min(gap, max(f.ego_dist_m - stop_margin_m, 0.0))
    return gap
