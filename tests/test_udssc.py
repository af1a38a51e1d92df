"""The city (udssc-v1): configuration, placement and per-agent rasters on the real SUMO."""

import numpy as np
import pytest

from udssc_bench.config import ConfigError
from udssc_bench.envs.udssc import UDSSCConfig
from udssc_bench.raster import EGO


def test_config_derives_humans_and_refuses_more_agents_than_vehicles():
    cfg = UDSSCConfig()
    assert (cfg.n_vehicles_total, cfg.n_agents, cfg.n_humans) == (60, 4, 56)
    assert UDSSCConfig(n_agents=60).n_humans == 0
    with pytest.raises(ConfigError, match="more than the 60 vehicles"):
        UDSSCConfig(n_agents=61)
    with pytest.raises(ConfigError, match="contradicts"):
        UDSSCConfig(n_humans=10)


def test_agents_get_their_own_rasters_and_every_vehicle_is_placed(make_env):
    env = make_env("udssc-v1", n_agents=4, warmup_steps=0)
    obs, infos = env.reset(seed=1)
    assert env.agents == ["av_0", "av_1", "av_2", "av_3"]
    assert len(env.vehicle_ids) == 60
    views = [obs[a][..., -1] for a in env.agents]
    assert all((v == EGO).any() for v in views)
    assert len({v.tobytes() for v in views}) == 4  # four different places, four different views
    obs, rewards, *_, infos = env.step({a: np.zeros(1) for a in env.agents})
    assert set(rewards) == set(env.possible_agents) and len(set(rewards.values())) == 1
    assert "throughput_veh_per_h" in infos["av_0"]


def test_idm_city_keeps_moving_without_teleports(make_env):
    env = make_env("udssc-v1")
    env.reset(seed=1)
    stopped = []
    while env.agents:
        _, _, term, _, infos = env.step({a: np.zeros(1) for a in env.agents})
        stopped.append(float((env.sim.speeds(env.vehicle_ids) < 0.1).mean()))
    assert not any(term.values()) and infos["av_0"]["teleports"] == 0
    assert np.mean(stopped) < 0.25 and np.mean(stopped[-50:]) < 0.25  # no gridlock
    assert infos["av_0"]["throughput_veh_per_h"] > 5000


def test_raster_shows_the_roundabout_when_the_agent_is_in_it(make_env):
    from udssc_bench.raster import BACKGROUND, ROAD

    centre, radius = np.array([36.0, 37.2]), 21.2  # SW roundabout (reference geometry)
    env = make_env("udssc-v1", n_agents=8)
    obs, _ = env.reset(seed=0)
    seen = 0
    for _ in range(200):
        ids, _, centres, _, heading = env.vehicle_states()
        for agent in env.agents:
            i = ids.index(agent)
            if abs(np.linalg.norm(centres[i] - centre) - radius) > 2.0:
                continue  # not on the ring
            img = obs[agent][..., -1]
            ras = env.rasterizer
            u, v = np.round(ras.to_pixel(centres[i], heading[i], centre)).astype(int)
            assert img[v, u] == BACKGROUND  # the island in the middle
            ring = centre + radius * np.array(
                [[np.cos(t), np.sin(t)] for t in np.linspace(0, 6.28, 24)]
            )
            px = np.round(ras.to_pixel(centres[i], heading[i], ring)).astype(int)
            inside = [
                (x, y)
                for x, y in px
                if 0 <= x < 100 and 0 <= y < 100 and (x - 49.5) ** 2 + (y - 49.5) ** 2 < 45**2
            ]
            near_road = [
                (img[max(y - 3, 0) : y + 4, max(x - 3, 0) : x + 4] != BACKGROUND).any()
                for x, y in inside
            ]
            assert np.mean(near_road) > 0.9  # the ring (± 1.5 m: it is not a perfect circle)
            assert (img == ROAD).any()
            seen += 1
        if seen >= 3:
            break
        obs, *_ = env.step({a: np.zeros(1) for a in env.agents})
    assert seen >= 3, "no agent drove through the SW roundabout in 200 s"
