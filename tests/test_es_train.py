"""Policy, worker pools (real SUMO in worker processes) and the trainer end to end."""

import json
import os
import signal
import threading

import numpy as np
import pytest
import torch

from udssc_bench.es.noise import CandidateNoise
from udssc_bench.es.strategy import ESConfig
from udssc_bench.es.train import TrainConfig, train
from udssc_bench.evaluation.pool import LocalPool, Task, ThetaMsg, WorkerSpec
from udssc_bench.nets import CNNPolicy, PolicyConfig, initial_parameters
from udssc_bench.runs import load

SHORT_ENV = {"alpha": 0.7, "horizon_steps": 200, "warmup_steps": 0}


def test_policy_shapes_bounds_and_flat_round_trip():
    cfg = PolicyConfig()
    pol = CNNPolicy(cfg)
    assert 240_000 < pol.n_params < 260_000
    theta = initial_parameters(cfg, seed=3)
    assert np.array_equal(theta, initial_parameters(cfg, seed=3))
    pol.set_flat(theta * 50)  # large weights saturate the squash
    assert np.array_equal(pol.get_flat(), (theta * 50).astype(np.float32))
    obs = {
        f"av_{i}": np.random.default_rng(i).integers(0, 256, (100, 100, 5), np.uint8)
        for i in range(3)
    }
    out = pol.act(obs)
    assert set(out) == set(obs) and all(
        v.shape == (1,) and v.dtype == np.float32 for v in out.values()
    )
    assert all(-5.0 <= float(v[0]) <= 3.0 for v in out.values())
    single = pol.act({"av_1": obs["av_1"]})["av_1"]
    assert single[0] == pytest.approx(float(out["av_1"][0]), abs=1e-5)  # batching changes nothing
    with pytest.raises(ValueError):
        pol.set_flat(np.zeros(10, np.float32))


def test_zero_output_is_zero_correction():
    pol = CNNPolicy(PolicyConfig())
    pol.set_flat(np.zeros(pol.n_params, np.float32))
    a = pol(torch.zeros(2, 100, 100, 5, dtype=torch.uint8))
    assert torch.equal(a, torch.zeros(2))


def spec():
    return WorkerSpec("circle-v0", SHORT_ENV, PolicyConfig().to_dict())


