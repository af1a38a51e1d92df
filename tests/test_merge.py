"""Flow's on-ramp merge (merge-v0) in the real SUMO: open traffic where agents enter on the
highway and leave at its end, the same seed plays the same episode, the scene's own figures,
the layouts' config and its validation."""

import pytest
from open_scenes import episode, floor_it_collides

from udssc_bench.config import ConfigError
from udssc_bench.envs.merge import LAYOUTS, MergeConfig

SHORT = {"horizon_steps": 1200, "observation": "state"}


def test_agents_enter_on_the_highway_leave_at_its_end_and_a_seed_replays(make_env):
    env = make_env("merge-v0", alpha=0.5, **SHORT)
    r1, seen, infos, left = episode(env, 3)
    assert env.sim_steps == 1200
    assert len(seen) > 1 and seen <= set(env.possible_agents)  # more than av_0 entered
    assert "av_0" in left  # av_0 drove the 700 m and left
    last = next(iter(infos.values())) if infos else None
    if last is not None:
        assert last["trips_completed"] > 0 and last["mean_travel_time_s"] > 0
    r2, seen2, _, _ = episode(env, 3)
    assert r1 == r2 and seen == seen2
    r3, _, _, _ = episode(env, 4)
    assert r3 != r1


def test_the_scenes_own_figures_are_in_the_episode_metrics(make_env):
    env = make_env("merge-v0", **SHORT)
    episode(env, 0)
    m = env.episode_metrics()
    assert m["outflow_veh_per_h"] > 1000  # the highway carries its inflow
    assert m["waiting_at_entries"] < 20 and m["mean_speed_mps"] > 5.0
    assert m["trips_completed"] > 10 and 20.0 < m["mean_travel_time_s"] < 200.0


def test_flooring_it_without_the_guard_collides_and_ends_the_episode(make_env):
    env = make_env("merge-v0", alpha=1.0, **SHORT)
    assert floor_it_collides(env) and env.sim_steps < 1200


def test_the_layouts_and_bad_config_are_named():
    assert MergeConfig(**LAYOUTS["merge2"]).controlled_share == pytest.approx(1 / 3)
    with pytest.raises(ConfigError, match="controlled_share=1.5 is outside"):
        MergeConfig(controlled_share=1.5)
    with pytest.raises(ConfigError, match="ramp_inflow_veh_per_h=-1"):
        MergeConfig(ramp_inflow_veh_per_h=-1.0)
    with pytest.raises(ConfigError, match="human_driver='python'"):
        MergeConfig(human_driver="python")
