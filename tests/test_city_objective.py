"""The city's v1 objective on the real SUMO: reward terms, collision scope, metrics, v0 kept."""

import numpy as np
import pytest

import udssc_bench
from udssc_bench.evaluation.rollout import run_episode, zero_policy


def idm(env_id, seed, **config):
    """One IDM episode in a fresh env, closed after (one live SUMO per process)."""
    env = udssc_bench.make(env_id, **config)
    try:
        return run_episode(env, zero_policy, seed, alpha=0.0)
    finally:
        env.close()


def test_reward_terms_add_up_to_the_reward_and_name_the_collision(make_env):
    env = make_env("circle-v0", alpha=1.0, reward="flow")
    env.reset(seed=0)
    while env.agents:
        _, r, term, _, infos = env.step({"av_0": np.array([3.0])})  # floor it into a crash
        terms = {k: v for k, v in infos["av_0"].items() if k.startswith("reward_")}
        assert set(terms) == {
            "reward_speed",
            "reward_dispersion",
            "reward_conflict",
            "reward_collision",
        }
        assert sum(terms.values()) == pytest.approx(r["av_0"], abs=1e-12)
    assert term["av_0"] and terms["reward_collision"] == env.config.collision_penalty
    assert terms["reward_conflict"] < 0  # it closed on its leader before it hit it


def test_v1_with_v0_settings_is_v0_bit_for_bit():
    v0 = idm("udssc-v0", 0)
    v1 = idm("udssc-v1", 0, reward="seed", collision_scope="any", noise_std=0.0)
    assert v0.episode_return == v1.episode_return == pytest.approx(-477.8134, abs=1e-4)
    flow = idm("udssc-v1", 0, noise_std=0.0)
    assert flow.metrics["mean_speed_mps"] == v0.metrics["mean_speed_mps"]  # same dynamics
    assert flow.episode_return > 0
    noisy = idm("udssc-v1", 0)  # the seed's human noise: another episode, the same city
    assert noisy.metrics["mean_speed_mps"] != flow.metrics["mean_speed_mps"]
    assert abs(noisy.episode_return / flow.episode_return - 1) < 0.1


def test_humans_touching_in_a_junction_no_longer_end_the_city_episode():
    # Seed 5: SUMO's junction model lets two humans touch inside an all-way stop at step 2812.
    v0 = idm("udssc-v0", 5)
    assert v0.collided and v0.sim_steps == 2812
    assert not {v0.collisions[0]["collider"], v0.collisions[0]["victim"]} & {"av_0", "av_1"}
    v1 = idm("udssc-v1", 5, noise_std=0.0)  # the same dynamics as v0, v1's collision rule
    assert not v1.collided and v1.sim_steps == 3000 and v1.metrics["human_contacts"] == 1


def test_city_metrics_in_infos(make_env):
    env = make_env("udssc-v1", horizon_steps=600)
    env.reset(seed=1)
    while env.agents:
        *_, infos = env.step({a: np.zeros(1) for a in env.agents})
    m = infos["av_0"]
    assert m["throughput_veh_per_h"] > 5000 and 0 < m["mean_speed_mps"] < 15
    assert 0 < m["delay_veh_s"] < 60 * 60  # vehicle-seconds below 1.5 m/s, 60 vehicles, 60 s
    assert "trips_completed" not in m  # closed city: no trips


def test_open_traffic_metrics_count_waiting_vehicles_and_trips(make_env):
    env = make_env("udssc-v1", traffic="open", inflow_veh_per_h=1800.0, horizon_steps=1500)
    env.reset(seed=2)
    waiting = []
    while env.agents:
        *_, infos = env.step({a: np.zeros(1) for a in env.agents})
        m = next(iter(infos.values()))
        assert m["waiting_at_gates"] == len(env.sim.pending_ids())
        waiting.append(m["waiting_at_gates"])
    assert max(waiting) > 0  # 1800 veh/h fills the gates at times
    assert m["trips_completed"] > 5 and 10 < m["mean_travel_time_s"] < 400
