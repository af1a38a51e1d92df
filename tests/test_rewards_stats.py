import math

import numpy as np
import pytest

from udssc_bench.evaluation.stats import mean_ci95, t_quantile_975
from udssc_bench.rewards import speed_stats, step_reward


def test_reward_is_the_seed_formula_with_unnormalised_std():
    v = np.array([4.0, 6.0, 8.0])
    mean, std = speed_stats(v)
    assert mean == 6.0
    assert std == pytest.approx(math.sqrt(8.0))  # sqrt((−2)² + 0² + 2²), no 1/N
    assert step_reward(v, 0.8, 30.0) == pytest.approx((0.8 * 6.0 - 0.2 * math.sqrt(8.0)) / 30.0)


def test_uniform_flow_reward():
    assert step_reward(np.full(22, 4.81), 0.8, 30.0) == pytest.approx(0.8 * 4.81 / 30.0)


def test_ci95_t_interval():
    m, lo, hi = mean_ci95([1.0, 2.0, 3.0, 4.0])
    half = 3.182 * np.std([1, 2, 3, 4], ddof=1) / 2
    assert (m, lo, hi) == pytest.approx((2.5, 2.5 - half, 2.5 + half))
    m1, lo1, hi1 = mean_ci95([7.0])
    assert m1 == 7.0 and math.isnan(lo1) and math.isnan(hi1)
    with pytest.raises(ValueError):
        mean_ci95([])


def test_t_quantiles():
    assert t_quantile_975(1) == 12.706
    assert t_quantile_975(30) == 2.042
    assert 1.96 < t_quantile_975(200) < t_quantile_975(31) < 2.042


def _flow(v, n_waiting=0, share=0.0, v_des=15.0):
    from udssc_bench.rewards import flow_terms

    return flow_terms(np.asarray(v, float), 0.8, v_des, n_waiting, share, 5.0)


def test_flow_reward_is_zero_still_one_at_desired_speed_and_the_mean_square_split():
    assert sum(_flow(np.zeros(60))) == 0.0
    assert sum(_flow(np.full(7, 15.0))) == pytest.approx(1.0)
    v = np.array([0.0, 3.0, 9.0, 14.0])
    speed, disp, conf = _flow(v)
    assert speed + disp == pytest.approx(1 - np.mean((15 - v) ** 2) / 225)
    assert disp == pytest.approx(-v.var() / 225) and conf == 0.0


def test_flow_reward_does_not_grow_with_n_unlike_the_seeds():
    from udssc_bench.rewards import seed_terms

    v = np.array([1.0, 4.0, 7.5, 12.0])
    many = np.tile(v, 15)  # the same traffic, 15 times the vehicles
    assert sum(_flow(many)) == pytest.approx(sum(_flow(v)))
    seed = [sum(seed_terms(x, 0.8, 15.0, 0, 0.0, 0.0)) for x in (v, many)]
    assert seed[1] < seed[0]  # √N-growing dispersion: more vehicles, lower reward
    still = sum(seed_terms(np.zeros(60), 0.8, 15.0, 0, 0.0, 0.0))
    assert still > seed[1]  # the seed's reward ranks a still city above this moving one


def test_flow_reward_rises_with_every_vehicles_speed_and_falls_with_dispersion():
    rng = np.random.default_rng(0)
    for _ in range(200):
        v = rng.uniform(0, 15, int(rng.integers(1, 40)))
        k = int(rng.integers(v.size))
        faster = v.copy()
        faster[k] = min(15.0, v[k] + rng.uniform(0.01, 3))
        assert sum(_flow(faster)) >= sum(_flow(v))
    steady, spread = np.full(10, 5.0), np.r_[np.zeros(5), np.full(5, 10.0)]  # same mean
    assert sum(_flow(steady)) > sum(_flow(spread))


def test_waiting_vehicles_and_conflicts_cost():
    v = np.full(10, 6.0)
    assert sum(_flow(v, n_waiting=3)) < sum(_flow(v))
    assert _flow(v, share=0.25)[2] == pytest.approx(-1.25)


def test_conflicts_count_closing_followers_below_the_ttc_into_their_slots():
    from udssc_bench.rewards import conflicts_into

    v = np.array([10.0, 10.0, 10.0, 2.0])
    lead = np.array([4.0, 9.5, 10.0, 8.0])  # closing at 6, 0.5, 0, −6 m/s
    gap = np.array([6.0, 0.5, 1.0, 0.1])  # TTC 1 s, 1 s, none, none
    rows, slots = np.arange(4), np.array([3, 2, 1, 0])
    counts = np.zeros(4, dtype=np.int64)
    assert conflicts_into(v, lead, gap, 1.5, rows, counts, slots) / rows.size == 0.5
    assert counts.tolist() == [0, 0, 1, 1]  # the first two followers, in their slots
    assert conflicts_into(v, lead, np.full(4, np.inf), 1.5, rows, counts, slots) == 0
    assert conflicts_into(v, lead, gap, 1.5, rows[:0], counts, slots[:0]) == 0
    assert counts.tolist() == [0, 0, 1, 1]


def test_meter_delay_counts_slow_and_waiting_vehicle_seconds():
    from udssc_bench.envs.meter import TrafficMeter

    m = TrafficMeter(1.0, 1.5)
    m.sample(np.array([0.0, 1.0, 2.0, 10.0]), n_waiting=2)
    m.sample(np.array([3.0, 3.0]))
    s = m.summary()
    assert s["delay_veh_s"] == 4.0 and s["mean_speed_mps"] == pytest.approx((3.25 + 3.0) / 2)
