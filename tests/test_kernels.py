"""The compiled drive kernel equals the numpy drivers bit for bit (pure logic, no SUMO)."""

import numpy as np
import pytest

from udssc_bench import kernels
from udssc_bench.drivers import IDMParams, blend, clip, drive, idm_acceleration, next_speed

pytest.importorskip("numba")


def numpy_drive(v, v_lead, gap, noise, p, agents, a_plus, alpha, lo, hi, dt, v_max):
    a0 = idm_acceleration(v, v_lead, gap, p) + noise
    acc = clip(a0, lo, hi)
    if agents.size:
        acc[agents] = blend(a0[agents], a_plus, alpha, lo, hi)
    return a0, acc, next_speed(v, acc, dt, v_max)


def test_kernel_equals_numpy_bit_for_bit_on_random_states():
    assert kernels.drive_kernel() is not None
    rng = np.random.default_rng(0)
    for _ in range(500):
        n = int(rng.integers(1, 90))
        v0, t_s, a, b = (float(x) for x in rng.uniform([5, 0.5, 0.5, 1], [30, 2, 2, 3]))
        p = IDMParams(v0_mps=v0, T_s=t_s, a_mps2=a, b_mps2=b)
        v, v_lead = rng.uniform(0, 30, n), rng.uniform(0, 30, n)
        gap = rng.uniform(-1, 60, n)
        gap[rng.random(n) < 0.2] = np.inf  # no leader
        noise = 0.2 * np.sqrt(0.1) * rng.standard_normal(n)
        agents = np.unique(rng.integers(0, n, int(rng.integers(0, min(n, 8) + 1))))
        a_plus = rng.uniform(-8, 6, agents.size)  # beyond the bounds too: the blend clips
        args = (
            v,
            v_lead,
            gap,
            noise,
            p,
            agents,
            a_plus,
            float(rng.uniform(0, 1)),
            -5.0,
            3.0,
            0.1,
            float(rng.uniform(10, 30)),
        )
        for got, want in zip(drive(*args), numpy_drive(*args), strict=True):
            assert got.tobytes() == want.tobytes()


def test_switched_off_by_the_environment_variable(monkeypatch):
    monkeypatch.setattr(kernels, "_KERNELS", {})
    monkeypatch.setenv("UDSSC_BENCH_NUMBA", "0")
    assert kernels.drive_kernel() is None and kernels.view_kernel() is None
    assert kernels.footprint_kernel() is None


def test_compiled_footprints_equal_numpy_bit_for_bit(monkeypatch):
    from udssc_bench.raster import footprints

    assert kernels.footprint_kernel() is not None
    rng = np.random.default_rng(1)
    cases = [(rng.uniform(-500, 500, (n, 2)), rng.uniform(-7, 7, n)) for n in (0, 1, 5, 60, 300)]
    compiled = [footprints(front, heading, 5.0, 1.8) for front, heading in cases]
    monkeypatch.setattr(kernels, "_KERNELS", {"footprint": None})
    for (front, heading), got in zip(cases, compiled, strict=True):
        for a, b in zip(got, footprints(front, heading, 5.0, 1.8), strict=True):
            assert a.shape == b.shape and a.tobytes() == b.tobytes()


def test_compiled_ring_leaders_equal_numpy_bit_for_bit():
    """LoopEnv's leader speeds and gaps: numpy's mod(arc[next] − arc, length) − L, compiled."""
    assert kernels.ring_kernel() is not None
    kernel, integrate = kernels.ring_kernel()
    rng = np.random.default_rng(2)
    for n in (2, 3, 22, 90):
        length = float(rng.uniform(100, 1000))
        arc = np.sort(rng.uniform(0, length, n)) + rng.integers(0, 50) * length
        arc[rng.random(n) < 0.2] += length * rng.integers(-2, 3)  # laps apart, either sign
        if n > 3:
            arc[1] = arc[0] + length  # exactly a lap: remainder 0
        nxt = np.roll(np.arange(n), -1)
        v = rng.uniform(0, 20, n)
        out = np.empty((2, n))
        kernel(v, arc, nxt, length, 5.0, out)
        gap = np.mod(arc[nxt] - arc, length) - 5.0
        assert out[0].tobytes() == v[nxt].tobytes() and out[1].tobytes() == gap.tobytes()
        moved = arc.copy()
        integrate(moved, v, 0.1)
        assert moved.tobytes() == (arc + v * 0.1).tobytes()


def test_compiled_ttc_figures_equal_numpy(monkeypatch):
    """The conflict count with each agent's share of it (each step: the cost, the city's
    reward) and the smallest TTC (infos)."""
    from udssc_bench.rewards import conflicts_into, ttc_min

    rng = np.random.default_rng(4)
    cases = []
    for n in (1, 2, 7, 60, 200):
        v, v_lead = rng.uniform(0, 15, n), rng.uniform(0, 15, n)
        same = rng.random(n) < 0.3
        v_lead[same] = v[same]  # not closing in: no TTC
        gap = rng.uniform(-1, 40, n)
        gap[rng.random(n) < 0.2] = np.inf
        rows = np.unique(rng.integers(0, n, max(1, n // 3)))
        cases.append((v, v_lead, gap, rows))

    def figures(c):
        v, v_lead, gap, rows = c
        counts = np.zeros(rows.size + 3, dtype=np.int64)  # slots need not be the rows
        n = conflicts_into(v, v_lead, gap, 1.5, rows, counts, np.arange(rows.size)[::-1] + 3)
        every = np.arange(v.size)
        m = conflicts_into(v, v_lead, gap, 1.5, every, np.zeros(v.size, np.int64), every)
        return n / rows.size, m / v.size, counts.tolist(), ttc_min(v, v_lead, gap)

    compiled = [figures(c) for c in cases]
    monkeypatch.setattr(kernels, "_KERNELS", {"conflicts_into": None, "ttc": None})
    numpy = [figures(c) for c in cases]
    assert compiled == numpy
    assert any(0 < s < 1 for case in numpy for s in case[:2]) and any(t < np.inf for *_, t in numpy)


def test_compiled_pairwise_mean_equals_numpys_add_reduce_bit_for_bit(monkeypatch):
    """The reward's mean speed: numpy sums pairwise (eight running sums per block of 128,
    halves above); the kernel does the same additions in the same order, at every size."""
    from udssc_bench.rewards import mean_deviations

    assert kernels.mean_kernel() is not None
    rng = np.random.default_rng(5)
    cases = [rng.uniform(0, 15, n) * rng.choice([1e-3, 1.0, 1e3]) for n in range(1, 300)]
    cases += [rng.uniform(0, 15, n) for n in (1000, 4099)]
    compiled = [mean_deviations(x, x.size + k % 3) for k, x in enumerate(cases)]
    monkeypatch.setattr(kernels, "_KERNELS", {"mean": None})
    for k, (x, (mean, dev)) in enumerate(zip(cases, compiled, strict=True)):
        want_mean, want_dev = mean_deviations(x, x.size + k % 3)
        assert mean == want_mean and dev.tobytes() == want_dev.tobytes(), x.size
