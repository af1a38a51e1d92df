"""Hostile ONNX models: the scorer stops them, disqualifies them and goes on (real processes)."""

import time

import numpy as np
import pytest
from onnx_models import hostile_model, raster_model
from short_protocol import short_protocol

from udssc_bench.evaluation.guard import Disqualified, GuardedPolicy
from udssc_bench.evaluation.sandbox import SandboxedOnnx
from udssc_bench.scoring.protocol import TRACK_IDS
from udssc_bench.scoring.submission import load_submission

OBS = {"av_0": np.zeros((100, 100, 5), np.uint8), "av_1": np.zeros((100, 100, 5), np.uint8)}


def test_a_model_that_loops_for_ever_is_stopped_within_the_hard_limit(tmp_path):
    with SandboxedOnnx(hostile_model(tmp_path / "loop.onnx", "loop"), timeout_s=1.0) as p:
        pid = p._proc.pid
        t = time.perf_counter()
        with pytest.raises(Disqualified, match="one decision took more than 1 s"):
            p(OBS)
        assert time.perf_counter() - t < 3.0
        assert not p._proc.is_alive()  # its process was killed
    import os

    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)


def test_a_model_that_allocates_32_gib_is_refused_memory_not_the_host(tmp_path):
    path = hostile_model(tmp_path / "alloc.onnx", "alloc")
    with (
        SandboxedOnnx(path, memory_mib=2048) as p,
        pytest.raises(Disqualified, match="failed|died"),
    ):
        p(OBS)


def test_a_good_model_answers_in_the_sandbox_like_in_process(tmp_path):
    from udssc_bench.evaluation.policy_files import OnnxPolicy

    path = raster_model(tmp_path / "zero.onnx")
    with SandboxedOnnx(path) as p:
        out = p(OBS)
    assert out.keys() == OBS.keys() and out == OnnxPolicy(path).act(OBS)


def test_episode_budget_disqualifies_a_slow_policy():
    def slow(obs):
        time.sleep(0.03)
        return {a: np.zeros(1) for a in obs}

    g = GuardedPolicy(slow, limit_ms=1000.0, episode_budget_s=0.1)
    g(OBS)
    with pytest.raises(Disqualified, match="budget"):
        for _ in range(10):
            g(OBS)


# with test_submission's scorings in one process: IDM's Circle episodes are played once there
@pytest.mark.xdist_group("scored")
def test_scoring_disqualifies_the_hostile_track_and_scores_the_others(tmp_path):
    from udssc_bench.scoring.score import score_submission

    d = tmp_path / "hostile"
    d.mkdir()
    hostile_model(d / "loop.onnx", "loop")
    raster_model(d / "zero.onnx")
    (d / "submission.toml").write_text(
        'name = "hostile"\nauthors = ["X"]\ncontact = "x@example.org"\ndescription = "d"\n'
        'licence = "MIT"\n\n[tracks.circle-v0]\nalpha = 0.5\npolicy = "loop.onnx"\n\n'
        '[tracks.cross-v0]\nalpha = 0.0\npolicy = "zero.onnx"\n'
    )
    # A model that loops for ever costs at most its hard limit per worker, not an episode's
    # decisions: its track (IDM's episodes, none when this process played them already) ends
    # sooner than the good track's four sets of episodes (its own and IDM's, nominal and twin),
    # timed in the same run so that the machine's load cancels out.
    # progress fires after each track's nominal part, its twin and its safety seeds (the last
    # two skipped at once when disqualified).
    marks = [time.perf_counter()]
    with short_protocol():
        res = score_submission(
            load_submission(d, TRACK_IDS),
            workers=2,
            progress=lambda: marks.append(time.perf_counter()),
        )
    assert len(marks) == 7
    hostile_s, good_s = marks[3] - marks[0], marks[6] - marks[3]
    assert hostile_s < good_s, (hostile_s, good_s)
    circle, cross = res["tracks"]["circle-v0"], res["tracks"]["cross-v0"]
    assert circle["status"] == "disqualified" and "took more than" in circle["reason"]
    assert cross["status"] == "ok" and cross["returns"] == cross["idm_returns"]
