"""``udssc-bench train --algo ppo``: PPO with parameters shared across agents, on TorchRL.

Why TorchRL: its ``PettingZooWrapper`` takes our parallel envs as they are (agents grouped into
one tensor dimension, so one network serves every agent), its PPO loss and GAE are maintained
upstream, and it runs on the torch this project already uses; RLlib would bring a second
framework and its own process model next to our worker pools.

The actor is the project's own network (:mod:`udssc_bench.nets`, a CNN for images, an MLP for
vectors): its pre-squash output is the mean of a Gaussian, squashed by tanh to t ∈ (−1, 1), which
the env maps to a₊ = 3t above 0 and 5t below, exactly as the network's deterministic forward
does. So the trained actor is a ``policy.safetensors`` that ``evaluate``, ``export`` and ``score``
take like an ES policy. The critic is a second network of the same shape on each agent's own
observation (independent PPO with shared parameters). TorchRL's wrapper wants the agent set
fixed for the episode: with open traffic (the open city, the merge, the roundabout, the
bottleneck) every possible agent is padded for the whole episode
(:func:`udssc_bench.wrappers.pad_agents`) and only the agent-steps of present agents enter the
loss (:func:`present_steps`).

Run folder as for ES: ``config.json``, ``metrics.jsonl``, ``checkpoints/iter_N.safetensors`` (actor,
critic and Adam state), ``policy.safetensors`` + ``policy.json`` (the actor, evaluated on the
protocol seeds against IDM), ``learning_curve.png``; ``--resume`` restores networks and
optimizer (the collector starts a fresh episode).
"""

from __future__ import annotations

import logging
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from udssc_bench.evaluation.verdict import verdict_levels
from udssc_bench.nets import FlatPolicy, PolicyConfig, build_policy
from udssc_bench.ppo.config import PPOConfig, PPOTrainConfig, run_dir
from udssc_bench.registry import config_class, resolve
from udssc_bench.runs import RunFolder, init_theta, run_metadata

CHECKPOINT_KEYS = ("theta", "critic", "log_std")
"""what a PPO checkpoint must hold to resume (actor, critic, the action noise; the optimiser's
state is restored where present)"""


def quiet_torchrl() -> None:
    """Send TorchRL's console log to stderr, warnings only.

    TorchRL installs its own handler on ``sys.stdout`` at import (INFO level), which would put
    log lines in front of ``--json`` output. Call after importing torchrl.
    """
    log = logging.getLogger("torchrl")
    log.setLevel(logging.WARNING)
    for handler in log.handlers:
        if type(handler) is logging.StreamHandler:  # its own, not a test runner's capture
            handler.setStream(sys.__stderr__)


def unit_actions(env):
    """``env`` with actions t ∈ [−1, 1], mapped to a₊ = a_max·t (t ≥ 0) or |a_min|·t (t < 0): the
    nets' squash, so a PPO actor is a ``nets`` policy."""
    from gymnasium import spaces
    from pettingzoo.utils.wrappers import BaseParallelWrapper

    cfg = env.config
    hi, lo = cfg.accel_max_mps2, -cfg.accel_min_mps2
    unit = spaces.Box(-1.0, 1.0, (1,), np.float32)

    class UnitActions(BaseParallelWrapper):
        def action_space(self, agent: str):
            return unit

        def step(self, actions: dict[str, Any]):
            mapped = {}
            for a, t in actions.items():
                t = np.clip(np.asarray(t, dtype=np.float64).reshape(1), -1.0, 1.0)
                mapped[a] = np.where(t >= 0, hi * t, lo * t).astype(np.float32)
            return self.env.step(mapped)

    return UnitActions(env)


class _Flat(nn.Module):
    """A nets policy's pre-squash output over any leading dims: (..., *obs) → (..., 1)."""

    def __init__(self, net: FlatPolicy, n_obs_dims: int) -> None:
        super().__init__()
        self.net, self.k = net, n_obs_dims

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        lead = obs.shape[: obs.dim() - self.k]
        out = self.net.features(obs.reshape(-1, *obs.shape[obs.dim() - self.k :]))
        return out.reshape(*lead, 1)


