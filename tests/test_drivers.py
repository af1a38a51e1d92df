import math

import numpy as np
import pytest

from udssc_bench.drivers import (
    IDMParams,
    JunctionFoe,
    acceleration_noise,
    blend,
    idm_acceleration,
    next_speed,
    yield_gap,
)

P = IDMParams()  # the seed's v0 30, s0 2, T 1, a 1, b 1.5, delta 4


def idm_by_hand(v, v_lead, gap, p=P):
    s_star = p.s0_m + max(0.0, v * p.T_s + v * (v - v_lead) / (2 * math.sqrt(p.a_mps2 * p.b_mps2)))
    return p.a_mps2 * (1 - (v / p.v0_mps) ** p.delta - (s_star / gap) ** 2)


@pytest.mark.parametrize(
    "v, v_lead, gap", [(10.0, 10.0, 12.0), (5.0, 8.0, 20.0), (15.0, 0.0, 30.0), (0.0, 0.0, 3.0)]
)
def test_idm_matches_the_formula(v, v_lead, gap):
    a = idm_acceleration(np.array([v]), np.array([v_lead]), np.array([gap]), P)
    assert a[0] == pytest.approx(idm_by_hand(v, v_lead, gap), rel=1e-12)


def test_idm_known_value():
    # v = 10, equal speeds, gap 12 m: s* = 2 + 10 = 12 → a = 1 − (1/3)^4 − 1 = −1/81
    a = idm_acceleration(np.array([10.0]), np.array([10.0]), np.array([12.0]), P)
    assert a[0] == pytest.approx(-1 / 81)


def test_free_road_and_other_delta():
    a = idm_acceleration(np.array([15.0]), np.array([0.0]), np.array([np.inf]), P)
    assert a[0] == pytest.approx(1 - 0.5**4)
    p2 = IDMParams(delta=2.0)
    a2 = idm_acceleration(np.array([15.0]), np.array([15.0]), np.array([np.inf]), p2)
    assert a2[0] == pytest.approx(1 - 0.5**2)


def test_blend_bounds_and_alpha_zero_is_idm():
    a0 = np.array([-9.0, 0.5, 7.0])
    plus = np.array([3.0, -100.0, 2.0])
    assert np.allclose(blend(a0, plus, 0.0, -5, 3), [-5.0, 0.5, 3.0])
    assert np.allclose(blend(a0, plus, 1.0, -5, 3), [3.0, -5.0, 2.0])
    assert np.allclose(
        blend(a0, plus, 0.7, -5, 3), 0.3 * np.clip(a0, -5, 3) + 0.7 * np.clip(plus, -5, 3)
    )


def test_next_speed_never_negative_nor_above_limit():
    assert np.allclose(
        next_speed(np.array([0.2, 29.9]), np.array([-5.0, 3.0]), 0.1, 30.0), [0.0, 30.0]
    )


def test_noise_scale_and_seed():
    rng = np.random.default_rng(0)
    x = acceleration_noise(rng, 200_000, 0.2, 0.1)
    assert x.std() == pytest.approx(0.2 * math.sqrt(0.1), rel=0.01)
    assert np.array_equal(
        acceleration_noise(np.random.default_rng(5), 4, 0.2, 0.1),
        acceleration_noise(np.random.default_rng(5), 4, 0.2, 0.1),
    )
    assert not acceleration_noise(rng, 3, 0.0, 0.1).any()


def foe(ego_d=20.0, ego_exit=23.0, foe_d=10.0, foe_exit=13.0, must_yield=True, v=10.0):
    return JunctionFoe(ego_d, ego_exit, foe_d, foe_exit, must_yield, v)


def test_yield_gap_rules():
    # minor road, priority foe arrives first: stop 1 m before the conflict
    assert yield_gap([foe()], ego_speed_mps=10.0) == pytest.approx(19.0)
    # priority road: no stop for an approaching foe
    assert yield_gap([foe(must_yield=False)], 10.0) == math.inf
    # but a foe already inside the conflict area blocks everyone
    assert yield_gap([foe(foe_d=-1.0, foe_exit=2.0, must_yield=False)], 10.0) == pytest.approx(19.0)
    # a foe far away (arrives after we cleared + margin) is ignored
    assert yield_gap([foe(foe_d=200.0, foe_exit=203.0)], 10.0) == math.inf
    # ego already inside, or foe has cleared: nothing to yield to
    assert yield_gap([foe(ego_d=-0.5)], 10.0) == math.inf
    assert yield_gap([foe(foe_d=-5.0, foe_exit=-1.0)], 10.0) == math.inf
    assert yield_gap([], 10.0) == math.inf


def test_follower_stopper_regions():
    from udssc_bench.drivers import follower_stopper_speed as fs

    u = 7.5
    assert fs(4.0, 5.0, 5.0, u) == 0.0  # inside Δx1 = 4.5 m: stop
    assert fs(4.875, 6.0, 6.0, u) == pytest.approx(3.0)  # halfway to Δx2 = 5.25: half of v
    assert fs(5.625, 6.0, 6.0, u) == pytest.approx(6.0 + 1.5 * 0.5)  # halfway to Δx3 = 6
    assert fs(50.0, 6.0, 6.0, u) == u
    assert fs(5.625, 20.0, 20.0, u) == pytest.approx(u)  # v = min(v_lead, U)
    # closing in on a slower leader pushes the boundaries out (Δv₋² / 2d)
    assert fs(6.5, 2.0, 6.0, u) < fs(6.5, 6.0, 6.0, u)


def test_pi_with_saturation_follows_its_own_mean_speed():
    from udssc_bench.drivers import PIWithSaturation

    pi = PIWithSaturation(dt_s=0.1)
    for _ in range(400):  # 40 s at 5 m/s with a large gap and an equally fast leader
        cmd = pi.step(gap_m=40.0, v_lead_mps=5.0, v_ego_mps=5.0)
    assert cmd == pytest.approx(5.0 + 1.0, abs=1e-6)  # U + v_catch when the gap ≥ g_u
    assert pi.step(gap_m=1.0, v_lead_mps=3.0, v_ego_mps=5.0) < 5.0  # short gap: toward v_lead


def test_sumo_side_humans_are_the_same_idm_and_carry_the_seeds_noise():
    """SUMO's IDM with our parameters drives like our numpy IDM; SUMO has no noise, so the env
    adds σ·√dt·N(0,1)·dt to each human's speed per step."""
    import udssc_bench

    def speeds(**config):
        env = udssc_bench.make("circle-v0", horizon_steps=600, **config)
        env.reset(seed=3)
        for _ in range(60):
            env.step({"av_0": np.zeros(1)})
        out = env.speeds.copy()
        env.close()
        return out

    ours, sumo = speeds(noise_std=0.0), speeds(noise_std=0.0, human_driver="sumo")
    assert np.allclose(ours, sumo, atol=1e-3)  # one driver model, computed in two places
    even = speeds(noise_std=0.0, human_driver="sumo", jitter_m=0.0)
    assert even.std() < 1e-4  # an even start stays uniform flow without noise
    assert speeds(human_driver="sumo", jitter_m=0.0).std() > 0.02  # the noise breaks it
