"""``udssc-bench train``: shared-parameter ES on one env, local process pool or Ray.

Per iteration every candidate θ ± σ·εᵢ plays one episode on the same seed (common random numbers:
candidates differ only in their parameters), plus one IDM (α = 0) episode on that seed for the
paired "improvement over IDM", plus, with probability ``eval_prob`` per candidate slot, episodes
of θ itself. All randomness derives from (seed, iteration), so ``--resume`` continues exactly.

Every ``validate_every`` iterations θ plays the validation seeds (disjoint from training and
evaluation seeds) and the best θ so far is kept: ES on this problem can find a good θ and then
drift away from it (seen on Cross), so the trial keeps its best, as the seed's "best kept". A run
that starts from a policy file (``init_policy``, a warm start) validates that start first, so it
is kept unless a later θ beats it on the validation seeds.

Run folder: ``config.json``, ``metrics.jsonl`` (one line per iteration), ``checkpoints/iter_N``
(.safetensors + .json), ``policy.safetensors`` + ``policy.json`` (the kept θ, with the iteration
it comes from and its evaluation on fixed seeds against IDM), ``learning_curve.png``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from udssc_bench.es.config import (
    TRAIN_SEED_BASE,
    VALIDATION_SEED_BASE,
    TrainConfig,
    run_dir,
)
from udssc_bench.es.lagrange import episode_cost
from udssc_bench.es.strategy import OpenAIES
from udssc_bench.evaluation.paired import evaluate_theta
from udssc_bench.evaluation.pool import Task, ThetaMsg, WorkerSpec, make_pool
from udssc_bench.evaluation.stats import improvement
from udssc_bench.evaluation.verdict import run_verdict, verdict_levels
from udssc_bench.nets import PolicyConfig, initial_parameters, policy_config_for
from udssc_bench.plots import plot_learning_curve
from udssc_bench.provenance import provenance
from udssc_bench.registry import config_class, resolve
from udssc_bench.runs import CheckpointError, RunFolder, init_theta, run_metadata

CHECKPOINT_KEYS = ("theta", "adam_m", "adam_v", "adam_t")
"""what an ES checkpoint must hold to resume (θ and Adam's moments and step)"""


def episode_seed(run_seed: int, iteration: int) -> int:
    """The seed every episode of an iteration plays."""
    return TRAIN_SEED_BASE + 10_000 * run_seed + iteration


def iteration_perturbation(cfg: TrainConfig, iteration: int) -> tuple[tuple[str, object], ...]:
    """The perturbation every episode of an iteration meets (``--randomize``; none without)."""
    if cfg.randomize is None:
        return ()
    from udssc_bench.perturbations.presets import draw

    rng = np.random.default_rng([cfg.seed, iteration, 26])
    return tuple(sorted(draw(cfg.randomize, rng).items()))


def _tasks(cfg: TrainConfig, es: OpenAIES, iteration: int) -> list[Task]:
    seed = episode_seed(cfg.seed, iteration)
    p = iteration_perturbation(cfg, iteration)
    cands = es.ask()
    tasks = [Task("candidate", seed, c.index, c.sign, perturb=p) for c in cands]
    draws = np.random.default_rng([cfg.seed, iteration, 7]).random(len(cands))
    tasks += [Task("theta", seed, perturb=p) for _ in range(int((draws < cfg.es.eval_prob).sum()))]
    tasks.append(Task("idm", seed, perturb=p))
    return tasks


def train(cfg: TrainConfig) -> Path:
    """Run ES; returns the run folder. Ctrl-C stops at the last finished iteration, keeps its
    checkpoint, the metrics, the learning curve and a policy file, and raises
    :class:`~udssc_bench.interrupts.Interrupted`."""
    from tqdm import tqdm

    from udssc_bench.interrupts import Interrupted, sigint_guard

    env_id = resolve(cfg.env)
    env_cfg = config_class(env_id).from_kwargs(**cfg.env_config)  # validates before any work
    pol_cfg = policy_config_for(env_cfg)
    out = run_dir(cfg)
    run = RunFolder(out)
    theta0 = (
        initial_parameters(pol_cfg, cfg.seed)
        if cfg.init_policy is None
        else init_theta(Path(cfg.init_policy), pol_cfg)
    )
    es = OpenAIES(theta0, cfg.es, cfg.seed)
    best = Best(es.theta.copy(), -np.inf, 0)
    run.claim(cfg.resume)
    metrics = _resume(run, es, best) if cfg.resume else []
    meta = run_metadata(cfg.to_dict(), env_id, env_cfg, pol_cfg)
    run.write_config(meta)
    run.write_metrics(metrics)

    spec = WorkerSpec(env_id, env_cfg.to_dict(), pol_cfg.to_dict())
    bar = tqdm(
        total=cfg.iterations,
        initial=es.iteration,
        desc=f"ES {env_id}",
        unit="it",
        disable=not cfg.progress,
    )
    recorders: list = []
    with (
        sigint_guard() as guard,
        make_pool(spec, cfg.workers, cfg.backend, cfg.ray_address) as pool,
    ):
        try:
            if cfg.validate_every and cfg.init_policy and es.iteration == 0:
                best.offer(pool, es, cfg)  # a warm start competes: training must beat it
            while es.iteration < cfg.iterations:
                row = _iteration(cfg, es, pool, best, guard, run, meta, metrics)
                if row["worker_restarts"] > (
                    metrics[-2]["worker_restarts"] if len(metrics) > 1 else 0
                ):
                    bar.write(
                        f"iteration {row['iteration']}: a worker died and was replaced "
                        f"({row['worker_restarts']} restarts so far)"
                    )
                if cfg.rerun_every and es.iteration % cfg.rerun_every == 0:
                    recorders.append(_record_in_background(spec, es.theta, es.iteration, out))
                bar.update(1)
                bar.set_postfix(_postfix(row))
        except KeyboardInterrupt:
            bar.close()
            with guard.critical():
                _keep_interrupted(run, es, meta, best, metrics, env_id, env_cfg)
            raise Interrupted(
                f"stopped after iteration {es.iteration} of {cfg.iterations}; kept its checkpoint, "
                f"metrics.jsonl, learning_curve.png and policy.safetensors in {out}"
            ) from None
        bar.close()
        with guard.critical():
            if cfg.validate_every and es.iteration % cfg.validate_every:
                best.offer(pool, es, cfg)  # the last θ competes too (not checkpointed)
            theta = best.theta if cfg.validate_every else es.theta
            final = evaluate_theta(pool, theta, list(range(cfg.eval_episodes)))
            verdict = None
            if cfg.verdict_seeds:
                if cfg.progress:
                    n = cfg.verdict_seeds
                    print(
                        f"verdict: the final policy and IDM on {n} held-out seeds", file=sys.stderr
                    )
                verdict = run_verdict(pool, theta, cfg.verdict_seeds, env_cfg)
                run.write_verdict({**verdict, **provenance()})
    for proc in recorders:
        proc.join()
    chosen = {
        "selected_iteration": best.iteration if cfg.validate_every else es.iteration,
        "validation_return": best.score if cfg.validate_every else None,
    }
    run.write_policy(theta, {**meta, "iteration": es.iteration, **chosen, "evaluation": final})
    plot_learning_curve(
        metrics,
        out / "learning_curve.png",
        title=f"{env_id}, α = {env_cfg.alpha}",
        levels=verdict_levels(verdict) if verdict else (),
    )
    return out


def _resume(run: RunFolder, es: OpenAIES, best: Best) -> list[dict]:
    """Load the newest checkpoint that reads back whole (naming any damaged newer ones) into
    ``es`` and ``best``; the metrics up to it. A run folder without checkpoints starts afresh."""
    import sys

    found = run.latest(CHECKPOINT_KEYS, es.theta.size)
    if found is None:
        done = run.read_metrics()
        if done:  # a run without its checkpoints (e.g. committed): starting over would erase it
            raise CheckpointError(
                f"{run.path} holds {len(done)} iterations of metrics but no checkpoint: nothing "
                "to resume from, and starting over here would replace that run; train into "
                "another --out, or move the folder away first"
            )
        return []
    path, tensors, bad = found
    for p, why in bad:
        print(
            f"udssc-bench train: {p.name} is damaged ({why}); resuming from {path.name}",
            file=sys.stderr,
        )
    es.theta = tensors["theta"].copy()
    es.opt.load({"m": tensors["adam_m"], "v": tensors["adam_v"], "t": tensors["adam_t"]})
    if "best_theta" in tensors:
        best.theta = tensors["best_theta"].copy()
        best.score = float(tensors["best_score"][0])
        best.iteration = int(tensors["best_iteration"][0])
    if es.lagrangian is not None and "lagrange" in tensors:
        es.lagrangian.value = float(tensors["lagrange"][0])
    return run.read_metrics()[: es.iteration]


def _iteration(
    cfg: TrainConfig,
    es: OpenAIES,
    pool,
    best: Best,
    guard,
    run: RunFolder,
    meta: dict,
    metrics: list[dict],
) -> dict:
    """One ES iteration: the episodes (Ctrl-C stops them at once), then the update, validation,
    metrics and checkpoint as one critical section (Ctrl-C waits for its end)."""
    it = es.iteration
    t0 = time.perf_counter()
    pool.set_theta(ThetaMsg(it, es.theta, es.candidate_noise()))
    tasks = _tasks(cfg, es, it)
    res = pool.run(tasks)
    with guard.critical():
        n = cfg.es.population
        returns = np.array([r.episode_return for r in res[:n]])
        collided = np.array([r.collided for r in res[:n]])
        costs = np.array([episode_cost(r.extra["metrics"], r.collided) for r in res[:n]])
        stats = es.tell(es.ask(), returns, collided, costs)
        wall = time.perf_counter() - t0
        idm = res[-1].episode_return
        row = {
            "iteration": it + 1,
            "episode_seed": tasks[0].seed,
            "mean_return": float(returns.mean()),
            "max_return": float(returns.max()),
            "min_return": float(returns.min()),
            "collisions": int(collided.sum()),
            "mean_cost": float(costs.mean()),
            "idm_return": idm,
            "improvement_over_idm": improvement(float(returns.mean()), idm),
            "theta_returns": [r.episode_return for r in res[n:-1]],
            "episodes_per_s": len(res) / wall,
            "env_steps_per_s": sum(r.sim_steps for r in res) / wall,
            "wall_s": wall,
            **stats,
        }
        if tasks[0].perturb:  # --randomize: what this iteration's episodes met
            row["perturb"] = dict(tasks[0].perturb)
        if cfg.validate_every and es.iteration % cfg.validate_every == 0:
            row["validation_return"] = best.offer(pool, es, cfg)
        row["worker_restarts"] = pool.restarts
        metrics.append(row)
        run.write_metrics(metrics)
        if es.iteration % cfg.checkpoint_every == 0 or es.iteration == cfg.iterations:
            _checkpoint(run, es, meta, best)
    return row


def _postfix(row: dict) -> dict[str, str]:
    post = {
        "mean": f"{row['mean_return']:.1f}",
        "max": f"{row['max_return']:.1f}",
        "vs_idm": f"{100 * (row['improvement_over_idm'] or 0):+.0f}%",
        "eps": f"{row['episodes_per_s']:.1f}/s",
    }
    if row["worker_restarts"]:
        post["restarts"] = str(row["worker_restarts"])
    return post


def _keep_interrupted(
    run: RunFolder,
    es: OpenAIES,
    meta: dict,
    best: Best,
    metrics: list[dict],
    env_id: str,
    env_cfg,
) -> None:
    """What an interrupted run keeps: the last finished iteration's checkpoint, the metrics, the
    learning curve and a policy file (the best validated θ so far, not evaluated)."""
    if es.iteration == 0:
        return
    _checkpoint(run, es, meta, best)
    run.write_metrics(metrics)
    keep_best = best.iteration > 0
    run.write_policy(
        best.theta if keep_best else es.theta,
        {
            **meta,
            "iteration": es.iteration,
            "interrupted": True,
            "selected_iteration": best.iteration if keep_best else es.iteration,
            "validation_return": best.score if keep_best else None,
            "evaluation": {},
        },
    )
    plot_learning_curve(
        metrics,
        run.path / "learning_curve.png",
        title=f"{env_id}, α = {env_cfg.alpha} (interrupted)",
    )


class Best:
    """The best θ seen on the validation seeds (collision-free episodes rank first)."""

    def __init__(self, theta: np.ndarray, score: float, iteration: int) -> None:
        self.theta, self.score, self.iteration = theta, score, iteration

    def offer(self, pool, es: OpenAIES, cfg: TrainConfig) -> float:
        """Validate the current θ; keep it if it beats the best so far. Returns its score."""
        seeds = [VALIDATION_SEED_BASE + k for k in range(cfg.validation_episodes)]
        pool.set_theta(ThetaMsg(-2, es.theta))
        res = pool.run([Task("theta", s) for s in seeds])
        score = float(np.mean([r.episode_return for r in res]))
        if any(r.collided for r in res):
            score -= 1e6  # below every collision-free θ, as in the ES ranking
        limit = cfg.es.cost_limit
        if limit is not None:  # constrained ES: a θ over the cost limit ranks below those within
            cost = np.mean([episode_cost(r.extra["metrics"], r.collided) for r in res])
            score -= 1e5 if cost > limit else 0.0
        if score > self.score:
            self.theta, self.score, self.iteration = es.theta.copy(), score, es.iteration
        return score


def _record_theta(spec: WorkerSpec, theta: np.ndarray, path: str) -> None:
    import torch

    from udssc_bench.nets import build_policy
    from udssc_bench.registry import make
    from udssc_bench.replay import record_episode

    torch.set_num_threads(1)
    policy = build_policy(PolicyConfig.from_dict(spec.policy_config))
    policy.set_flat(theta)
    env = make(spec.env_id, **spec.env_config)
    try:
        record_episode(env, policy.act, seed=0, out=Path(path))
    finally:
        env.close()


def _record_in_background(spec: WorkerSpec, theta: np.ndarray, iteration: int, out: Path):
    """Record an evaluation episode of θ (seed 0) in its own process, off the workers' path."""
    import multiprocessing as mp

    path = out / "rerun" / f"iter_{iteration:05d}.rrd"
    proc = mp.get_context("spawn").Process(
        target=_record_theta, args=(spec, theta.copy(), str(path)), daemon=True
    )
    proc.start()
    return proc


def _checkpoint(run: RunFolder, es: OpenAIES, meta: dict, best: Best) -> None:
    st = es.opt.state()
    tensors = {
        "theta": es.theta,
        "adam_m": st["m"],
        "adam_v": st["v"],
        "adam_t": st["t"],
        "best_theta": best.theta,
        "best_score": np.array([best.score]),
        "best_iteration": np.array([best.iteration], dtype=np.int64),
        **({} if es.lagrangian is None else {"lagrange": np.array([es.lagrangian.value])}),
    }
    run.checkpoint(es.iteration, tensors, meta)
