"""The shields' rules on plain arrays (no SUMO): the safe-following speed keeps a floored
follower off any leader that brakes within the bounds, the TTC barrier keeps it out of conflicts
behind a steady leader, and the bound never asks for more braking than the env allows."""

import numpy as np
import pytest

from udssc_bench.config import ConfigError, EnvConfig
from udssc_bench.drivers import yield_gap
from udssc_bench.shields import (
    SHIELDS,
    defensive_foes,
    gipps_speed,
    moving_foe_holds,
    shield_for,
    ttc_barrier_speed,
    waits_for_ego,
)

DT, LO, HI, TTC = 0.1, -5.0, 3.0, 1.5


def bound(shield, accel, speed, host_lead, host_gap, lead, gap, dt, lo, ttc):
    """What a lag-free vehicle executes under ``shield``, as the env applies it: min(accel,
    limit), never below the braking bound."""
    return np.maximum(
        np.minimum(accel, shield.limit(speed, host_lead, host_gap, lead, gap, dt, lo, ttc)), lo
    )


def follow(shield: str, lead_accels: np.ndarray, gap0: float, v0: float, vl0: float):
    """A floored follower (a = +3 every step) behind a leader with the given accelerations, under
    ``shield``, integrated as SUMO does (Euler: position += new speed · dt). Returns the gaps,
    the follower's and the leader's speeds, step by step."""
    s = SHIELDS[shield]
    gap, v, vl = gap0, v0, vl0
    gaps, vs, vls = [], [], []
    for al in lead_accels:
        acc = bound(
            s,
            np.array([HI]),
            np.array([v]),
            np.array([vl]),
            np.array([gap]),
            np.array([vl]),
            np.array([gap]),
            DT,
            LO,
            TTC,
        )[0]
        v = min(max(v + acc * DT, 0.0), 30.0)
        vl = min(max(vl + al * DT, 0.0), 30.0)
        gap += (vl - v) * DT
        gaps.append(gap)
        vs.append(v)
        vls.append(vl)
    return np.array(gaps), np.array(vs), np.array(vls)