def tasks():
    return [Task("candidate", 1_000_000 + k % 2, k // 2, 1.0 if k % 2 else -1.0) for k in range(12)]


def theta_msg():
    return ThetaMsg(0, initial_parameters(PolicyConfig(), 0), CandidateNoise(0, 0, 0.01))


def test_local_pool_replaces_a_killed_worker_and_loses_nothing():
    with LocalPool(spec(), 2) as pool:
        pool.set_theta(theta_msg())
        clean = pool.run(tasks())
        victim = pool.pids[0]
        threading.Timer(0.1, os.kill, (victim, signal.SIGKILL)).start()  # mid-run (≈ 0.5 s)
        again = pool.run(tasks())
        assert pool.restarts >= 1 and victim not in pool.pids
    assert [r.episode_return for r in clean] == [r.episode_return for r in again]
    assert len({r.worker_pid for r in clean}) == 2  # both workers took episodes


def small_run(tmp_path, name, iterations, resume=False, backend="local", **more):
    cfg = TrainConfig(
        env="circle",
        env_config=SHORT_ENV,
        es=ESConfig(pairs=2, eval_prob=0.5),
        iterations=iterations,
        workers=2,
        seed=1,
        out=str(tmp_path / name),
        resume=resume,
        checkpoint_every=1,
        eval_episodes=2,
        progress=False,
        backend=backend,
        validate_every=2,
        validation_episodes=1,
        **more,
    )
    return train(cfg)


def test_train_writes_a_complete_run_folder(tmp_path):
    out = small_run(tmp_path, "a", 2)
    for f in (
        "config.json",
        "metrics.jsonl",
        "policy.safetensors",
        "policy.json",
        "learning_curve.png",
        "checkpoints/iter_00002.safetensors",
    ):
        assert (out / f).exists(), f
    rows = [json.loads(x) for x in (out / "metrics.jsonl").read_text().splitlines()]
    assert [r["iteration"] for r in rows] == [1, 2]
    assert all(np.isfinite(r["mean_return"]) and r["idm_return"] > 0 for r in rows)
    tensors, meta = load(out / "policy.safetensors")
    assert tensors["theta"].shape == (CNNPolicy(PolicyConfig()).n_params,)
    assert meta["selected_iteration"] in (1, 2) and np.isfinite(meta["validation_return"])
    assert "validation_return" in rows[1]  # validated at iteration 2
    assert meta["sumo_version"] == "1.28.0" and "git_commit" in meta and meta["iteration"] == 2
    ev = meta["evaluation"]
    assert len(ev["policy_returns"]) == 2 and ev["seeds"] == [0, 1]
    with pytest.raises(FileExistsError):
        small_run(tmp_path, "a", 2)  # refuses to overwrite without --resume


def test_resume_gives_the_same_result_as_an_uninterrupted_run(tmp_path):
    straight = small_run(tmp_path, "straight", 3)
    small_run(tmp_path, "split", 1)
    resumed = small_run(tmp_path, "split", 3, resume=True)
    a, _ = load(straight / "policy.safetensors")
    b, _ = load(resumed / "policy.safetensors")
    assert np.array_equal(a["theta"], b["theta"])
    ma = (straight / "metrics.jsonl").read_text().splitlines()
    mb = (resumed / "metrics.jsonl").read_text().splitlines()

    def key(line):  # timings differ between runs; everything else must not
        return {k: v for k, v in json.loads(line).items() if "per_s" not in k and k != "wall_s"}

    assert [key(x) for x in ma] == [key(x) for x in mb]


def test_training_starts_from_a_policy_file_when_asked(tmp_path):
    """--init-policy: θ starts at the file's parameters (the first Adam step moves each by at
    most about lr), not at the seeded initial ones."""
    from udssc_bench.runs import write_policy_file

    a = small_run(tmp_path, "a", 1)
    tensors, meta = load(a / "policy.safetensors")
    start = tensors["theta"] + np.float32(0.5)
    write_policy_file(tmp_path / "start.safetensors", start, meta)
    b = small_run(tmp_path, "b", 1, init_policy=str(tmp_path / "start.safetensors"))
    moved, _ = load(b / "checkpoints" / "iter_00001.safetensors")
    assert np.abs(moved["theta"] - start).max() <= 1.01 * ESConfig().lr
    assert np.abs(moved["theta"] - initial_parameters(PolicyConfig(), 1)).min() > 0.4
    assert json.loads((b / "config.json").read_text())["train_config"]["init_policy"]


@pytest.mark.slow
@pytest.mark.xdist_group("ray")  # one Ray instance at a time on the machine
def test_ray_backend_matches_the_local_one(tmp_path):
    ray = pytest.importorskip("ray")
    local = small_run(tmp_path, "local", 2)
    try:
        remote = small_run(tmp_path, "ray", 2, backend="ray")
    finally:
        ray.shutdown()
    a, _ = load(local / "policy.safetensors")
    b, _ = load(remote / "policy.safetensors")
    assert np.array_equal(a["theta"], b["theta"])


def test_best_theta_is_kept_when_training_drifts_away(tmp_path):
    """A stand-in pool whose validation score peaks at iteration 2: the kept θ is θ₂."""
    from udssc_bench.es.strategy import OpenAIES
    from udssc_bench.es.train import Best
    from udssc_bench.evaluation.pool import TaskResult

    class Pool:
        def __init__(self):
            self.msg = None

        def set_theta(self, msg):
            self.msg = msg

        def run(self, tasks):
            score = {1: 10.0, 2: 50.0, 3: 20.0}[int(self.msg.theta[0])]  # θ_k = (k, k, k)
            return [TaskResult(score, False, 1, 1, 0.0) for _ in tasks]

    es = OpenAIES(np.zeros(3, np.float32), ESConfig(pairs=1), seed=0)
    cfg = TrainConfig(validation_episodes=2)
    best, pool = Best(es.theta.copy(), -np.inf, 0), Pool()
    kept = None
    for it in (1, 2, 3):
        es.opt.t = it
        es.theta = np.full(3, it, np.float32)
        best.offer(pool, es, cfg)
        if it == 2:
            kept = es.theta.copy()
    assert best.iteration == 2 and best.score == 50.0 and np.array_equal(best.theta, kept)


def test_sweep_picks_trials_by_validation_not_by_the_evaluation_it_reports():
    from udssc_bench.es.sweep import selection_score

    validated = {"validation_return": 300.0, "evaluation": {"policy_mean": 350.0}}
    assert selection_score(validated) == 300.0
    assert selection_score({"validation_return": None, "evaluation": {"policy_mean": 1.5}}) == 1.5


@pytest.mark.slow
@pytest.mark.xdist_group("ray")  # one Ray instance at a time on the machine
def test_ray_pool_replaces_a_killed_actor_like_a_killed_local_worker():
    ray = pytest.importorskip("ray")
    from udssc_bench.evaluation.pool import RayPool

    try:
        with RayPool(spec(), 2) as pool:
            pool.set_theta(theta_msg())
            clean = pool.run(tasks())
            victim = pool._actors[0]
            # killed before the run, and dead for sure (a timer could fire after a fast run
            # ended, or after ray.shutdown)
            ray.kill(victim, no_restart=True)
            with pytest.raises(ray.exceptions.RayActorError):
                ray.get(victim.run.remote(tasks()[0]))
            again = pool.run(tasks())
            assert pool.restarts >= 1 and pool._actors[0] is not victim
    finally:
        ray.shutdown()
    assert [r.episode_return for r in clean] == [r.episode_return for r in again]


def test_a_finished_run_without_checkpoints_is_kept_not_trained_again(tmp_path):
    # A committed run folder holds no checkpoints (they are not committed). A sweep resumed over
    # it once trained the trial afresh and replaced it; now the sweep keeps a trial that ran to
    # its iterations and was evaluated, and --resume refuses to start such a folder over.
    import shutil
    from dataclasses import replace

    from udssc_bench.es.sweep import finished_trial
    from udssc_bench.runs import CheckpointError

    out = small_run(tmp_path, "done", 2)
    shutil.rmtree(out / "checkpoints")
    before = (out / "metrics.jsonl").read_bytes()
    cfg = TrainConfig(iterations=2, eval_episodes=2, out=str(out))
    assert finished_trial(out, cfg)["iteration"] == 2
    assert finished_trial(out, replace(cfg, iterations=3)) is None  # more to train
    assert finished_trial(out, replace(cfg, eval_episodes=5)) is None  # evaluated otherwise
    with pytest.raises(CheckpointError, match="2 iterations of metrics but no checkpoint"):
        small_run(tmp_path, "done", 3, resume=True)
    assert (out / "metrics.jsonl").read_bytes() == before
