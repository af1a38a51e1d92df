"""Optional compiled kernels for the per-step hot path (the ``fast`` extra: numba).

- :func:`drive_kernel`: IDM + noise, the bounds, the α-blend of the agents and the Euler speed
  update for every driven vehicle in one pass (:func:`udssc_bench.drivers.drive`); on a
  22-vehicle ring ≈ 1 µs against ≈ 12–15 µs for the dozen numpy calls it replaces.
- :func:`ring_kernel`: leader speeds and gaps on a single-lane loop from arc positions, and the
  arc positions' Euler update (:class:`udssc_bench.envs.loop.LoopEnv`).
- :func:`footprint_kernel`: body centres and corners from front bumpers and headings.
- :func:`mean_kernel`: the mean and deviations of the reward terms and metrics, by numpy's
  pairwise summation (numpy's own algorithm, not BLAS: the same additions in the same order).
- :func:`conflicts_into_kernel`, :func:`ttc_kernel`: the time-to-collision figures of
  :mod:`udssc_bench.rewards` (the conflict term and each agent's cost, each step; the smallest
  TTC, each env step).
- :func:`near_kernel`: which vehicles lie near any agent (the ones a raster frame needs).
- :func:`view_kernel`: one ego view's geometry (``EgoRasterizer.render_into`` of
  :mod:`udssc_bench.raster`): the road map's warp matrix and the fixed-point corners of the
  vehicles in reach.

Each does the very same IEEE operations in the same order as the numpy code it replaces (no
fast-math, no fused multiply-add; sines and cosines stay numpy's), so both paths give the same
trajectories and rasters bit for bit (``tests/test_kernels.py``, ``tests/test_raster.py`` and the
golden trajectories check it). ``udssc-bench bench`` shows the effect on whole steps.

Without numba, or with ``UDSSC_BENCH_NUMBA=0`` in the environment, the kernels are None and the
numpy paths run.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable

_KERNELS: dict[str, Callable | None] = {}


def _kernel(name: str) -> Callable | None:
    if name not in _KERNELS:
        _KERNELS[name] = None
        if os.environ.get("UDSSC_BENCH_NUMBA", "1") != "0":
            with contextlib.suppress(ImportError):  # no numba: the numpy paths
                _KERNELS[name] = _COMPILERS[name]()
    return _KERNELS[name]


def drive_kernel() -> Callable | None:
    """The compiled drive kernel, compiled on first use (≈ 0.4 s, cached on disk), or None."""
    return _kernel("drive")


def footprint_kernel() -> Callable | None:
    """The compiled footprint kernel (body centres and corners), or None."""
    return _kernel("footprint")


def ring_kernel() -> tuple[Callable, Callable] | None:
    """The compiled ring kernels, or None: leader speeds and gaps on a single-lane loop, and the
    in-place Euler update of the arc positions."""
    return _kernel("ring")


def conflicts_into_kernel() -> Callable | None:
    """The compiled conflict count that also counts each conflict into its agent's slot, or
    None."""
    return _kernel("conflicts_into")


def mean_kernel() -> Callable | None:
    """The compiled mean and deviations (numpy's pairwise sum, addition for addition), or None."""
    return _kernel("mean")


def ttc_kernel() -> Callable | None:
    """The compiled smallest time to collision, or None."""
    return _kernel("ttc")


def near_kernel() -> Callable | None:
    """The compiled near-any-centre selection, or None."""
    return _kernel("near")


def view_kernel() -> Callable | None:
    """The compiled view-geometry kernel, or None."""
    return _kernel("view")


def _compile_drive() -> Callable:
    import numba

    @numba.njit(cache=True, fastmath=False, nogil=True)
    def drive(v, v_lead, gap, noise, prm, agents, a_plus, out):
        # prm: v0, s0, T, a, k, α, lo, hi, dt, v_max (drivers.drive_constants); out: a₀, a, v'
        v0, s0, t_s, a, k, alpha = prm[0], prm[1], prm[2], prm[3], prm[4], prm[5]
        lo, hi, dt, v_max = prm[6], prm[7], prm[8], prm[9]
        a0, acc, v_next = out[0], out[1], out[2]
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


def _compile_ring() -> Callable:
    import math

    import numba
    import numpy as np

    @numba.njit(cache=True, fastmath=False, nogil=True)
    def ring(v, arc, nxt, length, vehicle_length, out):
        # out: leader speed, bumper gap; the gap is numpy's mod(arc[next] − arc, length) − L
        for i in range(v.size):
            j = nxt[i]
            out[0, i] = v[j]
            m = np.fmod(arc[j] - arc[i], length)  # numpy's float remainder, step by step
            if m != 0.0:
                if (m < 0.0) != (length < 0.0):
                    m += length
            else:
                m = math.copysign(0.0, length)
            out[1, i] = m - vehicle_length

    @numba.njit(cache=True, fastmath=False, nogil=True)
    def integrate(x, v, dt):  # x += v·dt in place, numpy's two roundings (product, then sum)
        for i in range(x.size):
            x[i] += v[i] * dt

    return ring, integrate


def _compile_view() -> Callable:
    import numba
    import numpy as np

    @numba.njit(cache=True, fastmath=False, nogil=True)
    def view(centres, corners, ego, cos, sin, c, ppm, x0, y0, reach2, scale, m, poly):
        ex, ey = centres[ego, 0], centres[ego, 1]
        m[0, 0], m[0, 1], m[0, 2] = cos, -sin, (ex - x0) * ppm + c * sin - c * cos
        m[1, 0], m[1, 1], m[1, 2] = sin, cos, (y0 - ey) * ppm - c * cos - c * sin
        k = 0
        for j in range(centres.shape[0]):
            dx, dy = centres[j, 0] - ex, centres[j, 1] - ey
            if j == ego or not dx * dx + dy * dy <= reach2:  # as numpy's mask, NaN too
                continue
            for q in range(4):
                rx, ry = corners[j, q, 0] - ex, corners[j, q, 1] - ey
                poly[k, q, 0] = np.int32(np.rint((c + ppm * (rx * cos - ry * sin)) * scale))
                poly[k, q, 1] = np.int32(np.rint((c - ppm * (rx * sin + ry * cos)) * scale))
            k += 1
        return k

    return view


def _compile_footprint() -> Callable:
    import numba

    @numba.njit(cache=True, fastmath=False, nogil=True)
    def footprint(front, sin, cos, half_length, half_width, centre, corners):
        for i in range(sin.size):  # fwd = (sin, cos), right = (cos, −sin)
            hlx, hly = half_length * sin[i], half_length * cos[i]
            hwx, hwy = half_width * cos[i], half_width * -sin[i]
            cx, cy = front[i, 0] - hlx, front[i, 1] - hly
            centre[i, 0], centre[i, 1] = cx, cy
            corners[i, 0, 0], corners[i, 0, 1] = cx + hlx - hwx, cy + hly - hwy
            corners[i, 1, 0], corners[i, 1, 1] = cx + hlx + hwx, cy + hly + hwy
            corners[i, 2, 0], corners[i, 2, 1] = cx - hlx + hwx, cy - hly + hwy
            corners[i, 3, 0], corners[i, 3, 1] = cx - hlx - hwx, cy - hly - hwy

    return footprint


def _compile_near() -> Callable:
    import numba

    @numba.njit(cache=True, fastmath=False, nogil=True)
    def near(points, centres, r2, out):
        k = 0
        for j in range(points.shape[0]):
            for a in range(centres.shape[0]):
                dx, dy = points[j, 0] - centres[a, 0], points[j, 1] - centres[a, 1]
                if dx * dx + dy * dy <= r2:
                    out[k] = j
                    k += 1
                    break
        return k

    return near


def _compile_conflicts_into() -> Callable:
    import numba

    @numba.njit(cache=True, fastmath=False, nogil=True)
    def conflicts_into(v, v_lead, gap, rows, ttc, counts, slots):  # rewards.conflicts_into
        k = 0
        for j in range(rows.size):
            i = rows[j]
            closing = v[i] - v_lead[i]
            if closing > 0.0 and gap[i] < ttc * closing:
                counts[slots[j]] += 1
                k += 1
        return k

    return conflicts_into


def _compile_mean() -> Callable:
    import numba
    import numpy as np

    # numpy's pairwise_sum for float64, the same additions in the same order: blocks of ≤ 128
    # values by eight running sums and a tail; a longer array split in two halves (the first a
    # multiple of 8) whose sums are added. One function without recursion or calls to other
    # kernels (numba caches neither: every process compiled it anew, seconds at start-up): the
    # same tree in post-order on explicit stacks.
    @numba.njit(cache=True, fastmath=False, nogil=True)
    def mean(x, n_div, dev):  # rewards.mean_deviations
        seg_lo = np.empty(64, np.int64)
        seg_n = np.empty(64, np.int64)
        seg_state = np.zeros(64, np.int64)
        values = np.empty(64, np.float64)
        top, nv = 0, 0
        seg_lo[0], seg_n[0] = 0, x.size
        while top >= 0:
            lo, n = seg_lo[top], seg_n[top]
            if n <= 128:
                if n < 8:
                    res = -0.0
                    for i in range(n):
                        res += x[lo + i]
                else:
                    r0, r1, r2, r3 = x[lo], x[lo + 1], x[lo + 2], x[lo + 3]
                    r4, r5, r6, r7 = x[lo + 4], x[lo + 5], x[lo + 6], x[lo + 7]
                    i = 8
                    while i < n - (n % 8):
                        r0 += x[lo + i]
                        r1 += x[lo + i + 1]
                        r2 += x[lo + i + 2]
                        r3 += x[lo + i + 3]
                        r4 += x[lo + i + 4]
                        r5 += x[lo + i + 5]
                        r6 += x[lo + i + 6]
                        r7 += x[lo + i + 7]
                        i += 8
                    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
                    while i < n:
                        res += x[lo + i]
                        i += 1
                values[nv] = res
                nv += 1
                top -= 1
                continue
            n2 = n // 2
            n2 -= n2 % 8
            state = seg_state[top]
            seg_state[top] = state + 1
            if state == 0:  # the first half
                top += 1
                seg_lo[top], seg_n[top], seg_state[top] = lo, n2, 0
            elif state == 1:  # the second half
                top += 1
                seg_lo[top], seg_n[top], seg_state[top] = lo + n2, n - n2, 0
            else:  # both halves done: first + second
                nv -= 1
                values[nv - 1] = values[nv - 1] + values[nv]
                top -= 1
        m = values[0] / n_div
        for i in range(x.size):
            dev[i] = x[i] - m
        return m

    return mean


def _compile_ttc() -> Callable:
    import math

    import numba

    @numba.njit(cache=True, fastmath=False, nogil=True)
    def ttc(v, v_lead, gap):  # rewards.ttc_min
        best = math.inf
        for i in range(v.size):
            closing = v[i] - v_lead[i]
            if closing > 1e-6 and math.isfinite(gap[i]):
                t = gap[i] / closing
                if t < best:
                    best = t
        return best

    return ttc


_COMPILERS = {
    "conflicts_into": _compile_conflicts_into,
    "mean": _compile_mean,
    "ttc": _compile_ttc,
    "drive": _compile_drive,
    "ring": _compile_ring,
    "near": _compile_near,
    "view": _compile_view,
    "footprint": _compile_footprint,
}
