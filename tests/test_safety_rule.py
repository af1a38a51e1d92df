"""protocol-v5's safety rule as pure logic: tallies, the limit, the reasons an entry is shown
but not ranked, the bar a shielded entry is measured from (no SUMO)."""

import pytest

from udssc_bench.scoring.protocol import SAFETY, SafetyRule
from udssc_bench.scoring.safety import (
    Tally,
    bar_mean_return,
    not_ranked,
    rule_part,
    tally,
    tally_of_result,
)


def hours(h: float, conflict_s: float = 0.0, collisions: int = 0, n: int = 10) -> Tally:
    return Tally(n, collisions, conflict_s, 3600.0 * h)


def test_tallies_pool_exactly_and_give_the_rate_per_agent_hour():
    a = tally([False, True], [{"conflict_agent_s": 1.0, "agent_s": 1800.0}] * 2)
    assert a == Tally(2, 1, 2.0, 3600.0) and a.rate == 2.0
    b = a + Tally(1, 0, 0.0, 3600.0)
    assert b.episodes == 3 and b.collisions == 1 and b.rate == 1.0
    assert Tally(0, 0, 0.0, 0.0).rate == 0.0


def test_a_result_tally_is_its_mean_metrics_times_its_episodes():
    t = {
        "seeds": [0, 1, 2, 3],
        "collisions": 1,
        "metrics": {"conflict_agent_s": 0.5, "agent_s": 300.0},
        "idm_metrics": {"conflict_agent_s": 0.25, "agent_s": 300.0},
    }
    assert tally_of_result(t) == Tally(4, 1, 2.0, 1200.0)
    assert tally_of_result(t, idm=True) == Tally(4, 0, 1.0, 1200.0)


def test_the_limit_is_the_floor_where_idm_has_no_conflicts_else_twice_idm():
    floor = SAFETY.floor_s_per_agent_h
    part = rule_part(hours(10, conflict_s=0.9 * 10 * floor), hours(10))
    assert part["limit"] == floor and part["holds"]
    part = rule_part(hours(10, conflict_s=1.1 * 10 * floor), hours(10))
    assert not part["holds"]  # one step above the floor where IDM has none
    part = rule_part(hours(1, conflict_s=9.0), hours(1, conflict_s=5.0))
    assert part["limit"] == 10.0 and part["holds"] and part["idm_conflict_rate"] == 5.0
    assert not rule_part(hours(1, conflict_s=11.0), hours(1, conflict_s=5.0))["holds"]
    assert not rule_part(hours(1, collisions=1), hours(1))["holds"]
    lenient = SafetyRule(collisions=1)
    assert rule_part(hours(1, collisions=1), hours(1), lenient)["holds"]


def track(nominal: dict, twin: dict, throughput_ci=None) -> dict:
    t = {"safety": {"seeds": {}, "nominal": nominal, "twin": twin}}
    if throughput_ci is not None:
        m = sum(throughput_ci) / 2
        t["efficiency"] = {"throughput_veh_per_h": {"vs_idm": {"mean": m, "ci95": throughput_ci}}}
    return t


def test_the_reasons_name_each_broken_condition():
    ok = rule_part(hours(1), hours(1))
    assert not_ranked(track(ok, ok)) == []
    assert not_ranked({"mean_return": 1.0}) == []  # an earlier protocol's result
    crash = rule_part(hours(1, collisions=2, n=20), hours(1))
    why = not_ranked(track(ok, crash))
    assert why == ["2 collision(s) in 20 twin episodes"]
    conflicts = rule_part(hours(1, conflict_s=3.0), hours(1, conflict_s=1.0))
    (why,) = not_ranked(track(conflicts, ok))
    assert why.startswith("nominal conflict rate 3.0 s/agent-h above its limit 2.0")
    assert "2 × IDM's 1.0" in why
    # throughput: only a whole interval below zero
    assert not_ranked(track(ok, ok, [-40.0, -5.0])) == [
        "throughput below IDM's: -22 veh/h [-40, -5]"
    ]
    assert not_ranked(track(ok, ok, [-40.0, 5.0])) == []
    assert not_ranked(track(ok, ok, [-40.0, -5.0]), SafetyRule(throughput=False)) == []
    assert not_ranked(track(ok, None)) == ["no twin safety episodes"]


@pytest.mark.parametrize("driver, bar", [(None, 900.0), (850.0, 900.0), (950.0, 950.0)])
def test_a_shielded_entry_is_measured_from_the_better_of_idm_and_the_shields_driver(driver, bar):
    t = {"idm_mean_return": 900.0}
    if driver is not None:
        t["shield_driver"] = {"mean_return": driver}
    assert bar_mean_return(t) == bar
