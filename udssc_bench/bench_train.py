"""``udssc-bench bench --train``: what an ES iteration costs against the bare SUMO steps in it.

Per configuration (scene, observation type, number of agents), measured side by side in one
run, on one SUMO backend:

- **bare SUMO**: SUMO's own steps on the same network and vehicles (as ``bench``), per step;
- **one candidate episode in one process** (one worker's view), split into the env's steps,
  the policy's decisions (all agents of a step in one call, single thread), the θ handling
  (ε regenerated from its counters, θ + σ·ε, loaded into the network), and the messages a
  worker exchanges (θ to the worker, the result back, through a real pipe);
- **an iteration on the real pool** (``workers`` processes): one ES iteration's episodes (the
  candidates and IDM) after a warm-up iteration, its wall time against the bare SUMO time of
  its simulated steps shared over the workers;
- **start-up**: a fresh process's first episode against its second one (compiled kernels,
  imports, the first network).

Every time is reported as a ratio against bare SUMO from the same run.
"""

from __future__ import annotations

import pickle
import subprocess
import sys
import threading
import time
from typing import Any

import numpy as np

from udssc_bench.bench import bare_step_s, text_table
from udssc_bench.es.noise import CandidateNoise
from udssc_bench.es.strategy import ESConfig
from udssc_bench.evaluation.pool import Task, TaskResult, ThetaMsg, WorkerSpec, make_pool
from udssc_bench.evaluation.rollout import live_observations
from udssc_bench.nets import build_policy, initial_parameters, policy_config_for
from udssc_bench.registry import make, resolve

TRAIN_ALPHA = 0.7


def _episode_split(env, policy, theta: np.ndarray, sigma: float, seed: int) -> dict[str, float]:
    """One candidate episode, each part timed [s]."""
    t = time.perf_counter()
    policy.set_flat(CandidateNoise(0, 1, sigma)(theta, 0, 1.0))
    theta_s = time.perf_counter() - t
    env_s = policy_s = 0.0
    t = time.perf_counter()
    obs, _ = env.reset(seed=seed)
    env_s += time.perf_counter() - t
    while env.agents:
        t = time.perf_counter()
        act = policy.act(live_observations(env, obs))
        t2 = time.perf_counter()
        obs, *_ = env.step(act)
        t3 = time.perf_counter()
        policy_s += t2 - t
        env_s += t3 - t2
    return {"env_s": env_s, "policy_s": policy_s, "theta_s": theta_s, "sim_steps": env.sim_steps}


def _message_s(theta: np.ndarray, result: TaskResult) -> float:
    """θ through a real pipe to a reader thread and a result back, pickled as the pool does [s]."""
    import multiprocessing as mp

    a, b = mp.Pipe()
    msg = ("theta", ThetaMsg(1, theta, CandidateNoise(0, 1, 0.01)))
    got: list[Any] = []

    def reader() -> None:
        got.append(b.recv())
        b.send(("ok", result))

    th = threading.Thread(target=reader)
    t = time.perf_counter()
    th.start()
    a.send(msg)
    a.recv()
    th.join()
    out = time.perf_counter() - t
    a.close()
    b.close()
    return out


