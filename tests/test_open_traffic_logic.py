"""Pure logic of open traffic (no SUMO): roster bookkeeping, routes, seeded arrivals."""

import numpy as np
import pytest

from udssc_bench.envs.actions import ActionError, parse_actions
from udssc_bench.envs.city_traffic import (
    AGENT_WINDOW,
    agent_entry_steps,
    arrivals,
    shortest_path,
    trip,
)
from udssc_bench.envs.roster import Roster

# a small directed graph: a square a→b→c→d→a with a shortcut b→d and a long edge c→a
SUCC = {"a": ("b",), "b": ("c", "d"), "c": ("a", "d"), "d": ("a",)}
LENGTH = {"a": 10.0, "b": 10.0, "c": 10.0, "d": 30.0}


def test_roster_keeps_order_appends_newcomers_and_reports_agents():
    r = Roster(["av_0", "av_1", "av_2"], ["h0", "av_1", "h1"])
    assert r.agents == ["av_1"] and r.agent_idx.tolist() == [1] and r.agent_slots.tolist() == [1]
    entered, left = r.update(departed=("av_0", "h2"), arrived=("h0",))
    assert r.ids == ["av_1", "h1", "av_0", "h2"]
    assert entered == ["av_0"] and left == []
    assert r.agents == ["av_0", "av_1"]  # slot order, not arrival order
    assert r.agent_idx.tolist() == [2, 0] and r.agent_slots.tolist() == [0, 1]
    entered, left = r.update(departed=(), arrived=("av_1",))
    assert left == ["av_1"] and r.agents == ["av_0"] and r.index == {"h1": 0, "av_0": 1, "h2": 2}


def test_shortest_path_takes_the_shorter_branch():
    assert shortest_path(SUCC, LENGTH, "a", "a") == ["a"]
    assert shortest_path(SUCC, LENGTH, "a", "d") == ["a", "b", "d"]
    assert shortest_path(SUCC, LENGTH, "c", "b") == ["c", "a", "b"]
    with pytest.raises(ValueError, match="cannot be reached"):
        shortest_path({"a": (), "b": ()}, LENGTH, "a", "b")


def test_trips_are_connected_and_end_at_another_gate():
    rng = np.random.default_rng(0)
    for _ in range(50):
        route = trip(rng, SUCC, LENGTH, "a", gates=("a", "c"))
        assert route[0] == "a" and route[-1] == "c"
        assert all(b in SUCC[a] for a, b in zip(route, route[1:], strict=False))


def test_arrivals_are_seeded_with_the_asked_rate():
    a = arrivals(np.random.default_rng(1), 200_000, 4, 720.0, 0.1)
    assert a.shape == (200_000, 4)
    per_h = a.sum() / (200_000 * 0.1 / 3600)
    assert abs(per_h - 720.0) < 720.0 * 0.05
    assert np.array_equal(a, arrivals(np.random.default_rng(1), 200_000, 4, 720.0, 0.1))
    with pytest.raises(ValueError, match="more than one vehicle"):
        arrivals(np.random.default_rng(1), 10, 1, 1e6, 0.1)


def test_agent_entry_steps_start_at_zero_and_stay_in_the_window():
    steps = agent_entry_steps(np.random.default_rng(2), 8, 3000)
    assert steps[0] == 0 and np.all(np.diff(steps) >= 0)
    assert steps[1:].min() >= 1 and steps.max() < AGENT_WINDOW * 3000
    assert agent_entry_steps(np.random.default_rng(2), 1, 3000).tolist() == [0]


def test_parse_actions_takes_live_agents_only():
    out = parse_actions({"a": [1.0], "b": np.array([9.0])}, ["a", "b"], -5, 3)
    assert out.tolist() == [1.0, 3.0]
    with pytest.raises(ActionError, match=r"\['gone'\], which are not live agents"):
        parse_actions({"a": [1.0], "b": [0.0], "gone": [0.0]}, ["a", "b"], -5, 3)
    with pytest.raises(ActionError, match="not a number"):
        parse_actions({"a": "x"}, ["a"], -5, 3)
    with pytest.raises(ActionError, match="no action for live agent 'b'"):
        parse_actions({"a": [1.0]}, ["a", "b"], -5, 3)
    with pytest.raises(ActionError, match="finite"):
        parse_actions({"a": [np.inf]}, ["a"], -5, 3)


def test_the_trip_log_counts_trips_from_their_request_once_the_episode_counts():
    from udssc_bench.envs.trips import TripLog

    log = TripLog()
    log.request("a", 10)
    log.request("b", 12)
    assert log.pending == {"a", "b"}
    log.events(("a",), (), 15, counting=False)
    assert log.pending == {"b"} and log.mean_travel_time_s(0.1) is None
    log.events(("b",), ("a",), 20, counting=False)  # before the episode: not a trip
    assert log.trips == 0 and log.max_travel_time_s(0.1) == 0.0
    log.request("c", 30)
    log.events(("c",), ("b",), 52, counting=True)  # 40 steps since b's request
    log.events((), ("c",), 90, counting=True)  # 60 steps
    log.events((), ("human_0",), 100, counting=True)  # placed at reset: from clock 0
    assert log.trips == 3 and not log.pending
    assert log.mean_travel_time_s(0.1) == (40 + 60 + 100) * 0.1 / 3
    assert log.max_travel_time_s(0.1) == 100 * 0.1