class _LocScale(nn.Module):
    def __init__(self, body: _Flat, init_log_std: float) -> None:
        super().__init__()
        self.body = body
        self.log_std = nn.Parameter(torch.full((1,), init_log_std))

    def forward(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        loc = self.body(obs)
        return loc, self.log_std.exp().expand_as(loc)


def make_env(cfg: PPOTrainConfig):
    """The TorchRL env: our env with unit actions, agents in one group."""
    from torchrl.envs import RewardSum, TransformedEnv
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper

    quiet_torchrl()

    from udssc_bench.registry import make

    env_id = resolve(cfg.env)
    raw = make(env_id, **cfg.env_config)
    driven = raw
    if cfg.randomize is not None:
        from udssc_bench.perturbations.randomized import Randomized

        driven = Randomized(raw, cfg.randomize, cfg.seed)
    driven = unit_actions(driven)
    if raw.open_traffic():  # a fixed agent set: the absent ones padded, left out of the loss
        from udssc_bench.wrappers import pad_agents

        driven = pad_agents(driven)
    wrapped = PettingZooWrapper(
        env=driven,
        use_mask=False,
        categorical_actions=False,
        return_state=False,
        done_on_any=True,
        seed=cfg.seed,
    )
    group = next(iter(wrapped.group_map))
    env = TransformedEnv(
        wrapped, RewardSum(in_keys=[(group, "reward")], out_keys=[(group, "episode_reward")])
    )
    return env, group, raw


def present_steps(batch, group: str):
    """Open traffic (agents padded by :func:`udssc_bench.wrappers.pad_agents`): the batch's
    agent-steps of the agents that were present, flattened to one batch dimension (M,), with
    their advantages and value targets; None with a fixed agent set (every agent-step counts).
    An absent agent's observation is all zeros and its action is ignored: its steps would only
    add noise to the policy gradient and the critic."""
    from tensordict import TensorDict

    key = (group, "info", "present")
    if key not in batch.keys(include_nested=True):
        return None
    mask = batch.get(key) > 0.5  # (T, A): present when it observed and acted
    out = {group: batch.get(group)[mask]}
    for name in ("advantage", "value_target"):
        out[name] = batch.get(name)[mask]
    return TensorDict(out, batch_size=[int(mask.sum())])


def _modules(env, group: str, pol_cfg: PolicyConfig, ppo: PPOConfig):
    from tensordict.nn import TensorDictModule
    from torchrl.modules import ProbabilisticActor, TanhNormal

    k = len(pol_cfg.obs_shape)
    actor_net = build_policy(pol_cfg)
    critic_net = build_policy(pol_cfg)
    obs_key = (group, "observation")
    actor = ProbabilisticActor(
        TensorDictModule(
            _LocScale(_Flat(actor_net, k), ppo.init_log_std),
            in_keys=[obs_key],
            out_keys=[(group, "loc"), (group, "scale")],
        ),
        in_keys=[(group, "loc"), (group, "scale")],
        out_keys=[(group, "action")],
        spec=env.full_action_spec[group, "action"],
        distribution_class=TanhNormal,
        distribution_kwargs={"low": -1.0, "high": 1.0},
        return_log_prob=True,
    )
    critic = TensorDictModule(
        _Flat(critic_net, k), in_keys=[obs_key], out_keys=[(group, "state_value")]
    )
    return actor, critic, actor_net, critic_net


def train(cfg: PPOTrainConfig) -> Path:
    """Run PPO; returns the run folder (see the module docstring)."""
    from torchrl.collectors import Collector
    from torchrl.data import LazyTensorStorage, ReplayBuffer
    from torchrl.data.replay_buffers.samplers import SamplerWithoutReplacement
    from torchrl.objectives import ClipPPOLoss, ValueEstimators
    from tqdm import tqdm

    from udssc_bench.interrupts import Interrupted, sigint_guard
    from udssc_bench.nets import policy_config_for

    torch.manual_seed(cfg.seed)
    env_id = resolve(cfg.env)
    env_cfg = config_class(env_id).from_kwargs(**cfg.env_config)
    pol_cfg = policy_config_for(env_cfg)
    out = run_dir(cfg)
    # a file of another network is refused before the run folder is claimed
    start_theta = init_theta(Path(cfg.init_policy), pol_cfg) if cfg.init_policy else None
    run = RunFolder(out)
    run.claim(cfg.resume)
    env, group, raw = make_env(cfg)
    actor, critic, actor_net, critic_net = _modules(env, group, pol_cfg, cfg.ppo)
    loss = ClipPPOLoss(
        actor,
        critic,
        clip_epsilon=cfg.ppo.clip_epsilon,
        entropy_coeff=cfg.ppo.entropy_coef,
        normalize_advantage=True,
    )
    loss.set_keys(
        reward=(group, "reward"),
        action=(group, "action"),
        value=(group, "state_value"),
        done=(group, "done"),
        terminated=(group, "terminated"),
    )
    loss.make_value_estimator(ValueEstimators.GAE, gamma=cfg.ppo.gamma, lmbda=cfg.ppo.lmbda)
    optim = torch.optim.Adam(loss.parameters(), lr=cfg.ppo.lr)
    metrics: list[dict] = []
    start = 0
    lagrangian = None
    if cfg.ppo.cost_limit is not None:
        from udssc_bench.es.lagrange import Lagrangian

        lagrangian = Lagrangian(cfg.ppo.cost_limit, cfg.ppo.lagrange_lr)
    steps_per_episode = env_cfg.horizon_steps // env_cfg.sim_steps_per_action
    if cfg.resume and (found := run.latest(CHECKPOINT_KEYS, actor_net.n_params)):
        start, metrics = _restore(found[1], run, actor, critic_net, optim, actor_net)
        if lagrangian is not None and "lagrange" in found[1]:
            lagrangian.value = float(found[1]["lagrange"][0])
    elif start_theta is not None:
        actor_net.set_flat(start_theta)
    meta = run_metadata(cfg.to_dict(), env_id, env_cfg, pol_cfg, algo="ppo")
    run.write_config(meta)
    n = cfg.ppo.frames_per_batch
    collector = Collector(
        env,
        actor,
        frames_per_batch=n,
        total_frames=n * (cfg.iterations - start),
        auto_register_policy_transforms=False,  # no recurrent parts
    )
    # a fixed agent set stores n rows of every agent; with padded agents (open traffic) the
    # present agent-steps, up to n per agent
    rows = n * len(env.group_map[group]) if raw.open_traffic() else n
    buffer = ReplayBuffer(
        storage=LazyTensorStorage(rows),
        sampler=SamplerWithoutReplacement(),
        batch_size=cfg.ppo.minibatch,
    )
    bar = tqdm(
        total=cfg.iterations,
        initial=start,
        desc=f"PPO {env_id}",
        unit="it",
        disable=not cfg.progress,
    )
    t0 = time.perf_counter()
    last = start
    with sigint_guard() as guard:
        try:
            for it, batch in enumerate(collector, start + 1):
                with guard.critical():  # an update and its checkpoint finish whole
                    lam = lagrangian.value if lagrangian is not None else None
                    cost = penalise(batch, group, lam or 0.0) * steps_per_episode
                    with torch.no_grad():
                        loss.value_estimator(
                            batch,
                            params=loss.critic_network_params,
                            target_params=loss.target_critic_network_params,
                        )
                    steps = present_steps(batch, group)
                    buffer.empty()
                    buffer.extend(batch.reshape(-1) if steps is None else steps)
                    size = n if steps is None else len(steps)
                    for _ in range(max(cfg.ppo.epochs * size // cfg.ppo.minibatch, 1)):
                        parts = loss(buffer.sample())
                        total = (
                            parts["loss_objective"] + parts["loss_critic"] + parts["loss_entropy"]
                        )
                        optim.zero_grad()
                        total.backward()
                        nn.utils.clip_grad_norm_(loss.parameters(), cfg.ppo.max_grad_norm)
                        optim.step()
                    collector.update_policy_weights_()
                    done = batch.get(("next", group, "done"))
                    ends = batch.get(("next", group, "episode_reward"))[done]
                    row = {
                        "iteration": it,
                        "frames": it * n,
                        "mean_return": float(ends.mean()) if ends.numel() else None,
                        "episodes": int(done.any(-1).sum()) // max(done.shape[-2], 1),
                        "loss_objective": float(parts["loss_objective"].detach()),
                        "loss_critic": float(parts["loss_critic"].detach()),
                        "log_std": float(actor.module[0].module.log_std.detach()),
                        "mean_cost": cost,
                        "wall_s": time.perf_counter() - t0,
                    }
                    if lagrangian is not None:
                        row["lagrange"] = lam  # the λ this batch was penalised with
                        lagrangian.update(cost)
                    metrics.append(row)
                    run.write_metrics(metrics)
                    if it % cfg.checkpoint_every == 0 or it == cfg.iterations:
                        _checkpoint(run, it, actor_net, critic_net, actor, optim, meta, lagrangian)
                last = it
                bar.update(1)
                if row["mean_return"] is not None:
                    bar.set_postfix(ret=f"{row['mean_return']:.1f}")
                if cfg.time_budget_s and row["wall_s"] >= cfg.time_budget_s:
                    _checkpoint(run, it, actor_net, critic_net, actor, optim, meta, lagrangian)
                    break
        except KeyboardInterrupt:  # during a collection: the networks are the last update's
            bar.close()
            saved = "nothing was written"
            if last:
                with guard.critical():
                    _checkpoint(run, last, actor_net, critic_net, actor, optim, meta, lagrangian)
                    meta_i = {**meta, "iteration": last, "interrupted": True, "evaluation": {}}
                    run.write_policy(actor_net.get_flat(), meta_i)
                    _curve(metrics, out, f"PPO {env_id}, α = {env_cfg.alpha} (interrupted)")
                saved = (
                    f"stopped after iteration {last} of {cfg.iterations}; kept its checkpoint, "
                    f"metrics.jsonl, learning_curve.png and policy.safetensors in {out}"
                )
            collector.shutdown()
            env.close()
            raise Interrupted(saved) from None
    bar.close()
    collector.shutdown()
    env.close()
    theta = actor_net.get_flat()
    final, verdict = _evaluate(cfg, env_id, env_cfg, pol_cfg, theta)
    if verdict is not None:
        from udssc_bench.provenance import provenance

        run.write_verdict({**verdict, **provenance()})
    last = metrics[-1]["iteration"] if metrics else 0
    run.write_policy(theta, {**meta, "iteration": last, "evaluation": final})
    levels = _levels(final) + (verdict_levels(verdict) if verdict else ())
    _curve(metrics, out, f"PPO {env_id}, α = {env_cfg.alpha}", levels)
    return out


def _curve(metrics: list[dict], out: Path, title: str, levels: tuple = ()) -> None:
    """The run's learning curve: the stochastic actor's finished episodes per batch, and
    ``levels`` (return, label) as horizontal lines."""
    from udssc_bench.plots import plot_learning_curve

    plot_learning_curve(
        [{"iteration": m["iteration"], "mean_return": m["mean_return"] or np.nan} for m in metrics],
        out / "learning_curve.png",
        title=title,
        mean_label="episodes finished in the batch (stochastic actor)",
        levels=levels,
    )


def _levels(final: dict) -> tuple[tuple[float, str], ...]:
    """The final evaluation as horizontal lines of the learning curve."""
    if not final or "policy_mean" not in final:
        return ()
    n = len(final.get("seeds", []))
    return (
        (final["idm_mean"], f"IDM, {n} evaluation seeds"),
        (final["policy_mean"], f"final actor (deterministic), {n} evaluation seeds"),
    )


def penalise(batch, group: str, lam: float) -> float:
    """PPO-Lagrangian's reward, in place: each agent's step reward less ``lam`` times its step
    cost (``infos[a]["cost"]``: seconds below the conflict TTC, + 10 on a collision), so the
    advantages and the critic see r − λ·c (Ray, Achiam & Amodei 2019; the episode returns the
    collector summed stay the env's own). Returns the batch's mean cost per agent-step."""
    cost = batch.get(("next", group, "info", "cost")).to(torch.float32)
    reward = batch.get(("next", group, "reward"))
    if lam:
        batch.set(("next", group, "reward"), reward - lam * cost.reshape(reward.shape))
    return float(cost.mean())


def _checkpoint(
    run: RunFolder, it: int, actor_net, critic_net, actor, optim, meta, lagrangian=None
) -> None:
    tensors = {
        "theta": actor_net.get_flat(),
        "critic": critic_net.get_flat(),
        "log_std": actor.module[0].module.log_std.detach().numpy().copy(),
    }
    if lagrangian is not None:
        tensors["lagrange"] = np.array([lagrangian.value], np.float64)
    for i, group in enumerate(optim.param_groups):
        for j, p in enumerate(group["params"]):
            st = optim.state.get(p, {})
            for k in ("exp_avg", "exp_avg_sq"):
                if k in st:
                    tensors[f"opt_{i}_{j}_{k}"] = st[k].detach().numpy().copy()
            if "step" in st:
                tensors[f"opt_{i}_{j}_step"] = np.array([float(st["step"])], np.float32)
    run.checkpoint(it, tensors, meta)


def _restore(
    tensors, run: RunFolder, actor, critic_net, optim, actor_net
) -> tuple[int, list[dict]]:
    actor_net.set_flat(tensors["theta"])
    critic_net.set_flat(tensors["critic"])
    with torch.no_grad():
        actor.module[0].module.log_std.copy_(torch.from_numpy(tensors["log_std"]))
    for i, group in enumerate(optim.param_groups):
        for j, p in enumerate(group["params"]):
            key = f"opt_{i}_{j}_"
            if key + "exp_avg" in tensors:
                optim.state[p] = {
                    "step": torch.tensor(float(tensors[key + "step"][0])),
                    "exp_avg": torch.from_numpy(tensors[key + "exp_avg"]).clone(),
                    "exp_avg_sq": torch.from_numpy(tensors[key + "exp_avg_sq"]).clone(),
                }
    metrics = run.read_metrics()
    it = max((m["iteration"] for m in metrics), default=0)
    return it, metrics


def _evaluate(
    cfg: PPOTrainConfig, env_id: str, env_cfg, pol_cfg: PolicyConfig, theta: np.ndarray
) -> tuple[dict[str, Any], dict[str, Any] | None]:
    """The deterministic actor and IDM on the evaluation seeds (paired), with intervals, and
    the verdict on held-out seeds (None: ``cfg.verdict_seeds`` is 0)."""
    from udssc_bench.evaluation.paired import evaluate_theta
    from udssc_bench.evaluation.pool import WorkerSpec, make_pool
    from udssc_bench.evaluation.verdict import run_verdict

    seeds = list(range(cfg.eval_episodes))
    spec = WorkerSpec(env_id, env_cfg.to_dict(), pol_cfg.to_dict())
    n = max(len(seeds), cfg.verdict_seeds)
    with make_pool(spec, max(1, min(cfg.workers, 2 * n)), "local") as pool:
        final = evaluate_theta(pool, theta, seeds)
        verdict = None
        if cfg.verdict_seeds:
            verdict = run_verdict(pool, theta, cfg.verdict_seeds, env_cfg)
        return final, verdict
