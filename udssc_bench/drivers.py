"""Driver models on arrays: the IDM every human (and every augmented vehicle's a₀) follows, the
α-blend of an augmented driver, and the bounds every controller passes through.

All functions are vectorised over vehicles: inputs are float arrays of shape (N,), outputs too.
Units: metres, seconds, m/s, m/s².
"""

from __future__ import annotations

import functools
from collections.abc import Iterable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from udssc_bench.config import EnvConfig
from udssc_bench.kernels import drive_kernel


@dataclass(frozen=True)
class IDMParams:
    """Intelligent Driver Model parameters (Treiber, Hennecke & Helbing, 2000): floats, or for
    heterogeneous drivers arrays (N,) of one value per vehicle (then the numpy path runs)."""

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

    @functools.cached_property
    def k(self) -> float:
        """1 / (2·sqrt(a·b)) [s²/m], the interaction term's constant."""
        return 1.0 / (2.0 * np.sqrt(self.a_mps2 * self.b_mps2))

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
    s_star = speed * (p.T_s + p.k * (speed - leader_speed))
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
    return noise_scale(std, dt_s) * rng.standard_normal(n)


@functools.lru_cache(maxsize=16)
def noise_scale(std: float, dt_s: float) -> float:
    """σ·√dt, the factor of N(0, 1) in :func:`acceleration_noise`."""
    return std * np.sqrt(dt_s)


def blend(a0: np.ndarray, a_plus: np.ndarray, alpha: float, lo: float, hi: float) -> np.ndarray:
    """Augmented acceleration a = (1 − α)·a₀ + α·a₊ with a₀, a₊ and a each clipped to [lo, hi].

    (A convex combination of values in [lo, hi] stays there: a needs no clip of its own.)
    """
    return (1.0 - alpha) * clip(a0, lo, hi) + alpha * clip(a_plus, lo, hi)


