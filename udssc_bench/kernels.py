"""Optional compiled kernels for the per-step hot path (the ``fast`` extra: numba).

One kernel today, :func:`drive_kernel`: IDM + noise, the bounds, the α-blend of the agents and
the Euler speed update for every driven vehicle in one pass. It does the very same IEEE
operations in the same order as the numpy functions of :mod:`udssc_bench.drivers` (no fast-math,
no fused multiply-add), so both paths give the same trajectories bit for bit
(``tests/test_kernels.py`` and the golden trajectories check it). On a 22-vehicle ring it costs
≈ 1 µs against ≈ 12–15 µs for the dozen numpy calls it replaces (``udssc-bench bench`` shows the
whole-step effect).

Without numba, or with ``UDSSC_BENCH_NUMBA=0`` in the environment, :func:`drive_kernel` returns
None and the numpy path runs.
"""

from __future__ import annotations

import os
from collections.abc import Callable

_KERNEL: Callable | None = None
_LOADED = False


def drive_kernel() -> Callable | None:
    """The compiled drive kernel, compiled on first use (≈ 0.4 s, cached on disk), or None."""
    global _KERNEL, _LOADED
    if not _LOADED:
        _LOADED = True
        if os.environ.get("UDSSC_BENCH_NUMBA", "1") != "0":
            try:
                _KERNEL = _compile()
            except ImportError:
                _KERNEL = None
    return _KERNEL


def _compile() -> Callable:
    import numba

    @numba.njit(cache=True, fastmath=False, nogil=True)
    def drive(v, v_lead, gap, noise, v0, s0, t_s, a, k, agents, a_plus, alpha, lo, hi, dt, v_max,
              a0, acc, v_next):  # fmt: skip
        for i in range(v.size):  # drivers.idm_acceleration, then + noise and clip
            s_star = v[i] * (t_s + k * (v[i] - v_lead[i]))
            if s_star < 0.0:
                s_star = 0.0
            s_star += s0
            ratio = s_star / max(gap[i], 0.01)
            x = v[i] / v0
            x *= x
            x *= x
            ai = a * (1.0 - x - ratio * ratio) + noise[i]
            a0[i] = ai
            acc[i] = min(max(ai, lo), hi)
        for j in range(agents.size):  # drivers.blend
            i = agents[j]
            acc[i] = (1.0 - alpha) * min(max(a0[i], lo), hi) + alpha * min(max(a_plus[j], lo), hi)
        for i in range(v.size):  # drivers.next_speed
            v_next[i] = min(max(v[i] + acc[i] * dt, 0.0), v_max)

    return drive
