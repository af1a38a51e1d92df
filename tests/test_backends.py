"""Several envs in one process: libsumo for the first, TraCI for the others (real SUMO both)."""

import warnings

import numpy as np
import pytest
from pettingzoo.test import parallel_seed_test

import udssc_bench
from udssc_bench.sim.connection import SumoBusyError

SHORT = {"horizon_steps": 400}


def episode(env, seed):
    """Rewards and observations of one episode with seeded random actions."""
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    rewards, frames = [], [np.stack(list(obs.values()))]
    while env.agents:
        obs, r, *_ = env.step({a: rng.uniform(-5, 3, 1).astype(np.float32) for a in env.agents})
        rewards.append(r[next(iter(r))])
        frames.append(np.stack(list(obs.values())))
    return np.array(rewards), np.concatenate(frames)


@pytest.mark.parametrize(
    "env_id, extra",
    [("circle-v0", {}), ("cross-v0", {}), ("udssc-v1", {}), ("udssc-v1", {"traffic": "open"})],
)
def test_libsumo_and_traci_give_the_same_episode_bit_for_bit(env_id, extra):
    results = {}
    for backend in ("libsumo", "traci"):
        env = udssc_bench.make(env_id, sumo_backend=backend, alpha=0.5, **SHORT, **extra)
        try:
            results[backend] = episode(env, 4)
            assert env.sim.using == backend
        finally:
            env.close()
    (ra, oa), (rb, ob) = results.values()
    assert np.array_equal(ra, rb) and np.array_equal(oa, ob)


@pytest.mark.parametrize("env_id", list(udssc_bench.ENVS))
def test_pettingzoos_seed_test(env_id):
    made = []

    def env_fn():
        made.append(udssc_bench.make(env_id, **SHORT))
        return made[-1]

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # the one-time TraCI notice
        parallel_seed_test(env_fn, num_cycles=60)
    assert {e.sim.using for e in made} == {"libsumo", "traci"}
    for e in made:
        e.close()


def test_two_envs_stepped_alternately_match_each_alone(monkeypatch):
    from udssc_bench.sim import connection

    alone = []
    for seed in (1, 2):
        env = udssc_bench.make("cross-v0", alpha=0.5, **SHORT)
        alone.append(episode(env, seed)[0])
        env.close()
    a = udssc_bench.make("cross-v0", alpha=0.5, **SHORT)
    b = udssc_bench.make("cross-v0", alpha=0.5, **SHORT)
    a.reset(seed=1)
    monkeypatch.setattr(connection, "_traci_warned", False)
    with pytest.warns(RuntimeWarning, match="through TraCI.*One env per process keeps libsumo"):
        b.reset(seed=2)
    assert (a.sim.using, b.sim.using) == ("libsumo", "traci")
    ra, rb = [], []
    rng_a, rng_b = np.random.default_rng(1), np.random.default_rng(2)
    while a.agents or b.agents:  # interleaved, one step each
        for env, rng, out in ((a, rng_a, ra), (b, rng_b, rb)):
            if env.agents:
                _, r, *_ = env.step(
                    {x: rng.uniform(-5, 3, 1).astype(np.float32) for x in env.agents}
                )
                out.append(r[next(iter(r))])
    assert np.array_equal(ra, alone[0]) and np.array_equal(rb, alone[1])
    a.close()
    b.close()


def test_asking_for_libsumo_twice_still_explains(make_env):
    make_env("circle-v0", sumo_backend="libsumo").reset(seed=0)
    with pytest.raises(SumoBusyError, match="backend='auto' or 'traci'"):
        make_env("circle-v0", sumo_backend="libsumo").reset(seed=0)


def test_supersuit_with_one_cpu_and_two_copies():
    import supersuit as ss

    env = udssc_bench.make("circle-v0", **SHORT)
    vec = ss.pettingzoo_env_to_vec_env_v1(env)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        vec = ss.concat_vec_envs_v1(vec, 2, num_cpus=1, base_class="gymnasium")
        try:
            obs, _ = vec.reset(seed=0)
            for _ in range(5):
                obs, rew, *_ = vec.step(np.zeros((2, 1), np.float32))
            assert obs.shape == (2, 100, 100, 5) and np.isfinite(rew).all()
            assert rew[0] != rew[1]  # two copies, two seeds, two simulations
        finally:
            vec.close()
