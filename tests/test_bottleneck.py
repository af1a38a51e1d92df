"""Flow's bottleneck (bottleneck-v0) in the real SUMO: open traffic through the two zipper lane
drops (4 → 2 → 1 lanes), agents that leave at the road's end, the outflow in the episode
metrics, the same seed playing the same episode, and the config's validation."""

import pytest
from open_scenes import episode

from udssc_bench.config import ConfigError
from udssc_bench.envs.bottleneck import BottleneckConfig
from udssc_bench.sim.bottleneck_net import SECTIONS

SHORT = {"horizon_steps": 1500, "observation": "state"}


def test_the_road_drops_from_four_lanes_to_one_through_zippers(make_env):
    assert [lanes for _, _, lanes in SECTIONS] == [4, 4, 4, 2, 1]
    env = make_env("bottleneck-v0", **SHORT)
    r1, seen, _, left = episode(env, 2)
    assert env.sim_steps == 1500 and len(seen) > 2 and "av_0" in left  # through both drops
    m = env.episode_metrics()
    # the single lane carries at most one vehicle per ~1.5 s: well below the 1900 veh/h inflow
    assert 300 < m["outflow_veh_per_h"] < 1900 and m["trips_completed"] > 10
    assert 40.0 < m["mean_travel_time_s"] < 300.0  # 985 m at up to 23 m/s, queueing included
    r2, seen2, _, _ = episode(env, 2)
    assert r1 == r2 and seen == seen2
    assert episode(env, 3)[0] != r1


def test_bad_config_is_named():
    assert BottleneckConfig().controlled_share == pytest.approx(0.1)
    with pytest.raises(ConfigError, match="controlled_share=2.0 is outside"):
        BottleneckConfig(controlled_share=2.0)
    with pytest.raises(ConfigError, match="inflow_veh_per_h=-5"):
        BottleneckConfig(inflow_veh_per_h=-5.0)
    with pytest.raises(ConfigError, match="human_driver='python'"):
        BottleneckConfig(human_driver="python")
