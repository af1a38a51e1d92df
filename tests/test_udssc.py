"""udssc-v0 (experimental): configuration, placement and per-agent rasters on the real SUMO."""

import warnings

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


def test_make_warns_that_it_is_experimental(make_env):
    with pytest.warns(UserWarning, match="experimental"):
        make_env("udssc-v0")


def test_agents_get_their_own_rasters_and_every_vehicle_is_placed(make_env):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = make_env("udssc-v0", n_agents=4, warmup_steps=0, sumo_guard=True)
    obs, infos = env.reset(seed=1)
    assert env.agents == ["av_0", "av_1", "av_2", "av_3"]
    assert len(env.vehicle_ids) == 60
    views = [obs[a][..., -1] for a in env.agents]
    assert all((v == EGO).any() for v in views)
    assert len({v.tobytes() for v in views}) == 4  # four different places, four different views
    obs, rewards, *_, infos = env.step({a: np.zeros(1) for a in env.agents})
    assert set(rewards) == set(env.possible_agents) and len(set(rewards.values())) == 1
    assert "throughput_veh_per_h" in infos["av_0"]