def _startup(env_id: str, cfg: dict[str, Any]) -> dict[str, float]:
    """A fresh interpreter's first and second episode of the env with the policy [s]."""
    code = (
        "import json, time, sys\n"
        "t0 = time.perf_counter()\n"
        "from udssc_bench.bench_train import _fresh_process_episodes\n"
        f"print(json.dumps(_fresh_process_episodes({env_id!r}, {cfg!r}, t0)))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    import json

    return json.loads(out.stdout.strip().splitlines()[-1])


def _fresh_process_episodes(env_id: str, cfg: dict[str, Any], t0: float) -> dict[str, float]:
    """(Run in a fresh process.) Imports, the first episode and the second, each timed [s]."""
    import torch

    torch.set_num_threads(1)
    env = make(env_id, **cfg)
    policy = build_policy(policy_config_for(env.config))
    imports_s = time.perf_counter() - t0
    times = []
    for seed in (1, 2):
        t = time.perf_counter()
        obs, _ = env.reset(seed=seed)
        while env.agents:
            obs, *_ = env.step(policy.act(live_observations(env, obs)))
        times.append(time.perf_counter() - t)
    env.close()
    return {"imports_s": imports_s, "first_episode_s": times[0], "second_episode_s": times[1]}


def bench_training(
    env_id: str,
    observation: str = "raster",
    n_agents: int = 1,
    workers: int = 2,
    pairs: int = 8,
    **config: Any,
) -> dict[str, Any]:
    """The figures of one configuration (see the module docstring)."""
    import torch

    torch.set_num_threads(1)
    env_id = resolve(env_id)
    cfg = {"alpha": TRAIN_ALPHA, "observation": observation, "n_agents": n_agents, **config}
    env = make(env_id, **cfg)
    try:
        pol_cfg = policy_config_for(env.config)
        policy = build_policy(pol_cfg)
        theta = initial_parameters(pol_cfg, 0)
        bare = [bare_step_s(env)]
        split = _episode_split(env, policy, theta, 0.01, 1_000_001)  # warm
        split = _episode_split(env, policy, theta, 0.01, 1_000_002)
        bare.append(bare_step_s(env))
        result = TaskResult(0.0, False, 300, split["sim_steps"], 0.0, 0, {"metrics": {}})
        msg_s = min(_message_s(theta, result) for _ in range(5))
        theta_bytes = len(pickle.dumps(ThetaMsg(1, theta, CandidateNoise(0, 1, 0.01))))
    finally:
        env.close()
    bare_s = float(np.median(bare))
    steps = split["sim_steps"]
    per_bare = bare_s * steps
    out: dict[str, Any] = {
        "env": env_id,
        "observation": observation,
        "agents": n_agents,
        "params": int(theta.size),
        "bare_sumo_step_us": 1e6 * bare_s,
        "episode_sim_steps": steps,
        "env_over_bare": split["env_s"] / per_bare,
        "policy_over_bare": split["policy_s"] / per_bare,
        "theta_over_bare": split["theta_s"] / per_bare,
        "messages_over_bare": msg_s / per_bare,
        "episode_over_bare": (split["env_s"] + split["policy_s"] + split["theta_s"] + msg_s)
        / per_bare,
        "policy_ms_per_decision": 1e3
        * split["policy_s"]
        / (steps / env.config.sim_steps_per_action),
        "theta_message_bytes": theta_bytes,
    }
    out.update(_iteration(env_id, cfg, pol_cfg, theta, workers, pairs, bare_s))
    st = _startup(env_id, cfg)
    out.update(
        {
            "fresh_imports_s": st["imports_s"],
            "fresh_first_over_second": st["first_episode_s"] / st["second_episode_s"],
        }
    )
    return out


def _iteration(
    env_id: str, cfg: dict, pol_cfg, theta: np.ndarray, workers: int, pairs: int, bare_s: float
) -> dict[str, float]:
    """A real iteration on the pool (after a warm-up one): wall time, and its ratio to the bare
    SUMO time of its simulated steps shared over the workers."""
    es = ESConfig(pairs=pairs)
    spec = WorkerSpec(env_id, cfg, pol_cfg.to_dict())
    walls, ratios = [], []
    with make_pool(spec, workers, "local") as pool:
        for it in range(2):
            msg = ThetaMsg(it + 1, theta, CandidateNoise(0, it, es.sigma))
            seed = 1_000_000 + it
            tasks = [Task("candidate", seed, i, s) for i in range(pairs) for s in (1.0, -1.0)]
            tasks.append(Task("idm", seed))
            t = time.perf_counter()
            pool.set_theta(msg)
            res = pool.run(tasks)
            wall = time.perf_counter() - t
            sim = sum(r.sim_steps for r in res)
            walls.append(wall)
            ratios.append(wall * workers / (sim * bare_s))
    return {"iteration_s": walls[-1], "iteration_over_bare": ratios[-1], "workers": workers}


def format_train_table(rows: list[dict]) -> str:
    """A plain-text table of the training bench (ratios against bare SUMO in the same run)."""
    cols = [
        ("env", "env", "{}"),
        ("observation", "obs", "{}"),
        ("agents", "agents", "{}"),
        ("env_over_bare", "env", "{:.2f}×"),
        ("policy_over_bare", "policy", "{:.2f}×"),
        ("theta_over_bare", "θ", "{:.3f}×"),
        ("messages_over_bare", "messages", "{:.3f}×"),
        ("episode_over_bare", "episode", "{:.2f}×"),
        ("iteration_over_bare", "iteration (pool, ≤3×)", "{:.2f}×"),
        ("iteration_s", "iteration s", "{:.1f}"),
        ("policy_ms_per_decision", "ms/decision", "{:.2f}"),
        ("fresh_first_over_second", "fresh 1st/2nd ep (≤1.5)", "{:.2f}"),
    ]
    return text_table(rows, cols)
