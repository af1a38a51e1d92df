"""A training run's configuration and where it lives; light (no torch), so the CLI can parse and
validate it before anything heavy is imported."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from udssc_bench.es.strategy import ESConfig
from udssc_bench.registry import resolve
from udssc_bench.system import cpu_count

TRAIN_SEED_BASE = 1_000_000
"""Training episode seeds start here: disjoint from evaluation seeds (0, 1, 2, …)."""
VALIDATION_SEED_BASE = 500_000
"""Seeds on which θ is validated to keep the best one: disjoint from training and evaluation."""


@dataclass(frozen=True)
class TrainConfig:
    """One ES training run."""

    env: str = "circle"
    env_config: dict[str, Any] = field(default_factory=lambda: {"alpha": 0.7})
    es: ESConfig = field(default_factory=ESConfig)
    iterations: int = 50
    workers: int = field(default_factory=cpu_count)
    seed: int = 0
    backend: str = "local"
    ray_address: str | None = None
    out: str | None = None
    resume: bool = False
    checkpoint_every: int = 5
    eval_episodes: int = 5
    progress: bool = True
    rerun_every: int = 0
    """record an episode of θ to <run>/rerun/iter_N.rrd every K iterations (0: never)"""
    validate_every: int = 5
    """play θ on the validation seeds every K iterations and keep the best θ (0: keep the last)"""
    validation_episodes: int = 3
    randomize: str | None = None
    """a training preset of ``udssc_bench.perturbations.presets.RANDOMIZE``: each iteration's
    episodes meet a perturbation drawn for that iteration (None: nominal episodes)"""
    verdict_seeds: int = 0
    """held-out seeds of the verdict at the end (:mod:`udssc_bench.evaluation.verdict`: the final
    policy against IDM, nominal and twin, into ``verdict.json``); 0: none"""
    init_policy: str | None = None
    """start θ from this policy.safetensors (fine-tuning; the optimiser starts fresh), else from
    the seeded initial parameters; a resumed run continues from its checkpoint instead"""

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["env"] = resolve(self.env)
        return d


def run_dir(cfg: TrainConfig) -> Path:
    if cfg.out:
        return Path(cfg.out)
    alpha = cfg.env_config.get("alpha", 0.7)
    return Path("runs") / f"{resolve(cfg.env)}-a{alpha}-s{cfg.seed}"