def clip(x: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """``np.clip`` for the hot path: two ufuncs cost less than ``np.clip``'s dispatch."""
    return np.minimum(np.maximum(x, lo), hi)


def next_speed(speed: np.ndarray, accel: np.ndarray, dt_s: float, v_max: float) -> np.ndarray:
    """Euler speed update v + a·dt [m/s], kept within 0 … v_max."""
    return clip(speed + accel * dt_s, 0.0, v_max)


def drive(
    speed: np.ndarray,
    leader_speed: np.ndarray,
    gap: np.ndarray,
    noise: np.ndarray,
    p: IDMParams,
    agents: np.ndarray,
    a_plus: np.ndarray,
    alpha: float,
    lo: float,
    hi: float,
    dt_s: float,
    v_max: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One step of every driven vehicle: a₀ = IDM + ``noise``, a = a₀ clipped to [lo, hi] with
    the α-blend for the vehicles at ``agents`` (indices (A,), their corrections ``a_plus`` (A,)),
    and the next speeds. Returns (a₀, a, next speed), each (N,) [m/s², m/s², m/s].

    Uses the compiled kernel of :mod:`udssc_bench.kernels` when numba is installed (the same
    numbers bit for bit), else the numpy functions above. :class:`Driver` is the same with the
    constants bound once (the env's hot path).
    """
    return Driver(p, alpha, lo, hi, dt_s, v_max)(speed, leader_speed, gap, noise, agents, a_plus)


class Driver:
    """:func:`drive` with the IDM parameters, α, the acceleration bounds [m/s²], the step [s]
    and the speed limit [m/s] bound once (per episode)."""

    def __init__(
        self, p: IDMParams, alpha: float, lo: float, hi: float, dt_s: float, v_max: float
    ) -> None:
        self._numpy = (p, alpha, lo, hi, dt_s, v_max)
        scalar = np.ndim(p.v0_mps) == 0  # per-vehicle parameters (arrays) take the numpy path
        self._kernel = drive_kernel() if p.delta == 4.0 and scalar else None
        if self._kernel is not None:
            self._prm = np.array(
                [p.v0_mps, p.s0_m, p.T_s, p.a_mps2, p.k, alpha, lo, hi, dt_s, v_max]
            )

    def __call__(
        self,
        speed: np.ndarray,
        leader_speed: np.ndarray,
        gap: np.ndarray,
        noise: np.ndarray,
        agents: np.ndarray,
        a_plus: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(a₀, a, next speed), each (N,); see :func:`drive`."""
        if self._kernel is not None:
            out = np.empty((3, speed.size))
            self._kernel(speed, leader_speed, gap, noise, self._prm, agents, a_plus, out)
            return out[0], out[1], out[2]
        p, alpha, lo, hi, dt_s, v_max = self._numpy
        a0 = idm_acceleration(speed, leader_speed, gap, p)
        a0 += noise
        acc = clip(a0, lo, hi)
        if agents.size:
            acc[agents] = blend(a0[agents], a_plus, alpha, lo, hi)
        return a0, acc, next_speed(speed, acc, dt_s, v_max)


class JunctionFoe(NamedTuple):
    """A vehicle on a conflicting junction link, as SUMO reports it (distances along each route).

    A tuple: :func:`yield_gap` takes these or plain tuples of the same six fields in this order.
    """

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
    foes: Iterable[JunctionFoe | tuple[float, float, float, float, bool, float]],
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
    for ego_dist, ego_exit, foe_dist, foe_exit, ego_must_yield, foe_speed in foes:
        if ego_dist < 0.0 or foe_exit <= 0.0:
            continue  # ego is committed, or the foe has cleared the conflict
        foe_inside = foe_dist <= 0.0
        if foe_inside or (
            ego_must_yield  # and the foe would arrive first:
            and foe_dist / max(foe_speed, 0.5) < ego_exit / max(ego_speed_mps, 0.5) + time_margin_s
        ):
            gap = min(gap, max(ego_dist - stop_margin_m, 0.0))
    return gap


# Hand-designed wave-damping controllers (Stern et al., 2018, Transportation Research Part C,
# "Dissipation of stop-and-go waves via control of autonomous vehicles: field experiments").
FS_DX0_M = (4.5, 5.25, 6.0)
FS_DECEL_MPS2 = (1.5, 1.0, 0.5)


def follower_stopper_speed(
    gap_m: float, v_lead_mps: float, v_ego_mps: float, u_mps: float
) -> float:
    """FollowerStopper command speed [m/s] for a bumper-to-bumper gap and speeds (Stern 2018)."""
    dv_minus = min(v_lead_mps - v_ego_mps, 0.0)
    dx1, dx2, dx3 = (
        x0 + dv_minus**2 / (2 * d) for x0, d in zip(FS_DX0_M, FS_DECEL_MPS2, strict=True)
    )
    v = min(max(v_lead_mps, 0.0), u_mps)
    if gap_m <= dx1:
        return 0.0
    if gap_m <= dx2:
        return v * (gap_m - dx1) / (dx2 - dx1)
    if gap_m <= dx3:
        return v + (u_mps - v) * (gap_m - dx2) / (dx3 - dx2)
    return u_mps


@dataclass
class PIWithSaturation:
    """Stern et al.'s proportional-integral controller with saturation, one per vehicle.

    ``step`` takes the gap [m], the leader's and own speed [m/s] and returns the command speed.
    """

    dt_s: float
    history_s: float = 38.0
    g_l_m: float = 7.0
    g_u_m: float = 30.0
    v_catch_mps: float = 1.0
    gamma_m: float = 2.0

    def __post_init__(self) -> None:
        self.speeds: list[float] = []
        self.v_cmd: float | None = None

    def step(self, gap_m: float, v_lead_mps: float, v_ego_mps: float) -> float:
        self.speeds.append(v_ego_mps)
        keep = max(1, int(round(self.history_s / self.dt_s)))
        del self.speeds[:-keep]
        u = float(np.mean(self.speeds))
        frac = min(max((gap_m - self.g_l_m) / (self.g_u_m - self.g_l_m), 0.0), 1.0)
        v_target = u + self.v_catch_mps * frac
        dx_s = max(2.0 * (v_lead_mps - v_ego_mps), 4.0)
        alpha = min(max((gap_m - dx_s) / self.gamma_m, 0.0), 1.0)
        beta = 1.0 - 0.5 * alpha
        prev = v_ego_mps if self.v_cmd is None else self.v_cmd
        self.v_cmd = beta * (alpha * v_target + (1.0 - alpha) * v_lead_mps) + (1.0 - beta) * prev
        return self.v_cmd
