"""Every scored track's objective ranks a broken policy below IDM, or sees it collide (real SUMO).

A track that fails here has a wrong objective: fix the objective, not the test.
"""

import pytest

from udssc_bench.evaluation.degenerate import DEGENERATE, check_objective, degenerate_policy
from udssc_bench.scoring.protocol import TRACKS

RULE = [n for n, d in DEGENERATE.items() if d.rule]


def _failures(verdicts):
    return {n: v for n, v in verdicts.items() if not v.holds}


@pytest.mark.parametrize("track", ["circle-v0", "cross-v0"])
def test_loop_tracks_rank_every_degenerate_policy_below_idm(track):
    t = TRACKS[track]
    verdicts = check_objective(t.env_id, [0, 1], **t.config)
    assert set(verdicts) == set(RULE)
    assert not _failures(verdicts)


def test_the_seed_reward_fails_the_check_in_the_city():
    # The reason for the flow objective: under the seed's reward four parked agents beat IDM.
    verdicts = check_objective("udssc-v1", [0], ["park"], reward="seed")
    v = verdicts["park"]
    assert not v.holds and v.collisions == 0 and v.mean_return > v.idm_mean_return


def test_random_policy_is_seeded_by_the_episode():
    obs = {"av_0": None, "av_1": None}
    a, b = degenerate_policy("random", 3), degenerate_policy("random", 3)
    first = [a(obs)["av_0"][0] for _ in range(5)]
    assert first == [b(obs)["av_0"][0] for _ in range(5)]
    assert len(set(first)) == 5 and all(-5 <= x <= 3 for x in first)
    assert degenerate_policy("random", 4)(obs)["av_0"][0] != first[0]
    assert degenerate_policy("floor", 0)(obs)["av_1"][0] == 3.0


# Degenerate policies ignore what they observe and the dynamics do not depend on it, so a state
# track repeats its pixel twin's check: one per distinct scene and config.
DISTINCT = sorted(
    {
        (t.env_id, tuple(sorted((k, v) for k, v in t.config.items() if k != "observation"))): tid
        for tid, t in reversed(TRACKS.items())
    }.values()
)


@pytest.mark.slow
@pytest.mark.parametrize("track", DISTINCT)
def test_every_protocol_track_on_five_seeds(track):
    # A city episode is chaotic per seed (one agent's other actions reshuffle the queues at the
    # junctions), so the rule holds for means over seeds, as the protocol scores them (the
    # city's 30 seeds: leaderboard/references/degenerate.json). The city tracks are udssc-v2's
    # 4-agent layout and its high share, whose conflict price puts flooring it below IDM (the
    # last test). Flooring it is the close call (udssc-v2: −25 below IDM over seeds 0–4, one
    # seed +29 above), so it plays five seeds; parking, crawling and the random policy lose by
    # 370–1000 on every one of the committed seeds, so one seed checks them.
    t = TRACKS[track]
    close = check_objective(t.env_id, [0, 1, 2, 3, 4], ["floor"], **t.config)
    clear = check_objective(t.env_id, [0], ["park", "crawl", "random"], **t.config)
    assert set(close) | set(clear) == set(RULE)
    assert not _failures(close) and not _failures(clear)


@pytest.mark.slow
def test_every_vehicle_of_the_city_braking_to_a_stop_scores_below_idm():
    v = check_objective("udssc-v1", [0, 1], ["crawl"], n_agents=60)["crawl"]
    assert v.collisions == 0 and v.mean_return < 0.1 * v.idm_mean_return


def _committed_degenerate() -> dict:
    """The committed degenerate scores (leaderboard/references/degenerate.json)."""
    import json
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "leaderboard" / "references" / "degenerate.json"
    return json.loads(path.read_text())


def test_the_committed_scores_rank_every_degenerate_policy_below_idm():
    # The rule on the protocol's own seeds, as the leaderboard shows it (the replays above check
    # that today's code still plays it so).
    from udssc_bench.scoring.twins import rule_holds

    tracks = _committed_degenerate()["tracks"]
    assert set(tracks) == set(TRACKS)
    failures = {
        (tid, name) for tid, rows in tracks.items() for name in RULE if not rule_holds(rows[name])
    }
    assert not failures, failures
    assert all(len(tracks[t]["floor"]["seeds"]) == len(TRACKS[t].seeds) for t in TRACKS)


# The robustness twins (scoring.protocol.TWINS) under the same rule, from the committed scores
# (leaderboard/references/degenerate.json, the protocol's seeds). Under protocol-v2 Cross's
# twin failed it: the seed's reward (0.8·v_avg − 0.2·v_std) paid the random policy's slow, even
# traffic (2.3 m/s) more than IDM's faster platoons (3.9 m/s), +5.0 [−14.6, +23.7]; protocol-v3
# scores Circle and Cross on the flow objective, where random is −209.0 [−379.2, −19.3].


def test_the_twins_rank_every_degenerate_policy_below_idm():
    from udssc_bench.scoring.twins import twin_holds

    data = _committed_degenerate()
    twinned = data["twin_provenance"]["tracks"]
    assert set(twinned) == set(TRACKS)  # every track's twin is scored
    failures = {
        (tid, name) for tid in twinned for name in RULE if not twin_holds(data["tracks"][tid][name])
    }
    assert not failures, failures


@pytest.mark.slow
def test_the_high_share_layout_prices_flooring_it_below_idm():
    # 30 of udssc-v2's 60 vehicles flooring it under SUMO's guard: above IDM at v2's conflict
    # price, below it at HIGH_SHARE's (seeds 0–1; the ten seeds: baselines/headroom/high-share/).
    from udssc_bench.envs.udssc_v2 import HIGH_SHARE

    cheap = check_objective("udssc-v2", [0, 1], ["floor"], n_agents=30)["floor"]
    priced = check_objective("udssc-v2", [0, 1], ["floor"], **HIGH_SHARE)["floor"]
    assert not cheap.holds and cheap.collisions == 0
    assert priced.holds and priced.collisions == 0


def test_the_speed_cap_never_drives_above_its_cap_and_keeps_driving(make_env):
    # cap4: the host's IDM on the true state, capped at 4 m/s (context on the board, beside
    # its efficiency figures); α = 1 at the env's 1 s decisions
    from udssc_bench.evaluation.builtin import builtin_policy
    from udssc_bench.evaluation.degenerate import EpisodeSeeded

    env = make_env("udssc-v2", alpha=1.0, horizon_steps=1200)
    policy = builtin_policy("cap4", env)
    assert isinstance(policy, EpisodeSeeded)
    obs, _ = env.reset(seed=0)
    fastest, speeds = 0.0, []
    while env.agents:
        actions = policy(obs)
        assert set(actions) == set(env.agents)
        obs, *_ = env.step(actions)
        state = env.follow_state()
        if state:
            v = [s[0] for s in state.values()]
            fastest, speeds = max(fastest, *v), speeds + v
    assert fastest <= 4.0 + 1e-6
    assert sum(speeds) / len(speeds) > 1.5  # it drives, at most at the cap
    with pytest.raises(ValueError, match="reads the env's state"):
        degenerate_policy("cap4", 0)
