"""Reward forms: the reward of one simulated step (0.1 s) as a sum of named terms, shared by every
agent. An env step's reward is the sum over its simulated steps; its infos carry each term's sum
as a number of its own (``infos[a]["reward_speed"]``, ``reward_dispersion``, ``reward_conflict``
and ``reward_collision``, the collision penalty: :data:`INFO_KEYS`), so a user sees which term
moved, and every library that turns infos into tensors takes them as they are.

- ``"seed"``: ``speed`` = β·v̄/v_max, ``dispersion`` = −(1 − β)·sqrt(Σ(vᵢ − v̄)²)/v_max (the
  seed's, no 1/N inside the root), ``conflict`` = 0.
- ``"flow"``: ``speed`` = 1 − ((v_des − v̄)/v_des)², ``dispersion`` = −Var(v)/v_des² (1/N),
  ``conflict`` = −w·(share of augmented vehicles with time to collision below TTC*); v_des is
  ``reward_v_max_mps`` (the speed limit), w ``reward_conflict_weight``, TTC*
  ``reward_conflict_ttc_s``.

``"flow"`` (the city's objective) is 1 − mean((v_des − vᵢ)²)/v_des² split into its bias and
variance parts, minus a conflict penalty. It rises with every vehicle's speed up to v_des (the
speed limit), falls with dispersion at a fixed mean, is 0 for a still city and 1 for everyone at
v_des, and holds for any number of vehicles N (means, not sums): the seed's v_std grows with √N,
so at N = 60 a still city beats a moving one. Vehicles waiting at the gates of an open city count
with speed 0, so keeping traffic out does not pay. The conflict term counts augmented vehicles
closing on their leader with time to collision below TTC*: SUMO's safe-speed guard lets a car
that floors it drive without crashing, and without the term it ties IDM on speed.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from udssc_bench.kernels import conflicts_into_kernel, mean_kernel, ttc_kernel


class StepTerms(NamedTuple):
    """One simulated step's reward terms, by name (their sum is the step's reward). A new term
    is a new field here and in the forms below; the env sums, reports and logs every field."""

    speed: float
    dispersion: float
    conflict: float


NO_TERMS = StepTerms(0.0, 0.0, 0.0)
TERMS: tuple[str, ...] = StepTerms._fields
"""Names of a step's reward terms, in the order the forms return them."""
INFO_KEYS = {name: f"reward_{name}" for name in (*TERMS, "collision")}
"""term name → its key in the infos (the collision penalty included)"""


def speed_stats(speeds: np.ndarray) -> tuple[float, float]:
    """Mean speed v_avg and the seed's v_std = sqrt(Σ(vᵢ − v̄)²) (no 1/N, as printed) [m/s]."""
    if speeds.size == 0:
        return 0.0, 0.0
    mean, dev = mean_deviations(speeds, speeds.size)
    return mean, math.sqrt(dev.dot(dev))  # dot: BLAS as `@`, less dispatch; sqrt as np.sqrt


def mean_deviations(x: np.ndarray, n: int) -> tuple[float, np.ndarray]:
    """sum(x) / n and the deviations x − that mean, (N,), for x (N,) with N ≥ 1: numpy's
    pairwise sum (compiled with the same order of additions when numba is installed)."""
    kernel = mean_kernel()
    if kernel is not None:
        dev = np.empty_like(x)
        return kernel(x, float(n), dev), dev
    mean = float(np.add.reduce(x)) / n  # ndarray.mean's dispatch is slow here
    return mean, x - mean


def seed_terms(
    speeds: np.ndarray, beta: float, v_max: float, n_waiting: int, share: float, weight: float
) -> StepTerms:
    """The seed's reward split into its two terms; waiting vehicles and conflicts do not enter."""
    v_avg, v_std = speed_stats(speeds)
    return StepTerms(beta * v_avg / v_max, -(1.0 - beta) * v_std / v_max, 0.0)


def flow_terms(
    speeds: np.ndarray, beta: float, v_des: float, n_waiting: int, share: float, weight: float
) -> StepTerms:
    """The flow objective's terms for speeds (N,) [m/s] plus ``n_waiting`` vehicles at 0 m/s;
    ``share`` ∈ [0, 1] is the share of augmented vehicles in a conflict, ``weight`` its price."""
    n = speeds.size + n_waiting
    if n == 0:
        return NO_TERMS
    if speeds.size:
        mean, dev = mean_deviations(speeds, n)
        var = (float(dev.dot(dev)) + n_waiting * mean * mean) / n
    else:  # only waiting vehicles, all at 0 m/s
        mean = var = 0.0
    deficit = (v_des - mean) / v_des
    return StepTerms(1.0 - deficit * deficit, -var / (v_des * v_des), -weight * share)


class Form(NamedTuple):
    """A reward form: its terms function and whether it needs the agents' conflict share."""

    terms: Callable[..., StepTerms]
    uses_conflicts: bool


FORMS: dict[str, Form] = {"seed": Form(seed_terms, False), "flow": Form(flow_terms, True)}


def step_reward(speeds: np.ndarray, beta: float, v_max: float) -> float:
    """The seed's r = (β·v_avg − (1 − β)·v_std) / v_max for speeds (N,) [m/s]."""
    return sum(seed_terms(speeds, beta, v_max, 0, 0.0, 0.0))


COLLISION_COST = 10.0
"""an agent's cost on the step it collides, in the cost's unit (seconds in a conflict)"""


def conflicts_into(
    v: np.ndarray,
    v_lead: np.ndarray,
    gap: np.ndarray,
    ttc_s: float,
    rows: np.ndarray,
    counts: np.ndarray,
    slots: np.ndarray,
) -> int:
    """How many of the followers at ``rows`` (A,) of the speeds, leader speeds [m/s] and gaps [m]
    (longer arrays) close on their leader with time to collision gap / (v − v_lead) below
    ``ttc_s``; each one is also counted into ``counts`` (int64, one per agent slot) at its slot
    ``slots`` (A,). The count over ``rows.size`` is the flow objective's conflict share."""
    kernel = conflicts_into_kernel()
    if kernel is not None:
        return kernel(v, v_lead, gap, rows, ttc_s, counts, slots)
    closing = v[rows] - v_lead[rows]
    hit = (closing > 0.0) & (gap[rows] < ttc_s * closing)
    counts[slots[hit]] += 1
    return int(np.count_nonzero(hit))


def ttc_min(v: np.ndarray, v_lead: np.ndarray, gap: np.ndarray) -> float:
    """Smallest time to collision gap / (v − v_lead) [s] over the followers closing in on a
    leader (speeds [m/s], gaps [m], shape (N,)); inf when nobody closes in."""
    kernel = ttc_kernel()
    if kernel is not None:
        return kernel(v, v_lead, gap)
    closing = v - v_lead
    mask = (closing > 1e-6) & np.isfinite(gap)
    return float((gap[mask] / closing[mask]).min()) if mask.any() else float("inf")
