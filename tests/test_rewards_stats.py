import math

import numpy as np
import pytest

from udssc_bench.rewards import speed_stats, step_reward
from udssc_bench.scoring.stats import mean_ci95, t_quantile_975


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
