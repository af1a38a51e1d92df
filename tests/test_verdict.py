"""The verdict's table from task results (no SUMO): the paired gain, seeds above IDM, the
conflict rate from the episodes' seconds, and "holds" only with an interval above zero and no
collision."""

from udssc_bench.evaluation.pool import TaskResult
from udssc_bench.evaluation.verdict import (
    VERDICT_SEED_BASE,
    _condition,
    format_verdict,
    verdict_seeds,
)
from udssc_bench.scoring.protocol import CITY_SEEDS, EVAL_SEEDS


def result(ret: float, collided: bool = False, conflict_s: float = 0.0) -> TaskResult:
    metrics = {"mean_speed_mps": 3.0, "conflict_agent_s": conflict_s, "agent_s": 3600.0}
    return TaskResult(ret, collided, 300, 3000, 3.0, 0, {"metrics": metrics})


def test_held_out_seeds_are_disjoint_from_every_protocols_seeds():
    seeds = verdict_seeds(10)
    assert seeds[0] == VERDICT_SEED_BASE and len(set(seeds)) == 10
    assert not set(seeds) & (set(EVAL_SEEDS) | set(CITY_SEEDS))


def test_a_clear_gain_holds_and_a_collision_or_a_straddling_interval_does_not():
    idm = [result(100.0 + k) for k in range(6)]
    better = [result(110.0 + k, conflict_s=36.0) for k in range(6)]
    row = _condition(better, idm)
    assert row["gain"]["mean"] == 10.0 and row["above_idm"] == 6 and row["holds"]
    assert row["conflict_rate_s_per_agent_h"] == [36.0, 0.0]  # 6 × 36 s over 6 agent-hours
    crashed = [result(110.0 + k, collided=(k == 3)) for k in range(6)]
    assert not _condition(crashed, idm)["holds"]
    mixed = [result(100.0 + k + (5 if k % 2 else -5)) for k in range(6)]
    assert not _condition(mixed, idm)["holds"]
    v = {"seeds": verdict_seeds(6), "nominal": row, "twin": _condition(crashed, idm)}
    text = format_verdict(v)
    assert "+10.0 [+10.0, +10.0] (+9.8 %)" in text and "6 of 6" in text
    assert text.splitlines()[2].split()[-1] == "yes" and text.splitlines()[3].split()[-1] == "no"


class FakePool:
    """Returns a fixed return per task kind (θ 110, IDM 100, the shield's driver 120)."""

    def set_theta(self, msg) -> None:
        self.theta = msg.theta

    def run(self, tasks):
        self.tasks = tasks
        value = {"theta": 110.0, "idm": 100.0, "builtin": 120.0}
        return [result(value[t.kind] + t.seed % 3 - (5 if t.perturb else 0)) for t in tasks]


def test_a_shielded_runs_verdict_pairs_the_policy_with_the_shields_own_driver_too():
    from types import SimpleNamespace

    import numpy as np

    from udssc_bench.evaluation.builtin import SHIELD_DRIVER
    from udssc_bench.evaluation.verdict import run_verdict

    pool = FakePool()
    v = run_verdict(pool, np.zeros(3), 4, SimpleNamespace(traffic="closed", shield="ttc"))
    assert v["shield"] == "ttc"
    assert {t.name for t in pool.tasks if t.kind == "builtin"} == {SHIELD_DRIVER}
    for cond in ("nominal", "twin"):
        assert v[cond]["gain"]["mean"] == 10.0  # against IDM, the unshielded host
        assert v[cond]["vs_shield_driver"]["mean"] == -10.0
    assert "vs the shield's own driver (floor it behind shield=ttc): -10.0" in format_verdict(v)
    plain = run_verdict(pool, np.zeros(3), 4, SimpleNamespace(traffic="closed", shield="none"))
    assert "shield" not in plain and "vs_shield_driver" not in plain["nominal"]
    assert {t.kind for t in pool.tasks} == {"theta", "idm"}


def test_an_open_scenes_twin_leaves_out_the_humans_spread_a_closed_scenes_keeps_it():
    # heterogeneous humans need a closed scene: the env refuses them with open traffic, so a
    # verdict (or a track's twin) on an open-road scene that asked for them would fail
    from udssc_bench.evaluation.verdict import verdict_twin
    from udssc_bench.registry import config_class
    from udssc_bench.scoring.protocol import TrackSpec, twin_levels

    for env_id in ("merge-v0", "udssc-roundabout-v0", "bottleneck-v0"):
        levels = dict(verdict_twin(config_class(env_id)()))
        assert "human_spread" not in levels and levels["obs_noise_std"] > 0
        assert "human_spread" not in twin_levels(TrackSpec("t", env_id, "t"))
    city = config_class("udssc-v2")
    assert "human_spread" not in dict(verdict_twin(city(traffic="open", routes="random")))
    assert dict(verdict_twin(city()))["human_spread"] > 0
    assert twin_levels(TrackSpec("t", "cross-v0", "t"))["human_spread"] > 0
