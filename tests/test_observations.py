"""Observation types on the real SUMO: every registered env × every type passes PettingZoo's API
test, replays bit for bit, and leaves the dynamics exactly as the default raster does."""

import hashlib

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

import udssc_bench
from udssc_bench.observations import OBSERVATIONS
from udssc_bench.observations.base import FrameHistory

ENVS = list(udssc_bench.ENVS)
TYPES = list(OBSERVATIONS)


def play(env_id, observation, seed, horizon=1200):
    """Obs digests, rewards and final speeds of one episode with seeded random actions."""
    env = udssc_bench.make(env_id, observation=observation, alpha=0.5, horizon_steps=horizon)
    try:
        obs, _ = env.reset(seed=seed)
        space = env.observation_space(env.possible_agents[0])
        rng = np.random.default_rng(seed)
        digests, rewards = [], []
        while env.agents:
            assert all(space.contains(o) for o in obs.values())
            digests.append(hashlib.sha1(np.stack(list(obs.values())).tobytes()).hexdigest())
            obs, r, *_ = env.step({a: rng.uniform(-5, 3, 1).astype(np.float32) for a in env.agents})
            rewards.append(r[next(iter(r))])
        return digests, rewards, env.sim.speeds(env.vehicle_ids).tolist()
    finally:
        env.close()


@pytest.mark.parametrize("env_id", ENVS)
@pytest.mark.parametrize("observation", TYPES)
def test_api(env_id, observation):
    env = udssc_bench.make(env_id, observation=observation, horizon_steps=300, warmup_steps=0)
    try:
        parallel_api_test(env, num_cycles=30)
    finally:
        env.close()


@pytest.mark.parametrize("env_id", ENVS)
def test_every_type_replays_bit_for_bit_and_leaves_the_dynamics_alone(env_id):
    reference = None
    for observation in TYPES:
        d1, r1, v1 = play(env_id, observation, 5)
        d2, r2, v2 = play(env_id, observation, 5)
        assert d1 == d2 and r1 == r2 and v1 == v2, observation  # determinism
        if reference is None:
            reference = (r1, v1)
        assert (r1, v1) == reference, f"{observation} changed the dynamics"


def test_state_vector_means_what_its_card_says(make_env):
    env = make_env("circle-v0", observation="state")
    obs, _ = env.reset(seed=2)
    for _ in range(20):
        obs, _, _, _, infos = env.step({"av_0": np.zeros(1)})
    s = obs["av_0"]
    v, v_lead, gap = env.follow_state()["av_0"]
    assert s[0] == pytest.approx(v, abs=1e-4) == pytest.approx(infos["av_0"]["speed"], abs=1e-4)
    assert s[1] == pytest.approx(gap, abs=1e-3) and s[2] == pytest.approx(v_lead - v, abs=1e-4)
    assert s[4] == 0.0  # a ring has no junction foes
    near = s[5:].reshape(4, 4)
    assert near[:, 3].tolist() == [1.0, 1.0, 1.0, 1.0]  # a dense ring: four neighbours in 25 m
    assert np.all(np.diff(np.hypot(near[:, 0], near[:, 1])) >= -1e-4)  # nearest first
    ahead = near[:, 0]
    leader = ahead[ahead > 0].min()  # centre to centre: the gap plus one body (a chord: ≤)
    assert gap + env.config.vehicle_length_m - 0.5 < leader <= gap + env.config.vehicle_length_m


def test_grid_puts_the_ego_in_the_centre_on_the_road(make_env):
    env = make_env("udssc-v1", observation="grid")
    obs, _ = env.reset(seed=1)
    g = obs["av_0"]
    c = g.shape[0] // 2
    assert g[c, c, 0] == 1.0 and g[c, c, 1] == 1.0  # the ego: on the road, occupying its cell
    assert 0.05 < g[..., 0].mean() < 0.9 and set(np.unique(g[..., 1])) <= {0.0, 1.0}
    assert g[..., 2].max() <= 1.0 and (g[..., 2] <= g[..., 1]).all()  # speed only where occupied


def test_lane_dashes_move_by_the_distance_the_ego_drove(make_env):
    from udssc_bench.raster import MARKING

    env = make_env("udssc-v1", observation="raster-marked", n_agents=8)
    obs, _ = env.reset(seed=1)
    moving = 0
    for _ in range(40):
        obs, _, _, _, infos = env.step({a: np.zeros(1) for a in env.agents})
        for a in env.agents:
            o = obs[a]
            if infos[a]["speed"] > 5.0 and (o[..., -1] == MARKING).sum() > 5:
                assert not np.array_equal(o[..., -1] == MARKING, o[..., -2] == MARKING)
                moving += 1
    assert moving >= 5
    plain = udssc_bench.make("udssc-v1")  # the seed's raster has no dashes
    assert plain.observation_space("av_0") == env.observation_space("av_0")


def test_frame_history_keeps_multi_channel_frames_together():
    h = FrameHistory(n_slots=2, frame_shape=(2, 2, 3), k=2, dtype=np.float32)
    first = np.stack([np.full((2, 2, 3), 1.0), np.full((2, 2, 3), 2.0)])
    h.fill_rows(np.array([0, 1]), first)
    assert h.observation(0)[0, 0].tolist() == [1, 1, 1, 1, 1, 1]
    h.push(np.full((1, 2, 2, 3), 9.0), rows=np.array([1]))
    assert h.observation(1).shape == (2, 2, 6)
    assert h.observation(1)[0, 0].tolist() == [2, 2, 2, 9, 9, 9]  # oldest first, channels kept
    with pytest.raises(RuntimeError, match="fill_rows"):  # left out of the push: stale
        h.observation(0)
    h.fill_rows(np.array([0]), np.full((1, 2, 2, 3), 4.0))
    h.push(np.full((2, 2, 2, 3), 5.0))  # every slot, in order
    assert h.observation(0)[0, 0].tolist() == [4, 4, 4, 5, 5, 5]
    assert h.observation(1)[0, 0].tolist() == [9, 9, 9, 5, 5, 5]
    h.push(np.stack([np.full((2, 2, 3), 6.0), np.full((2, 2, 3), 7.0)]), rows=np.array([1, 0]))
    assert h.observation(0)[0, 0].tolist() == [5, 5, 5, 7, 7, 7]  # rows out of order
    assert h.observation(1)[0, 0].tolist() == [5, 5, 5, 6, 6, 6]
    v = FrameHistory(n_slots=1, frame_shape=(3,), k=1, dtype=np.float32)
    v.push(np.array([[1.0, 2.0, 3.0]]))
    out = v.observation(0)
    out[0] = 7.0
    assert v.observation(0).tolist() == [1.0, 2.0, 3.0]  # a fresh array