@pytest.mark.parametrize("shield", ["gipps", "ttc"])
def test_a_floored_follower_never_reaches_a_leader_that_brakes_within_the_bounds(shield):
    rng = np.random.default_rng(0)
    worst = np.inf
    for _ in range(100):
        n = 600
        # bursts of hard braking, steady driving and acceleration, each within [−5, 3] m/s²
        accels = np.repeat(rng.choice([LO, -2.0, 0.0, 1.0, HI], size=n // 20), 20)
        gap0, vl0 = rng.uniform(2.0, 30.0), rng.uniform(0.0, 10.0)
        # from a state the bound admits (the invariance holds from there on)
        v_safe = gipps_speed(np.array([gap0]), np.array([vl0]), DT, 4.5, 5.0, 0.5)[0]
        v0 = rng.uniform(0.0, min(v_safe, 10.0))
        gaps, _, _ = follow(shield, accels, gap0, v0, vl0)
        worst = min(worst, gaps.min())
    assert worst > 0.0


def test_without_a_shield_the_same_follower_does_collide():
    accels = np.concatenate([np.zeros(50), np.full(40, LO), np.zeros(100)])
    gap = 10.0
    v, vl = 5.0, 5.0
    for al in accels:  # floored, unbounded by any shield
        v = min(v + HI * DT, 30.0)
        vl = max(vl + al * DT, 0.0)
        gap += (vl - v) * DT
    assert gap < 0.0
    gaps, _, _ = follow("gipps", accels, 10.0, 5.0, 5.0)
    assert gaps.min() > 0.0


def test_the_ttc_barrier_keeps_a_floored_follower_out_of_conflicts_behind_a_steady_leader():
    gaps, vs, vls = follow("ttc", np.zeros(800), 40.0, 12.0, 4.0)
    closing = vs - vls
    ttc = np.where(closing > 1e-9, gaps / np.maximum(closing, 1e-9), np.inf)
    assert ttc.min() >= TTC
    assert gaps[-1] < 10.0  # it does close up: the barrier bounds, it does not park


def test_the_bound_leaves_free_roads_alone_and_never_brakes_past_the_env_limit():
    s = SHIELDS["ttc"]
    inf = np.array([np.inf, np.inf])
    a = bound(s, np.array([3.0, -1.0]), np.array([5.0, 5.0]), np.zeros(2), inf, np.zeros(2), inf,
                DT, LO, TTC)  # fmt: skip
    np.testing.assert_array_equal(a, [3.0, -1.0])
    touching = np.array([0.0])  # a stopped leader at zero gap, the ego at 10 m/s
    a = bound(s, np.array([3.0]), np.array([10.0]), np.zeros(1), touching, np.zeros(1), touching,
                DT, LO, TTC)  # fmt: skip
    assert a[0] == LO


def test_the_safe_speed_is_the_largest_one_that_still_stops_in_the_room():
    v = gipps_speed(np.array([10.0]), np.array([0.0]), DT, 4.5, 5.0, 0.5)[0]
    assert v * DT + v * v / (2 * 4.5) == pytest.approx(9.5)
    # a moving leader leaves more room than a stopped one
    assert gipps_speed(np.array([10.0]), np.array([5.0]), DT, 4.5, 5.0, 0.5)[0] > v
    # no leader: no bound
    assert np.isinf(gipps_speed(np.array([np.inf]), np.array([0.0]), DT, 4.5, 5.0, 0.5)[0])


def test_the_barrier_speed_holds_h_at_its_decayed_value():
    gap, v, vl, gamma, margin = np.array([20.0]), np.array([8.0]), np.array([3.0]), 0.2, 0.5
    vn = ttc_barrier_speed(v, vl, gap, DT, TTC, gamma, margin)[0]
    h = gap[0] - margin - TTC * (v[0] - vl[0])
    h_next = gap[0] + (vl[0] - vn) * DT - margin - TTC * (vn - vl[0])
    assert h_next == pytest.approx((1 - gamma) * h)


def test_the_barrier_speed_with_a_braking_leader_holds_h_with_the_leader_braking_on():
    gap, v, vl, gamma, margin = np.array([20.0]), np.array([8.0]), np.array([6.0]), 0.2, 0.5
    a_lead = np.array([-3.0])
    vn = ttc_barrier_speed(v, vl, gap, DT, TTC, gamma, margin, a_lead)[0]
    assert vn < ttc_barrier_speed(v, vl, gap, DT, TTC, gamma, margin)[0]
    vl_next = vl[0] + a_lead[0] * DT
    gap_next = gap[0] + vl[0] * DT + 0.5 * a_lead[0] * DT * DT - vn * DT
    h = gap[0] - margin - TTC * (v[0] - vl[0])
    assert gap_next - margin - TTC * (vn - vl_next) == pytest.approx((1 - gamma) * h)
    # a leader speeding up is not taken as going on: the bound stays the held-speed one
    up = ttc_barrier_speed(v, vl, gap, DT, TTC, gamma, margin, np.array([2.0]))[0]
    assert up == ttc_barrier_speed(v, vl, gap, DT, TTC, gamma, margin)[0]


def _closing_ttc(shield: str, lead_accels: np.ndarray, v0: float) -> np.ndarray:
    """A floored follower 30 m behind a leader, both at ``v0``, the leader then accelerating as
    given; the shield told the leader's braking over the step before (what the env perceives,
    one step late). The follower's time to collision [s] step by step (inf: not closing)."""
    s = SHIELDS[shield]
    gap, v, vl, seen = 30.0, v0, v0, 0.0
    out = []
    for al in lead_accels:
        one = [np.array([x]) for x in (v, vl, gap, vl, gap)]
        limit = s.limit(*one, DT, LO, TTC, lead_decel_mps2=np.array([seen]))[0]
        v = min(max(v + max(min(HI, limit), LO) * DT, 0.0), 30.0)
        vl_next = min(max(vl + al * DT, 0.0), 30.0)
        seen, vl = min((vl_next - vl) / DT, 0.0), vl_next
        gap += (vl - v) * DT
        out.append(gap / (v - vl) if v - vl > 1e-9 else np.inf)
    return np.array(out)


@pytest.mark.parametrize("v0", [5.0, 10.0])
def test_fed_the_leaders_braking_the_barrier_keeps_out_of_conflicts_when_the_leader_brakes(v0):
    """Behind a leader that cruises, then brakes at 3 m/s² to a stop, ``ttc``'s barrier (the
    leader's speed held) lets the floored follower's time to collision fall far below the
    threshold; ``defensive``'s, told the leader's braking one step late, keeps it above."""
    accels = np.concatenate([np.zeros(300), np.full(60, -3.0), np.zeros(100)])
    assert _closing_ttc("ttc", accels, v0).min() < 0.7
    assert _closing_ttc("defensive", accels, v0).min() >= TTC


def test_shield_names():
    assert shield_for("none") is None
    assert set(SHIELDS) == {"none", "gipps", "ttc", "defensive"}
    with pytest.raises(ValueError, match="choose one of none, gipps, ttc, defensive"):
        shield_for("airbag")
    with pytest.raises(ConfigError, match="shield='airbag'"):
        EnvConfig(shield="airbag")
    assert EnvConfig().shield == "none"


def test_under_an_actuation_lag_the_bound_holds_for_what_the_vehicle_executes():
    """A floored follower whose commands go through a 0.5 s first-order lag (the twin's), the
    shield commanding what the lag turns into its bound, stays off a leader that brakes hard;
    the same bound without the lag's allowance does not."""
    from udssc_bench.perturbations import Perturbation
    from udssc_bench.perturbations.actuation import Actuator

    s = SHIELDS["gipps"]
    accels = np.concatenate([np.zeros(60), np.full(40, LO), np.zeros(60), np.full(30, HI)] * 3)
    gaps = {}
    for allow in (True, False):
        act = Actuator(Perturbation(act_lag_s=0.5), 1, DT, LO, HI, np.random.default_rng(0))
        slots = np.array([0])
        gap, v, vl, worst = 12.0, 6.0, 6.0, np.inf
        for al in accels:
            state = (np.array([v]), np.array([vl]), np.array([gap]), np.array([vl]),
                     np.array([gap]), DT, LO, TTC)  # fmt: skip
            a_max = s.limit(*state, lag_s=act.lag_s if allow else 0.0)[0]
            cmd = np.array([HI])
            if act.lagged(cmd, slots)[0] > max(a_max, LO):
                cmd = np.maximum(act.command_for(np.array([max(a_max, LO)]), slots), LO)
            a = act(cmd, slots)[0]
            v = min(max(v + a * DT, 0.0), 30.0)
            vl = min(max(vl + al * DT, 0.0), 30.0)
            gap += (vl - v) * DT
            worst = min(worst, gap)
        gaps[allow] = worst
    assert act.lag_s == pytest.approx(0.5)
    assert gaps[True] > 0.0
    assert gaps[False] < 0.0


def _through_a_junction(stops: bool) -> float:
    """A floored follower 10 m behind a leader that drives on at 12 m/s through a junction,
    with a stop for a foe 5 m beyond the leader. With ``stops`` the stop is kept as a leader at
    rest (``stop_gap_m``, as behind ``"defensive"``); without, the host's gap is the nearer of
    leader and stop, as behind ``"ttc"``. Returns the follower's least room to the stop [m]."""
    s = SHIELDS["defensive" if stops else "ttc"]
    lead_gap, stop_gap, v, vl = 10.0, 15.0, 12.0, 12.0
    worst = np.inf
    for _ in range(100):
        host_gap = min(lead_gap, stop_gap)
        host_lead = vl if lead_gap <= stop_gap else 0.0
        state = (np.array([v]), np.array([host_lead]), np.array([host_gap]), np.array([vl]),
                 np.array([lead_gap]), DT, LO, TTC)  # fmt: skip
        a_max = s.limit(*state, stop_gap_m=np.array([stop_gap]) if stops else None)[0]
        a = max(min(HI, a_max), LO)
        v = min(max(v + a * DT, 0.0), 30.0)
        lead_gap += (vl - v) * DT
        stop_gap -= v * DT
        worst = min(worst, stop_gap)
    return worst


def test_a_stop_beyond_a_leader_that_drives_on_binds_behind_defensive_and_not_behind_ttc():
    assert _through_a_junction(stops=False) < 0.0  # it learns of the stop too late
    assert _through_a_junction(stops=True) > 0.0


def test_a_merge_leader_bounds_the_speed_like_a_leader_and_no_merge_leaves_it_alone():
    s = SHIELDS["defensive"]
    inf, one = np.array([np.inf]), np.ones(1)
    free = (10.0 * one, 0.0 * one, inf, 0.0 * one, inf, DT, LO, TTC)
    assert np.isinf(s.limit(*free, merge_leader=(inf, 0.0 * one))[0])
    near = s.limit(*free, merge_leader=(np.array([3.0]), 0.0 * one))[0]
    assert near < LO  # a vehicle at rest 3 m past the merge: full braking is the best there is
    farther = s.limit(*free, merge_leader=(np.array([30.0]), 0.0 * one))[0]
    moving = s.limit(*free, merge_leader=(np.array([30.0]), 8.0 * one))[0]
    assert near < farther < moving


def test_a_foe_whose_front_is_past_the_conflict_still_holds_the_ego_until_its_rear_is_out():
    """SUMO's exit distance is the foe's front's. A human 0.3 m past the exit, stopped across
    the agent's lane, releases the host's stop; ``defensive`` keeps it until the foe's rear is
    out too. The ego is 3.6 m from the conflict at 1.4 m/s (the figure eight's collision)."""
    foe = (3.6, 6.8, -3.3, -0.3, False, 0.1)  # ego dist/exit, foe dist/exit, must yield, speed
    assert yield_gap([foe], 1.4) == np.inf  # the host's rule: the foe has cleared
    held = defensive_foes([foe], [False], 5.0)
    assert yield_gap(held, 1.4) == pytest.approx(2.6)  # stop 1 m before the conflict
    gone = (3.6, 6.8, -8.5, -5.5, False, 3.0)  # its rear out
    assert yield_gap(defensive_foes([gone], [False], 5.0), 1.4) == np.inf


def test_defensive_yields_to_a_moving_foe_of_lower_priority_but_not_at_a_zipper():
    # the foe would reach the conflict first (2 s away at 5 m/s, the ego 8 s at 1 m/s)
    foe = (8.0, 11.0, 10.0, 13.0, False, 5.0)
    assert yield_gap([foe], 1.0) == np.inf  # the host has the right of way
    assert yield_gap(defensive_foes([foe], [False], 5.0), 1.0) == pytest.approx(7.0)
    assert yield_gap(defensive_foes([foe], [True], 5.0), 1.0) == np.inf  # zipper: turns
    waiting = (*foe[:5], 0.2)  # a foe at rest holds no one
    assert not moving_foe_holds(defensive_foes([waiting], [False], 5.0))
    assert moving_foe_holds(defensive_foes([foe], [False], 5.0))


def test_inside_a_junction_a_creeping_foe_the_ego_yields_to_still_holds_it():
    """The figure eight's twin (7 agents, seed 700004): an agent standing inside the junction
    drove off when a human it yields to, entered the other way, slowed to 0.17 m/s and crept on
    towards the conflict; they met there. Creeping holds the agent; only a foe at rest does
    not (so a human waiting for the agent cannot lock it)."""
    creeping = (0.5, 5.0, 1.2, 6.2, True, 0.17)  # ego dist/exit, foe dist/exit, must yield, speed
    assert moving_foe_holds(defensive_foes([creeping], [False], 5.0))
    at_rest = (*creeping[:5], 0.0)
    assert not moving_foe_holds(defensive_foes([at_rest], [False], 5.0))


def test_a_yielding_foe_waiting_at_the_conflict_caps_the_ego_at_its_hosts_acceleration():
    """The figure eight's twin: a human at rest at the conflict's entry, yielding to the agent,
    started when the agent (sped from 0.7 to 9 m/s) was 1.2 s away. Behind defensive such a
    foe caps the ego at its host's acceleration; a moving one, one inside, one farther back, a
    zipper foe, or an ego already committed does not."""
    waiting = (29.9, 33.1, 0.0, 3.2, False, 0.0)
    assert waits_for_ego([waiting], [False], 5.0)
    assert not waits_for_ego([(*waiting[:5], 2.0)], [False], 5.0)  # under way: stops handle it
    assert not waits_for_ego([(29.9, 33.1, -2.0, 1.2, False, 0.0)], [False], 5.0)  # inside
    assert not waits_for_ego([(29.9, 33.1, 20.0, 23.2, False, 0.0)], [False], 5.0)  # far back
    assert not waits_for_ego([waiting], [True], 5.0)  # a zipper: turns
    assert not waits_for_ego([(-0.5, 2.7, 0.0, 3.2, False, 0.0)], [False], 5.0)  # committed
    assert not waits_for_ego([(*waiting[:4], True, 0.0)], [False], 5.0)  # the ego yields
