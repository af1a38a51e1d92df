"""The randomised ablation tool on a synthetic objective with known effects (no SUMO)."""

import json
import zlib

import numpy as np
import pytest

from udssc_bench.ablate import design, run_study
from udssc_bench.evaluation.stats import sign_flip_p

# helps: +1 alone; null: nothing; pair_a: +2 only together with pair_b (and pair_b alone: 0)
SYNTH = {name: (name, {}, {}) for name in ("helps", "null", "pair_a", "pair_b")}
CANDS = list(SYNTH)


def synthetic_score(arm, _overrides):
    on = set(arm.changes)
    rng = np.random.default_rng([arm.seed, zlib.crc32("+".join(arm.changes).encode())])
    return 1.0 * ("helps" in on) + 2.0 * ("pair_a" in on and "pair_b" in on) + rng.normal(0.0, 0.3)


def study(test, tmp_path, runs=16):
    return run_study(
        [test],
        CANDS,
        ["synthetic"],
        runs,
        seed=1,
        out=tmp_path / test,
        score_fn=synthetic_score,
        progress=False,
        registry=SYNTH,
    )


def test_recovers_a_helpful_change(tmp_path):
    res = study("helps", tmp_path)["analysis"]["all"]
    assert res["randomised"]["effect"] == pytest.approx(1.0, abs=0.3)
    assert res["randomised"]["p_value"] < 0.01


def test_a_change_that_does_nothing_is_not_credited_but_the_naive_test_is_fooled(tmp_path):
    res = study("null", tmp_path)["analysis"]["all"]
    r, n = res["randomised"], res["naive"]
    assert r["ci95"][0] < 0 < r["ci95"][1] and r["p_value"] > 0.05
    # the naive before/after (all candidates vs none) credits null with everyone else's gains
    assert n["effect"] > 2.5 and n["p_value"] < 0.01


def test_an_interaction_shows_in_the_conditional_effects(tmp_path):
    res = study("pair_a", tmp_path)["analysis"]["all"]
    cond = res["conditional_on_companion"]["pair_b"]
    assert cond["with"] == pytest.approx(2.0, abs=0.4) and cond["without"] == pytest.approx(
        0, abs=0.4
    )
    assert 0.4 < res["randomised"]["effect"] < 1.6  # marginal effect: ≈ 2 × P(pair_b) = 1


def test_design_is_paired_seeded_and_logged(tmp_path):
    pairs = design(["helps"], CANDS, ["e1", "e2"], 6, seed=3)
    assert pairs == design(["helps"], CANDS, ["e1", "e2"], 6, seed=3)
    for with_c, without in pairs:
        assert with_c.seed == without.seed and "helps" in with_c.changes
        assert set(with_c.changes) - set(without.changes) == {"helps"}
    comps = {p[1].changes for p in pairs}
    assert len(comps) > 1  # companions vary between runs
    res = study("helps", tmp_path, runs=4)
    lines = (tmp_path / "helps" / "scores.jsonl").read_text().splitlines()
    assert len(lines) == len({k for pair in res["design"] + res["naive_design"] for k in pair})
    assert (tmp_path / "helps" / "report.md").exists() and (
        tmp_path / "helps" / "effects.png"
    ).exists()


def test_resumes_without_rescoring(tmp_path):
    calls = []

    def counting(arm, ov):
        calls.append(arm.key)
        return synthetic_score(arm, ov)

    kw = dict(score_fn=counting, progress=False, registry=SYNTH)
    run_study(["helps"], CANDS, ["s"], 4, seed=0, out=tmp_path / "r", **kw)
    n = len(calls)
    run_study(["helps"], CANDS, ["s"], 4, seed=0, out=tmp_path / "r", **kw)
    assert len(calls) == n  # nothing re-run
    assert json.loads((tmp_path / "r" / "study.json").read_text())["runs"] == 4


def test_sign_flip_p_values():
    assert sign_flip_p(np.array([1.0, 1.2, 0.9, 1.1, 1.0, 0.8])) == pytest.approx(2 / 64)
    assert sign_flip_p(np.array([1.0, -1.0, 1.0, -1.0])) == 1.0
    with pytest.raises(ValueError, match="unknown candidate"):
        run_study(["nope"], CANDS, ["s"], 2, 0, None, synthetic_score, registry=SYNTH)
