"""The city with open traffic on the real SUMO: gates, agents that enter and leave."""

import warnings

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

import udssc_bench
from udssc_bench.config import ConfigError
from udssc_bench.envs.city_traffic import GATES
from udssc_bench.evaluation.rollout import run_episode, zero_policy
from udssc_bench.raster import EGO
from udssc_bench.wrappers import pad_agents

OPEN = {"traffic": "open", "noise_std": 0.0}  # the life-cycle seeds below: noise-free humans


def test_config_checks_the_traffic_mode():
    with pytest.raises(ConfigError, match="closed, open"):
        udssc_bench.make("udssc-v1", traffic="opn")
    with pytest.raises(ConfigError, match="inflow_veh_per_h"):
        udssc_bench.make("udssc-v1", traffic="open", inflow_veh_per_h=-1.0)


def test_parallel_api_without_warnings(make_env):
    env = make_env("udssc-v1", horizon_steps=1200, **OPEN)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        parallel_api_test(env, num_cycles=200)
    assert [str(w.message) for w in caught] == []


def test_agents_enter_and_leave_once_and_the_dicts_follow(make_env):
    env = make_env("udssc-v1", alpha=0.7, **OPEN)
    obs, infos = env.reset(seed=3)
    assert env.agents == ["av_0"] and set(obs) == {"av_0"}
    live, finished, entered_at, left = {"av_0"}, set(), {}, []
    while env.agents:
        acts = {a: np.full(1, 0.5, np.float32) for a in env.agents}
        obs, rew, term, trunc, infos = env.step(acts)
        new = set(rew) - live
        assert not new & finished, "an agent id came back"
        for a in new:
            entered_at[a] = env.sim_steps
            # a newcomer has not acted yet: it drives plain IDM
            assert infos[a]["a_plus"] == 0.0 and infos[a]["a"] == infos[a]["a0"]
            # its history starts full with its first frame, which shows it (the ego)
            o = obs[a]
            assert all(np.array_equal(o[..., 0], o[..., k]) for k in range(1, 5))
            assert (o[..., -1] == EGO).sum() > 20
        live |= new
        for d in (obs, rew, term, trunc, infos):
            assert set(d) == live
        for a in live:
            if infos[a]["left_city"]:
                assert term[a] and not trunc[a]
                left.append(a)
        done = {a for a in live if term[a] or trunc[a]}
        finished |= done
        live -= done
        assert set(env.agents) == live
    assert finished == set(env.possible_agents)
    assert sorted(entered_at) == ["av_1", "av_2", "av_3"]
    assert all(0 < t < env.config.horizon_steps for t in entered_at.values())
    assert len(left) >= 2 and env.sim_steps == env.config.horizon_steps


def test_with_no_agent_left_the_step_runs_on_to_the_horizon(make_env):
    env = make_env("udssc-v1", n_agents=1, **OPEN)
    res = run_episode(env, zero_policy, seed=0)
    assert res.sim_steps == env.config.horizon_steps
    assert res.env_steps < env.config.horizon_steps // env.config.sim_steps_per_action


def test_vehicles_come_in_at_the_gates_and_leave_without_gridlock(make_env):
    env = make_env("udssc-v1", **OPEN)
    env.reset(seed=1)
    start = set(env.vehicle_ids)
    counts, standing, seen = [], [], set()
    while env.agents:
        _, _, _, _, infos = env.step({a: np.zeros(1, np.float32) for a in env.agents})
        ids = env.vehicle_ids
        seen |= set(ids)
        counts.append(len(ids))
        standing.append(float((env.view.speeds < 0.1).mean()))
    inflow = {v for v in seen if v.startswith("in_")}
    queued = int(env._arrivals[: env.view.clock].sum())  # noqa: SLF001 - the seeded schedule
    pending = [v for v in env.sim.pending_ids() if v.startswith("in_")]
    assert 30 < queued < 80  # 600 veh/h over 310 s: 52 expected
    assert len(inflow) + len(pending) == queued
    assert start - set(env.vehicle_ids), "nobody of the first vehicles left"
    assert env.teleports == 0 and np.mean(standing) < 0.3
    assert 30 <= np.mean(counts) <= 100
    assert next(iter(infos.values()))["vehicles_in_city"] == len(env.vehicle_ids)


