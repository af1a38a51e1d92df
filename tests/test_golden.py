"""The envs replay the golden trajectories bit for bit (``tests/golden.py``): returns,
every observation and the final speeds, on the fast cases and (slow set) on every raster track's
protocol seeds; and IDM's protocol returns equal the committed baselines."""

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
import golden  # noqa: E402

RECORDED = json.loads(golden.DATA.read_text())
SIMD_OVERRIDES = json.loads(golden.DATA_SIMD.read_text())
LEVEL = golden.simd_level()
BASELINES = Path(__file__).parents[1] / "baselines" / "idm"


def check(case):
    k = golden.key(*case)
    assert golden.record(*case) == golden.expected(RECORDED, SIMD_OVERRIDES, k, LEVEL), k


def test_simd_overrides_touch_only_recorded_fields_in_their_last_bits():
    # what numpy's AVX-512 reductions may move: a return's last bits, and on a twin (whose
    # perturbations go through them) the final speeds' last bits (1e-13 m/s, measured); never
    # an observation or an episode's length
    assert set(SIMD_OVERRIDES) <= {"AVX512_SKX", "AVX512_ICL", "AVX512_SPR"}
    for level, cases in SIMD_OVERRIDES.items():
        for k, fields in cases.items():
            assert fields and set(fields) <= {"return", "speeds_sha1"}, (level, k)
            assert "speeds_sha1" not in fields or "obs_noise_std=" in k, (level, k)  # twins only
            if "return" in fields:
                diff = abs(fields["return"] - RECORDED[k]["return"])
                assert diff <= 1e-12 * abs(RECORDED[k]["return"]), (level, k)
            assert golden.expected(RECORDED, SIMD_OVERRIDES, k, "AVX2") == RECORDED[k]


@pytest.mark.parametrize("case", golden.FAST, ids=lambda c: golden.key(*c))
def test_fast_cases_replay_bit_for_bit(case):
    check(case)


def test_the_twin_cases_play_the_protocols_twin():
    from udssc_bench.scoring.protocol import TWINS

    assert golden.TWIN == TWINS["udssc-v2"] == TWINS["circle-v0"]


NUMPY_CASES = [*golden.FAST[:3], next(c for c in golden.FAST if c[1].get("shield") == "ttc")]


@pytest.mark.parametrize("case", NUMPY_CASES, ids=lambda c: golden.key(*c))
def test_the_numpy_path_replays_too(case, monkeypatch):
    from udssc_bench import kernels

    monkeypatch.setattr(kernels, "_KERNELS", dict.fromkeys(kernels._COMPILERS))  # no numba
    check(case)


@pytest.mark.slow
@pytest.mark.parametrize("case", golden.SLOW, ids=lambda c: golden.key(*c))
def test_protocol_seeds_replay_bit_for_bit(case):
    check(case)


@pytest.mark.slow
@pytest.mark.parametrize("env_id", ["circle-v0", "cross-v0", "udssc-v1"])
def test_idm_protocol_returns_equal_the_committed_baselines(env_id):
    from udssc_bench.evaluation.rollout import run_episode, zero_policy
    from udssc_bench.registry import make

    stored = json.loads((BASELINES / f"{env_id}.json").read_text())
    env = make(env_id)
    try:
        got = [
            run_episode(env, zero_policy, seed=s, alpha=0.0).episode_return for s in stored["seeds"]
        ]
    finally:
        env.close()
    # Equal to the last bits but one: the Circle and Cross files predate the split of the reward
    # into terms, which sums the same per-step values in another order.
    assert got == pytest.approx(stored["returns"], rel=1e-13, abs=0)
