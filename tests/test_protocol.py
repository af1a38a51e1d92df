"""The scoring protocol's id is tied to what decides a ranking: its tracks, seeds and rules."""

import dataclasses

from udssc_bench.evaluation.pool import WorkerSpec
from udssc_bench.registry import ENVS, config_class
from udssc_bench.scoring import protocol


def test_the_protocol_id_matches_its_tracks_seeds_and_rules():
    assert protocol.digest() == protocol.DIGESTS[protocol.PROTOCOL_ID], (
        "the tracks, seeds or rules changed: that is a new protocol — give it a new "
        "PROTOCOL_ID, record its digest in DIGESTS and archive the old results"
    )


def test_the_archived_protocols_keep_their_digests_and_only_unchanged_tracks_carry():
    v2 = protocol.digest(protocol.PROTOCOL_V2_TRACKS, twins=False, safety=False)
    assert v2 == protocol.DIGESTS["protocol-v2"]
    v3 = protocol.digest(protocol.PROTOCOL_V3_TRACKS, safety=False)
    assert v3 == protocol.DIGESTS["protocol-v3"]
    v4 = protocol.digest(protocol.PROTOCOL_V4_TRACKS, safety=False)
    assert v4 == protocol.DIGESTS["protocol-v4"]
    v5 = protocol.digest(protocol.PROTOCOL_V5_TRACKS)
    assert v5 == protocol.DIGESTS["protocol-v5"]
    # protocol-v6 added the field's scenes and changed no track: every protocol-v5 track
    # carries from protocol-v5, the new ones are scored anew
    assert set(protocol.CARRIED.values()) == {"protocol-v5"}
    old = {t.id: t for t in protocol.PROTOCOL_V5_TRACKS}
    for tid, spec in protocol.TRACKS.items():
        assert (tid in protocol.CARRIED) == (old.get(tid) == spec)
    new = set(protocol.TRACK_IDS) - set(protocol.CARRIED)
    assert new == {"udssc-roundabout-state-v0", "merge-state-v0", "cross-7agents-state-v0"}
    assert not any(protocol.TRACKS[t].composite for t in new)  # state tracks, listed apart
    assert "human_spread" not in protocol.TWINS["merge-state-v0"]  # open traffic's twin
    assert protocol.TWINS["cross-7agents-state-v0"] == protocol.TWINS["cross-state-v0"]
    loops = {"circle-v0", "circle-state-v0", "cross-v0", "cross-state-v0"}
    v3_tracks = {t.id: t for t in protocol.PROTOCOL_V3_TRACKS}
    assert {t for t, s in protocol.TRACKS.items() if v3_tracks.get(t) == s} == loops
    # what moved Circle and Cross in protocol-v3: the flow objective
    v2 = {t.id: t for t in protocol.PROTOCOL_V2_TRACKS}
    assert all(protocol.TRACKS[t].config["reward"] == "flow" for t in ("circle-v0", "cross-v0"))
    assert all("reward" not in v2[t].config for t in ("circle-v0", "cross-v0"))


def test_the_city_tracks_are_udssc_v2_on_30_seeds_and_the_others_keep_10():
    city = [t for t in protocol.TRACK_LIST if t.env_id.startswith("udssc-v")]
    assert {t.env_id for t in city} == {"udssc-v2"}
    assert all(t.seeds == tuple(range(30)) for t in city)
    others = [t for t in protocol.TRACK_LIST if not t.env_id.startswith("udssc-v")]
    assert all(t.seeds == tuple(range(10)) for t in others)
    assert [t.id for t in city if t.composite] == ["udssc-v2"]


def test_the_high_share_track_is_the_env_cards_layout():
    from udssc_bench.envs.udssc_v2 import HIGH_SHARE

    config = protocol.TRACKS["udssc-highshare-state-v2"].config
    assert {k: config[k] for k in HIGH_SHARE} == HIGH_SHARE


def test_the_digest_moves_with_a_tracks_seeds(monkeypatch):
    base = protocol.digest()
    t = protocol.TRACK_LIST[-1]
    changed = (*protocol.TRACK_LIST[:-1], dataclasses.replace(t, seeds=tuple(range(29))))
    monkeypatch.setattr(protocol, "TRACK_LIST", changed)
    assert protocol.digest() != base


def test_the_digest_moves_with_the_safety_rule_and_its_seeds(monkeypatch):
    base = protocol.digest()
    monkeypatch.setattr(protocol, "SAFETY", protocol.SafetyRule(floor_s_per_agent_h=2.0))
    assert protocol.digest() != base
    monkeypatch.setattr(protocol, "SAFETY", protocol.SafetyRule())
    assert protocol.digest() == base
    monkeypatch.setattr(protocol, "SAFETY_SEEDS", tuple(range(9)))
    assert protocol.digest() != base


def test_the_safety_seeds_are_fresh():
    from udssc_bench.es.config import TRAIN_SEED_BASE
    from udssc_bench.evaluation.verdict_seeds import VERDICT_SEED_BASE

    fresh = set(protocol.SAFETY_SEEDS)
    assert len(fresh) == len(protocol.SAFETY_SEEDS) == 10
    assert not fresh & {s for t in protocol.TRACK_LIST for s in t.seeds}
    assert max(fresh) < VERDICT_SEED_BASE < TRAIN_SEED_BASE


def test_the_digest_moves_with_the_twins(monkeypatch):
    base = protocol.digest()
    monkeypatch.setattr(protocol, "twin_levels", lambda spec: {"obs_noise_std": 0.5})
    assert protocol.digest() != base


def test_the_digest_moves_with_any_track_change(monkeypatch):
    base = protocol.digest()
    t = protocol.TRACK_LIST[0]
    changed = (dataclasses.replace(t, config={"n_humans": 20}), *protocol.TRACK_LIST[1:])
    monkeypatch.setattr(protocol, "TRACK_LIST", changed)
    assert protocol.digest() != base
    monkeypatch.setattr(protocol, "TRACK_LIST", protocol.TRACK_LIST[1:])
    assert protocol.digest() != base


def test_every_track_names_a_registered_env_with_a_valid_config():
    for t in protocol.TRACK_LIST:
        assert t.env_id in ENVS
        config_class(t.env_id).from_kwargs(**{**t.config, **protocol.TWINS[t.id]})
    assert len(protocol.TRACK_IDS) == len(set(protocol.TRACK_IDS))


def test_the_pools_enforce_the_protocols_rules():
    spec = WorkerSpec("circle-v0", {}, {})
    rules = protocol.RULES
    assert (spec.decision_limit_ms, spec.episode_budget_s) == (
        rules.decision_limit_ms,
        rules.episode_budget_s,
    )
    assert (spec.decision_timeout_s, spec.memory_mib) == (
        rules.decision_timeout_s,
        rules.memory_mib,
    )