def test_agents_enter_at_a_gate(make_env):
    env = make_env("udssc-v1", **OPEN)
    env.reset(seed=2)
    import libsumo

    assert libsumo.vehicle.getRoute("av_0")[0] in GATES
    assert libsumo.vehicle.getRoute("av_0")[-1] in GATES


def test_open_episode_is_deterministic_and_seeds_differ(make_env):
    env = make_env("udssc-v1", alpha=0.5, horizon_steps=1500, **OPEN)

    def episode(seed):
        obs, _ = env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        trace, rewards = [sorted(obs)], []
        digest = [obs[a].sum(dtype=np.int64) for a in sorted(obs)]
        while env.agents:
            obs, r, *_ = env.step({a: rng.uniform(-5, 3, 1) for a in env.agents})
            trace.append(sorted(obs))
            digest += [obs[a].sum(dtype=np.int64) for a in sorted(obs)]
            rewards.append(next(iter(r.values())))
        return trace, np.array(digest), np.array(rewards), list(env.vehicle_ids)

    a, b, c = episode(11), episode(11), episode(12)
    assert a[0] == b[0] and a[3] == b[3]
    assert np.array_equal(a[1], b[1]) and np.array_equal(a[2], b[2])
    assert not np.array_equal(a[2], c[2])


def test_reset_after_an_open_episode_and_after_close(make_env):
    env = make_env("udssc-v1", horizon_steps=200, **OPEN)
    first, _ = env.reset(seed=5)
    ids = env.vehicle_ids
    while env.agents:
        env.step({a: np.zeros(1) for a in env.agents})
    assert env.vehicle_ids != ids  # vehicles came and went
    again, _ = env.reset(seed=5)
    assert env.agents == ["av_0"] and env.vehicle_ids == ids
    assert np.array_equal(first["av_0"], again["av_0"])
    env.close()
    third, _ = env.reset(seed=5)
    assert np.array_equal(first["av_0"], third["av_0"])


def test_pad_agents_shows_every_agent_all_episode(make_env):
    env = pad_agents(make_env("udssc-v1", horizon_steps=1500, **OPEN))
    obs, infos = env.reset(seed=3)
    assert set(obs) == set(env.possible_agents) == set(env.agents)
    assert infos["av_1"]["present"] is False and not obs["av_1"].any()
    appeared, absent_before = False, {a: not infos[a]["present"] for a in env.possible_agents}
    while env.agents:
        obs, rew, term, trunc, infos = env.step({a: np.zeros(1) for a in env.possible_agents})
        assert set(obs) == set(rew) == set(term) == set(env.possible_agents)
        appeared |= infos["av_1"]["present"] and bool(obs["av_1"].any())
        for a in env.possible_agents:
            if not infos[a]["present"]:
                assert not obs[a].any()
                if absent_before[a]:  # (the step an agent leaves still pays it that step)
                    assert rew[a] == 0.0
            absent_before[a] = not infos[a]["present"]
    assert appeared and all(term[a] or trunc[a] for a in env.possible_agents)


def test_supersuit_vector_env_on_open_traffic():
    import supersuit as ss

    env = pad_agents(udssc_bench.make("udssc-v1", horizon_steps=300, **OPEN))
    vec = ss.pettingzoo_env_to_vec_env_v1(env)
    vec = ss.concat_vec_envs_v1(vec, 2, num_cpus=2, base_class="gymnasium")
    try:
        obs, _ = vec.reset(seed=0)
        assert obs.shape == (8, 100, 100, 5)
        assert obs[0].any() and not obs[1:4].any()  # av_0 is in, av_1…3 are not yet
        ends = 0
        for _ in range(35):  # past the end of the first episodes: the vector env resets them
            obs, rew, term, trunc, _ = vec.step(np.zeros((8, 1), np.float32))
            assert obs.shape == (8, 100, 100, 5) and np.isfinite(rew).all()
            ends += int((term | trunc).all())
        assert ends == 1
    finally:
        vec.close()
