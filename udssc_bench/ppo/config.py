"""A PPO run's configuration; light (no torch or torchrl), so the CLI parses it before anything
heavy is imported."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from udssc_bench.registry import resolve
from udssc_bench.system import cpu_count


@dataclass(frozen=True)
class PPOConfig:
    """PPO hyper-parameters (the usual defaults for continuous control)."""

    lr: float = field(default=3e-4, metadata={"help": "Adam step size"})
    frames_per_batch: int = field(default=1200, metadata={"help": "env steps per iteration"})
    epochs: int = field(default=8, metadata={"help": "passes over each batch"})
    minibatch: int = field(default=300, metadata={"help": "env steps per gradient step"})
    gamma: float = field(default=0.99, metadata={"help": "discount per env step"})
    lmbda: float = field(default=0.95, metadata={"help": "GAE λ"})
    clip_epsilon: float = field(default=0.2, metadata={"help": "PPO ratio clip"})
    entropy_coef: float = field(default=1e-3, metadata={"help": "entropy bonus weight"})
    init_log_std: float = field(default=-1.0, metadata={"help": "initial log σ of the Gaussian"})
    max_grad_norm: float = field(default=1.0, metadata={"help": "gradient clipping"})
    cost_limit: float | None = field(
        default=None,
        metadata={
            "help": "PPO-Lagrangian: hold the mean episode cost (seconds below the conflict "
            "TTC, + 10 per collision) near this by a Lagrange multiplier; off when unset"
        },
    )
    lagrange_lr: float = field(
        default=0.05, metadata={"help": "the multiplier's dual step size, per iteration"}
    )

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class PPOTrainConfig:
    """One PPO training run."""

    env: str = "circle"
    env_config: dict[str, Any] = field(default_factory=lambda: {"alpha": 0.7})
    ppo: PPOConfig = field(default_factory=PPOConfig)
    iterations: int = 50
    workers: int = field(default_factory=cpu_count)
    """rollout processes of the final evaluation"""
    seed: int = 0
    out: str | None = None
    resume: bool = False
    checkpoint_every: int = 5
    eval_episodes: int = 5
    progress: bool = True
    time_budget_s: float | None = None
    """stop after the iteration that passes this much wall time (an equal-budget comparison)"""
    randomize: str | None = None
    """a training preset (``udssc_bench.perturbations.presets.RANDOMIZE``) drawn at every reset
    of the collector's env (:class:`udssc_bench.perturbations.randomized.Randomized`)"""
    verdict_seeds: int = 0
    """held-out seeds of the verdict at the end (:mod:`udssc_bench.evaluation.verdict`: the final
    policy against IDM, nominal and twin, into ``verdict.json``); 0: none"""
    init_policy: str | None = None
    """a policy file of the same network to start the actor from (its mean; the critic, the
    exploration σ and the optimiser start fresh); None: the seeded initial parameters"""

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["env"] = resolve(self.env)
        return d


def run_dir(cfg: PPOTrainConfig) -> Path:
    """The run folder: ``cfg.out``, else ``runs/<env>-ppo-a<α>-s<seed>``."""
    if cfg.out:
        return Path(cfg.out)
    alpha = cfg.env_config.get("alpha", 0.7)
    return Path("runs") / f"{resolve(cfg.env)}-ppo-a{alpha}-s{cfg.seed}"
