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


def test_the_pictures_road_is_the_west_route_and_north_vehicles_join_it_at_their_merge(make_env):
    import numpy as np

    from udssc_bench.evaluation.rollout import zero_policy
    from udssc_bench.plots import record_trace

    env = make_env("udssc-roundabout-v0", horizon_steps=1500, observation="state")
    tr = record_trace(env, zero_policy, seed=3, label="idm", alpha=0.0)
    west_merge, north_merge = tr.road_marks_m
    assert 80 < west_merge < north_merge < 160  # the approach + merge, then 150° of the ring
    assert tr.road_axis_label.startswith("position along the west entry's route")
    x = np.concatenate([x for x, _, _ in tr.road])
    assert x.size > 100 and (x >= 0).all() and x.max() < 260  # the route is ≈ 240 m long
    # position follows speed: a vehicle seen in two samples 1 s apart moved by about its speed
    env.reset(seed=3, options={"alpha": 0.0})
    moved, north_before_merge = [], 0
    while env.agents and env.sim_steps < 1200:
        before = dict(zip(env.vehicle_ids, env.highway_position_m().tolist(), strict=True))
        v0 = dict(zip(env.vehicle_ids, env.speeds.tolist(), strict=True))
        env.step({a: np.zeros(1, np.float32) for a in env.agents})
        roads = dict(zip(env.vehicle_ids, env.sim.road_ids(env.vehicle_ids), strict=True))
        after = dict(zip(env.vehicle_ids, env.highway_position_m().tolist(), strict=True))
        for vid, x1 in after.items():
            if roads[vid] in ("inflow_0", "merge_in_0"):
                north_before_merge += 1
                assert np.isnan(x1)  # on the north entry: not on the drawn road
            elif vid in before and not np.isnan(before[vid]) and not np.isnan(x1):
                moved.append((x1 - before[vid], v0[vid]))
    assert north_before_merge > 0 and len(moved) > 50
    d, v = np.array(moved).T
    assert (d >= -1e-9).all() and np.abs(d - v).mean() < 1.0  # 1 s per env step at ≤ 8 m/s


@pytest.mark.parametrize("kernels", [True, False])
def test_conflicts_are_counted_to_the_agents_that_had_them_while_agents_come_and_go(
    make_env, monkeypatch, kernels
):
    # the roster changes in the SUMO step between an agent's conflict test and its count: the
    # count must go to the slots of the agents tested (once it went to the new roster's, which
    # the compiled kernel wrote out of bounds with, and numpy refused)
    import numpy as np

    import udssc_bench.rewards

    if not kernels:
        monkeypatch.setattr(udssc_bench.rewards, "conflicts_into_kernel", lambda: None)
    env = make_env("udssc-roundabout-v0", alpha=0.7, **SHORT)
    env.reset(seed=11)  # a seed with a conflict and no collision in the short episode
    costs, left, entered, alive = 0.0, 0, 0, set(env.agents)
    while env.agents:
        _, _, term, _, infos = env.step({a: np.zeros(1, np.float32) for a in env.agents})
        costs += sum(i["cost"] - 10.0 * bool(i["n_collisions"]) for i in infos.values())
        left += sum(t and bool(infos[a].get("left_city")) for a, t in term.items())
        entered += len(set(env.agents) - alive)
        alive |= set(env.agents)
    m = env.episode_metrics()
    assert left > 2 and entered > 2  # the roster changed, both ways
    assert m["conflict_agent_s"] > 0  # a sluggish IDM (a = 0.3·a₀) closes in now and then
    assert costs == pytest.approx(m["conflict_agent_s"])  # every conflict second went to an agent
