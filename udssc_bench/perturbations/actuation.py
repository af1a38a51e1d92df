"""Actuation faults of the augmented vehicles: the correction's delay, the executed
acceleration's first-order lag and noise."""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from udssc_bench.perturbations import Perturbation


class ActionDelay:
    """Corrections (n_slots,) [m/s²] delivered ``steps`` env steps after they are sent; NaN
    (plain IDM, as before an agent's first action) until the first one arrives."""

    def __init__(self, steps: int, n_slots: int) -> None:
        self._queue = deque(np.full(n_slots, np.nan) for _ in range(steps))

    def __call__(self, sent: np.ndarray) -> np.ndarray:
        """Send this env step's corrections (n_slots,); return those that take effect now."""
        self._queue.append(sent.copy())
        return self._queue.popleft()


class Actuator:
    """The acceleration an augmented vehicle executes for the one its driver commands.

    Per SUMO step of ``dt_s``: the lagged acceleration follows the command with time constant
    τ = ``act_lag_s`` (exact discretisation, a ← a + (1 − e^(−dt/τ))·(a_cmd − a); it starts at
    the first command, so there is no start-up transient), then Gaussian noise of
    ``act_noise_std_mps2`` is added and the result clipped to the acceleration bounds.
    """

    def __init__(
        self, p: Perturbation, n_slots: int, dt_s: float, lo: float, hi: float, rng
    ) -> None:
        self.dt_s = dt_s
        self.gain = 1.0 - math.exp(-dt_s / p.act_lag_s) if p.act_lag_s else 1.0
        self.noise = p.act_noise_std_mps2
        self.lo, self.hi, self.rng = lo, hi, rng
        self._state = np.full(n_slots, np.nan)

    @property
    def lag_s(self) -> float:
        """The lag's time constant τ [s] (0: none)."""
        return -self.dt_s / math.log(1.0 - self.gain) if self.gain < 1.0 else 0.0

    def lagged(self, commanded: np.ndarray, slots: np.ndarray) -> np.ndarray:
        """What the agents in ``slots`` (A,) would execute for ``commanded`` (A,) [m/s²] this
        step before the noise, without changing the actuator's state."""
        a = self._state[slots]
        return np.where(np.isnan(a), commanded, a + self.gain * (commanded - a))

    def command_for(self, executed: np.ndarray, slots: np.ndarray) -> np.ndarray:
        """The commands (A,) [m/s²] whose lagged execution this step is ``executed`` (A,)
        (the inverse of :meth:`lagged`; not clipped to the bounds)."""
        a = self._state[slots]
        return np.where(np.isnan(a), executed, a + (executed - a) / self.gain)

    def __call__(self, commanded: np.ndarray, slots: np.ndarray) -> np.ndarray:
        """Executed accelerations (A,) [m/s²] of the agents in ``slots`` (A,)."""
        a = self._state[slots]
        a = np.where(np.isnan(a), commanded, a + self.gain * (commanded - a))
        self._state[slots] = a
        if self.noise:
            a = a + self.noise * self.rng.standard_normal(a.size)
        return np.minimum(np.maximum(a, self.lo), self.hi)
