"""The city's layout options (junction control, routes, agent placement), the headroom map's
arithmetic, and the jam-absorption reference's view of the queue ahead.

Pure logic first (no SUMO), then the real networks and SUMO's own view of the routes."""

import math
import re

import numpy as np
import pytest

from udssc_bench.config import ConfigError
from udssc_bench.envs.city_routes import choose_places, loop_offsets, loop_route, spaced
from udssc_bench.envs.udssc import UDSSCConfig
from udssc_bench.headroom import METRICS, best_u, cell, csv_rows, paired, summarise

LOOP = ("a", "b", "c")
LENGTHS = {"a": 10.0, "b": 20.0, "c": 30.0, "x": 5.0}


def test_loop_route_starts_at_the_vehicle_and_covers_the_distance():
    route = loop_route(LOOP, "b", LENGTHS, 125.0)
    assert route[:4] == ["b", "c", "a", "b"]
    assert sum(LENGTHS[e] for e in route) >= 125.0 + 60.0  # a spare lap
    assert loop_offsets(LOOP, LENGTHS) == {"a": 0.0, "b": 10.0, "c": 30.0}


def test_spaced_picks_every_kth_vehicle_along_the_loop():
    arc = np.array([50.0, 10.0, 40.0, 0.0, 30.0, 20.0, 60.0, 70.0])
    picks = spaced(arc, 4)  # in loop order: 3, 1, 5, 4, 2, 0, 6, 7 → every second
    assert picks == sorted([3, 5, 2, 6])
    assert spaced(arc, 8) == list(range(8))


def test_choose_places_keeps_loop_vehicles_on_the_loop():
    slots = [(e, 0, float(p)) for e in ("a", "b", "c", "x") for p in range(10)]
    rng = np.random.default_rng(0)
    places, looping = choose_places(rng, slots, LOOP, 12, "mix", 0.5)
    assert sum(looping) == 6 and all(places[i][0] in LOOP for i in range(12) if looping[i])
    assert len(set(places)) == 12
    places, looping = choose_places(np.random.default_rng(0), slots, LOOP, 12, "random", 0.5)
    expect = np.random.default_rng(0).choice(len(slots), size=12, replace=False)
    assert places == [slots[s] for s in expect] and not any(looping)  # udssc-v1's one draw
    with pytest.raises(ValueError, match="do not fit on the loop"):
        choose_places(rng, slots, LOOP, 31, "loop", 0.5)


def test_layout_config_errors_name_the_fix():
    with pytest.raises(ConfigError, match="junctions='roundabout': choose one of allway"):
        UDSSCConfig(junctions="roundabout")
    with pytest.raises(ConfigError, match="spreads agents along the loop"):
        UDSSCConfig(agent_placement="spaced")
    with pytest.raises(ConfigError, match="use routes='random'"):
        UDSSCConfig(traffic="open", routes="loop")
    with pytest.raises(ConfigError, match="loop_share=1.5"):
        UDSSCConfig(loop_share=1.5)
    with pytest.raises(ConfigError, match="more than the 3 vehicles on the loop"):
        UDSSCConfig(routes="mix", loop_share=0.05, n_agents=4, agent_placement="spaced")


