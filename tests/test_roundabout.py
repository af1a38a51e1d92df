"""The UDSSC roundabout merge (udssc-roundabout-v0) in the real SUMO: open traffic from two
entries into the ring, agents that leave at the west exit, Jang's travel-time figures, the same
seed playing the same episode, and the config's validation."""

import pytest
from open_scenes import episode, floor_it_collides

from udssc_bench.config import ConfigError
from udssc_bench.envs.roundabout import RoundaboutConfig
from udssc_bench.sim.roundabout_net import NORTH, WEST

SHORT = {"horizon_steps": 2000, "observation": "state"}


def test_agents_enter_from_both_entries_leave_at_the_west_exit_and_a_seed_replays(make_env):
    env = make_env("udssc-roundabout-v0", alpha=0.5, **SHORT)
    r1, seen, _, left = episode(env, 3)
    assert env.sim_steps == 2000
    assert len(seen) > 2 and seen <= set(env.possible_agents)
    assert "av_0" in left  # the north route: a quarter of the ring, out at the west
    m = env.episode_metrics()
    assert m["trips_completed"] > 5 and m["waiting_at_entries"] < 5
    # Jang's figures: every trip is the approach, part of the ring and the exit (≈ 130–200 m
    # at up to 8 m/s), so between 15 s and a minute on an uncongested ring
    assert 15.0 < m["mean_travel_time_s"] <= m["max_travel_time_s"] < 60.0
    r2, seen2, _, _ = episode(env, 3)
    assert r1 == r2 and seen == seen2
    r3, _, _, _ = episode(env, 4)
    assert r3 != r1


def test_the_routes_are_jangs_and_both_end_at_the_west_exit():
    assert NORTH[0] == "inflow_0" and WEST[0] == "inflow_1"
    assert NORTH[-1] == WEST[-1] == "outflow_1"
    assert set(NORTH[1:-1]) < set(WEST[1:-1]) | {"merge_in_0"}  # north's ring part is west's tail


def test_flooring_it_without_the_guard_collides_and_ends_the_episode(make_env):
    env = make_env("udssc-roundabout-v0", alpha=1.0, **SHORT)
    assert floor_it_collides(env) and env.sim_steps < 2000


def test_bad_config_is_named():
    assert RoundaboutConfig().north_controlled_share == pytest.approx(1 / 3)
    with pytest.raises(ConfigError, match="west_controlled_share=1.5 is outside"):
        RoundaboutConfig(west_controlled_share=1.5)
    with pytest.raises(ConfigError, match="north_inflow_veh_per_h=-1"):
        RoundaboutConfig(north_inflow_veh_per_h=-1.0)
    with pytest.raises(ConfigError, match="human_driver='python'"):
        RoundaboutConfig(human_driver="python")


def test_bench_plays_an_open_scene_whose_agents_come_and_go():
    # the bench's episode feeds the policy only the live agents' observations, and times the
    # raster with any vehicle as the ego once every agent has left
    from udssc_bench.bench import bench_scene

    row = bench_scene(
        "udssc-roundabout-v0", repeats=1, bare_steps=20, horizon_steps=1500, observation="state"
    )
    assert row["env_sim_steps_per_s"] > 0 and row["raster_agent_frames_per_s"] > 0