def test_headroom_arithmetic():
    assert best_u({3.0: [1.0, 2.0], 6.0: [5.0, 5.0], 8.0: [5.0, 5.0]}, [1.0, 1.0]) == 6.0
    p = paired([11.0, 12.0, 13.0], [10.0, 10.0, 10.0])
    assert p["diff"] == pytest.approx(2.0) and p["gain"] == pytest.approx(0.2)
    lo, hi = p["diff_ci95"]  # differences 1, 2, 3: 2 ± t(0.975, 2)·1/√3
    assert (lo, hi) == pytest.approx((2 - 4.303 / math.sqrt(3), 2 + 4.303 / math.sqrt(3)))
    episodes = [
        {
            "return": r,
            "collided": False,
            "conflict": 0.0,
            **dict.fromkeys(METRICS, 1.0),
        }
        for r in (1.0, 3.0)
    ]
    s = summarise(episodes)
    assert s["return"] == 2.0 and s["returns"] == [1.0, 3.0] and s["mean_speed_mps"] == 1.0
    rec = {
        "cell": cell(junctions="priority").name,
        "fs_u_mps": 6.0,
        "policies": {"idm": s, "followerstopper": {**s, **p}},
    }
    rows = csv_rows([rec])
    assert [r[1] for r in rows] == ["idm", "followerstopper"] and rows[1][2] == 6.0
    assert rows[0][0] == "junctions=priority" and math.isnan(rows[0][5])


# On the real networks and SUMO ------------------------------------------------------------------
@pytest.mark.parametrize(
    "junctions, sumo_type",
    [
        ("allway", "allway_stop"),
        ("stop", "priority_stop"),
        ("priority", "priority"),
        ("signals", "traffic_light"),
        ("actuated", "traffic_light"),
    ],
)
def test_junction_variants_are_built_as_asked(junctions, sumo_type):
    import sumolib

    from udssc_bench.sim.udssc_net import udssc_net

    path = udssc_net(junctions)
    net = sumolib.net.readNet(str(path))
    types = {n.getID(): n.getType() for n in net.getNodes()}
    assert {types[f"n_i{k}"] for k in range(1, 10)} == {sumo_type}
    assert types["n_r1"] == "priority"  # roundabouts keep priority in every variant
    programs = set(re.findall(r'<tlLogic [^>]*type="(\w+)"', path.read_text()))
    assert programs == {"signals": {"static"}, "actuated": {"actuated"}}.get(junctions, set())


def test_loop_vehicles_drive_the_loop_and_spaced_agents_spread(make_env):
    from udssc_bench.sim.udssc_net import CITY_LOOP

    env = make_env(
        "udssc-v1",
        junctions="priority",
        routes="loop",
        agent_placement="spaced",
        observation="state",
        warmup_steps=0,
    )
    env.reset(seed=2)
    api = env.sim.api
    for vid in env.vehicle_ids:
        assert set(api.vehicle.getRoute(vid)) == set(CITY_LOOP)
    lengths = {e: api.lane.getLength(f"{e}_0") for e in CITY_LOOP}
    offsets = loop_offsets(CITY_LOOP, lengths)
    lap = sum(lengths.values())
    arc = sorted(
        offsets[api.vehicle.getRoadID(a)] + api.vehicle.getLanePosition(a) for a in env.agents
    )
    gaps = np.diff(arc + [arc[0] + lap])
    assert gaps.min() > 0.1 * lap  # four agents, none bunched (even spacing by vehicle order)


def test_queue_ahead_reads_sumos_leaders(make_env):
    env = make_env("udssc-v1", junctions="allway", routes="loop", observation="state")
    env.reset(seed=0)
    seen_queue = 0
    for _ in range(30):
        env.step({a: np.zeros(1) for a in env.agents})
        queues = env.queue_ahead(150.0)
        for a in env.agents:
            chain = env.sim.leader_chain(a, 150.0, 15, env.config.idm_s0_m, 5.0)
            lead = env.sim.api.vehicle.getLeader(a, 150.0)
            if lead and lead[0]:
                assert chain[0] == (lead[0], pytest.approx(lead[1] + env.config.idm_s0_m))
            assert all(d1 < d2 for (_, d1), (_, d2) in zip(chain, chain[1:], strict=False))
            tail, n = queues[a]
            slow = [d for vid, d in chain if env.sim.api.vehicle.getSpeed(vid) < 1.0]
            assert (tail, n > 0) == ((slow[0], True) if slow else (math.inf, False))
            seen_queue += n > 0
    assert seen_queue > 10  # all-way stops on the loop: queues ahead are common
